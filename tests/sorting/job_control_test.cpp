// The job's state machine on the full stack: pause at a safe point, resume, stop after the
// current object, abort and emergency stop at once, the ends a job reaches by itself (a count,
// an area that stays empty, a full placement area) and the faults that end it (a stuck or noisy
// sensor, a grasp that keeps missing), and the calibration and teaching that save the config.
#include <fstream>

#include "stack_fixture.hpp"

namespace armd::sorting {
namespace {

using testing::Stack;

constexpr auto kDeadline = std::chrono::seconds(90);

bool phase_is(const JobSnapshot& s, JobPhase phase) { return s.phase == phase; }

TEST(JobControl, PauseWaitsForTheSafePointAndResumeCarriesOn) {
    Stack stack("default.json");
    stack.run(
        [&]() -> boost::asio::awaitable<void> {
            co_await stack.connect();
            CO_ASSERT(stack.service().start_job({SortMode::by_bucket, 3, std::nullopt}).ok());
            co_await stack.until_job([](auto& s) { return phase_is(s, JobPhase::picking); });
            const auto pausing = stack.service().pause();
            CO_ASSERT(pausing.ok());
            EXPECT_EQ(pausing->state, JobState::pausing);
            const auto paused = co_await stack.until_job([](auto& s) { return s.state == JobState::paused; });
            EXPECT_EQ(paused.sorted(), 1) << "the object in hand is finished first";
            EXPECT_TRUE(stack.truth()["held"].is_null());
            EXPECT_EQ(stack.service().pause().error().code, "invalid_transition");
            CO_ASSERT(stack.service().resume().ok());
            const auto ended = co_await stack.service().wait_until_idle();
            CO_ASSERT(ended);
            EXPECT_EQ(ended->state, JobState::completed) << ended->message;
            EXPECT_EQ(ended->sorted(), 3);
            EXPECT_EQ(stack.store().get_job(ended->id)->status, store::JobStatus::completed);
        },
        kDeadline);
}

TEST(JobControl, StopEndsTheJobAfterTheCurrentObject) {
    Stack stack("default.json");
    stack.run(
        [&]() -> boost::asio::awaitable<void> {
            co_await stack.connect();
            CO_ASSERT(stack.service().start_job({SortMode::bucket, std::nullopt, std::nullopt}).ok());
            co_await stack.until_job([](auto& s) { return phase_is(s, JobPhase::picking); });
            CO_ASSERT(stack.service().stop().ok());
            const auto ended = co_await stack.service().wait_until_idle();
            CO_ASSERT(ended);
            EXPECT_EQ(ended->state, JobState::stopped);
            EXPECT_EQ(ended->sorted(), 1);
            EXPECT_EQ(stack.objects_of(ended->id).size(), 1u);
            EXPECT_EQ(stack.store().get_job(ended->id)->status, store::JobStatus::stopped);
        },
        kDeadline);
}

TEST(JobControl, AbortHoldsTheArmAtOnceAndRecordsNothingUnfinished) {
    Stack stack("default.json");
    stack.run(
        [&]() -> boost::asio::awaitable<void> {
            co_await stack.connect();
            CO_ASSERT(stack.service().start_job({SortMode::by_bucket, std::nullopt, std::nullopt}).ok());
            co_await stack.until_job([](auto& s) { return phase_is(s, JobPhase::placing); });
            const auto aborted = co_await stack.service().abort();
            CO_ASSERT(aborted.ok());
            EXPECT_EQ(aborted->state, JobState::aborted);
            EXPECT_EQ(aborted->sorted(), 0);
            EXPECT_TRUE(stack.objects_of(aborted->id).empty());
            const auto stored = stack.store().get_job(aborted->id);
            EXPECT_EQ(stored->status, store::JobStatus::aborted);
            EXPECT_EQ(stored->message, "aborted by request");
            EXPECT_EQ((co_await stack.service().abort()).error().code, "no_job");
        },
        kDeadline);
}

// On armd's firmware (its real-time `!`) and on a stock SSC-32U (STOP on every channel, then a
// hold where the pulses read back) alike.
class EmergencyStop : public ::testing::TestWithParam<device::BoardKind> {};

TEST_P(EmergencyStop, StopsTheBoardAndAbortsTheJob) {
    Stack stack(testing::StackOptions{"default.json", 20.0, {}, GetParam()});
    stack.run(
        [&]() -> boost::asio::awaitable<void> {
            co_await stack.connect();
            CO_ASSERT(stack.service().start_job({SortMode::bucket, std::nullopt, std::nullopt}).ok());
            co_await stack.until_job([](auto& s) { return phase_is(s, JobPhase::picking); });
            const auto stopped = co_await stack.service().emergency_stop();
            CO_ASSERT(stopped.ok());
            CO_ASSERT(stopped->has_value());
            EXPECT_EQ((*stopped)->state, JobState::aborted);
            EXPECT_EQ((*stopped)->message, "emergency stop");
            EXPECT_EQ(stack.device().state().firmware, device::FirmwareState::estop);
            EXPECT_EQ(stack.service().start_job({SortMode::bucket, 1, std::nullopt}).error().code, "stopped")
                << "a job cannot start on a stopped board";
            const auto first = co_await stack.device().query_status();
            const auto second = co_await stack.device().query_status();
            CO_ASSERT(first.ok() && second.ok());
            EXPECT_EQ(first->pulses_us, second->pulses_us) << "a channel still moving after the stop";
        },
        kDeadline);
}

INSTANTIATE_TEST_SUITE_P(Boards, EmergencyStop,
                         ::testing::Values(device::BoardKind::botboarduino, device::BoardKind::ssc32u),
                         testing::board_name);

TEST(JobControl, OnlyOneJobAtATime) {
    Stack stack("default.json");
    stack.run(
        [&]() -> boost::asio::awaitable<void> {
            co_await stack.connect();
            CO_ASSERT(stack.service().start_job({SortMode::bucket, 1, std::nullopt}).ok());
            EXPECT_EQ(stack.service().start_job({SortMode::bucket, 1, std::nullopt}).error().code, "job_running");
            EXPECT_EQ(stack.service().teach_pose("bucket").error().code, "job_running");
            const auto ended = co_await stack.service().wait_until_idle();
            CO_ASSERT(ended);
            EXPECT_EQ(ended->state, JobState::completed) << ended->message;
        },
        kDeadline);
}

TEST(JobControl, AFullPlacementAreaStopsModeThreeAndSaysSo) {
    Stack stack({"default.json", 20.0, [](SortingConfig& c) { c.poses.area_short.grid = {1, 2, {0.04, 0.04}}; }});
    stack.run(
        [&]() -> boost::asio::awaitable<void> {
            co_await stack.connect();
            // default.json feeds short, tall, short, tall, short...: the third short one has no slot.
            const auto ended = co_await stack.run_job({SortMode::by_area, std::nullopt, std::nullopt});
            EXPECT_EQ(ended.state, JobState::stopped);
            EXPECT_EQ(ended.message, "the short placement area is full (2 slots): empty it and start a new job");
            EXPECT_EQ(ended.counts.short_placed, 2);
            EXPECT_EQ(ended.counts.tall_placed, 2);
            const auto objects = stack.truth()["objects"];
            CO_ASSERT((objects.size()) == (5u));
            EXPECT_EQ(objects[4]["place"], "sorting_area") << "the fifth object is left where it is";
        },
        kDeadline);
}

TEST(JobControl, UntilEmptyCompletesWhenTheAreaStaysEmptyOnTheBoardsClock) {
    // The feed gap must stay under the 3 s "empty" window, so it cannot be long; a slower clock
    // keeps the check after each pick ahead of the next feed on a loaded host.
    Stack stack(testing::StackOptions{"single-bin.json", 5.0, {}});
    stack.run(
        [&]() -> boost::asio::awaitable<void> {
            co_await stack.connect();
            const auto ended = co_await stack.run_job({SortMode::bucket, std::nullopt, 3.0});
            EXPECT_EQ(ended.state, JobState::completed) << ended.message;
            EXPECT_EQ(ended.sorted(), 3);
            EXPECT_EQ(ended.message, "the sorting area stayed empty for 3.000 s");
            const auto truth = stack.truth();
            for (const auto& o : truth["objects"]) EXPECT_EQ(o["location"], "bucket");
        },
        kDeadline);
}

TEST(JobControl, AStuckSensorStopsTheJobWithAnError) {
    Stack stack("default.json");
    stack.run(
        [&]() -> boost::asio::awaitable<void> {
            co_await stack.connect();
            auto subscription = stack.service().subscribe_jobs([&](const JobSnapshot& s) {
                if (s.phase == JobPhase::placing)
                    stack.sim().call([](sim::Simulator& sim) {
                        sim.set_sensor_fault(sim::SensorFault::stuck);
                        return 0;
                    });
            });
            const auto ended = co_await stack.run_job({SortMode::bucket, std::nullopt, std::nullopt});
            EXPECT_EQ(ended.state, JobState::error);
            EXPECT_TRUE(ended.message.starts_with("sensor_stuck: ")) << ended.message;
            EXPECT_EQ(stack.store().get_job(ended.id)->status, store::JobStatus::error);
        },
        kDeadline);
}

TEST(JobControl, AWildlyNoisySensorStopsTheJobWithAnError) {
    Stack stack("default.json");
    stack.run(
        [&]() -> boost::asio::awaitable<void> {
            co_await stack.connect();
            stack.sim().call([](sim::Simulator& sim) {
                sim.set_sensor_fault(sim::SensorFault::noisy);
                return 0;
            });
            const auto ended = co_await stack.run_job({SortMode::bucket, std::nullopt, std::nullopt});
            EXPECT_EQ(ended.state, JobState::error);
            EXPECT_TRUE(ended.message.starts_with("sensor_noisy: ")) << ended.message;
            EXPECT_TRUE(stack.objects_of(ended.id).empty());
        },
        kDeadline);
}

TEST(JobControl, AGraspThatMissesIsRecordedAndNotCounted) {
    Stack stack("wide-object.json");
    stack.run(
        [&]() -> boost::asio::awaitable<void> {
            co_await stack.connect();
            const auto ended = co_await stack.run_job({SortMode::bucket, std::nullopt, std::nullopt});
            EXPECT_EQ(ended.state, JobState::error);
            EXPECT_TRUE(ended.message.starts_with("grasp_failed: ")) << ended.message;
            EXPECT_EQ(ended.sorted(), 0);
            EXPECT_EQ(ended.counts.dropped, 2);
            const auto rows = stack.objects_of(ended.id);
            CO_ASSERT((rows.size()) == (2u));
            for (const auto& row : rows) {
                EXPECT_EQ(row.outcome, store::Outcome::dropped);
                EXPECT_EQ(row.destination, "sorting_area");
                EXPECT_NEAR(row.height_m, 0.030, 0.005);
            }
            EXPECT_EQ(stack.truth()["objects"][0]["place"], "sorting_area");
        },
        kDeadline);
}

// Objects 28 mm across in jaws that open to 32 mm are let go where armd records them: each one
// is in the bucket, none is still held when the next is recorded placed.
TEST(JobControl, ObjectsNearlyAsWideAsTheJawsEndWhereTheyAreRecorded) {
    Stack stack("near-jaw-width.json");
    stack.run(
        [&]() -> boost::asio::awaitable<void> {
            co_await stack.connect();
            const auto ended = co_await stack.run_job({SortMode::bucket, 3, std::nullopt});
            EXPECT_EQ(ended.state, JobState::completed) << ended.message;
            EXPECT_EQ(ended.sorted(), 3);
            const auto truth = stack.truth();
            EXPECT_TRUE(truth["held"].is_null()) << truth["held"];
            int in_bucket = 0;
            for (const auto& object : truth["objects"]) in_bucket += object["location"] == "bucket" ? 1 : 0;
            EXPECT_EQ(in_bucket, 3);
            for (const auto& row : stack.objects_of(ended.id)) EXPECT_EQ(row.outcome, store::Outcome::placed);
        },
        kDeadline);
}

TEST(Calibration, MeasuresTheEmptyAreaAndSavesItWithATaughtPose) {
    Stack stack("empty-area.json");
    stack.run(
        [&]() -> boost::asio::awaitable<void> {
            co_await stack.connect();
            const auto baseline = co_await stack.service().calibrate_baseline();
            CO_ASSERT(baseline.ok());
            EXPECT_NEAR(*baseline, 0.138, 0.003);
            // The arm is at the measure pose now: teach it as the bucket, as an operator could.
            const auto taught = stack.service().teach_pose("bucket");
            CO_ASSERT(taught.ok());
            const auto& measure = stack.service().config().poses.measure.q;
            EXPECT_LT((taught->q - measure).cwiseAbs().maxCoeff(), 0.002);
            EXPECT_EQ(stack.service().teach_pose("nowhere").error().code, "unknown_pose");

            const auto saved = load_sorting_config(stack.config_file(), stack.arm());
            CO_ASSERT(saved.ok());
            EXPECT_NEAR(saved->settings.thresholds.baseline_m, *baseline, 1e-5);
            EXPECT_LT((saved->poses.bucket.q - taught->q).cwiseAbs().maxCoeff(), 1e-4);
        },
        kDeadline);
}

}  // namespace
}  // namespace armd::sorting
