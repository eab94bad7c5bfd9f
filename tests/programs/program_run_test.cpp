// Program runs on the whole stack (the simulated arm behind a pty): the arm follows the steps
// and every step is recorded; pause, stop after the step and step mode; an emergency stop aborts
// the run; a pulled link and a board reset interrupt it, as they do a sort job; a sort cycle
// step sorts one object under a job of its own. Tests wait on the run's own events.
#include <gtest/gtest.h>

#include <boost/asio/steady_timer.hpp>
#include <boost/asio/this_coro.hpp>
#include <boost/asio/use_awaitable.hpp>

#include "programs/program_service.hpp"
#include "sorting/cancel_token.hpp"
#include "stack_fixture.hpp"

namespace armd::programs {
namespace {

using nlohmann::json;
using sorting::JobState;
using sorting::testing::Stack;
using namespace std::chrono_literals;

json joints(std::initializer_list<double> deg) { return {{"move_joints", {{"angles_deg", deg}, {"gripper_mm", 30}}}}; }

const json kThreePoses = json::array({joints({0, 60, -60, -45, 0}), joints({30, 70, -80, -30, 0}),
                                      joints({-20, 80, -90, -20, 10})});

// Every run snapshot and step event the service publishes.
struct Watch {
    explicit Watch(ProgramService& service, boost::asio::any_io_executor executor)
        : wake(std::move(executor)),
          runs(service.subscribe_runs([this](const RunSnapshot& s) {
              seen.push_back(s);
              wake.notify();
          })),
          steps(service.subscribe_steps([this](const StepEvent& e) {
              events.push_back(e);
              wake.notify();
          })) {}

    // The first snapshot `accept` takes among those no earlier call has looked at: a run may
    // publish several before the call that starts it returns.
    boost::asio::awaitable<RunSnapshot> until(std::function<bool(const RunSnapshot&)> accept) {
        for (;;) {
            while (next < seen.size()) {
                const RunSnapshot& s = seen[next++];
                if (accept(s)) co_return s;
            }
            co_await wake.wait(std::chrono::steady_clock::time_point::max());
        }
    }
    boost::asio::awaitable<RunSnapshot> ended() {
        co_return co_await until([](const RunSnapshot& s) { return sorting::is_final(s.state); });
    }

    sorting::CancelToken wake;
    std::vector<RunSnapshot> seen;
    std::size_t next = 0;
    std::vector<StepEvent> events;
    device::Subscription runs;
    device::Subscription steps;
};

boost::asio::awaitable<std::unique_ptr<ProgramService>> program_service(Stack& stack) {
    co_await stack.connect();
    co_return std::make_unique<ProgramService>(co_await boost::asio::this_coro::executor, stack.service());
}

void save(ProgramService& service, const std::string& name, const json& steps) {
    ASSERT_TRUE(service.save(name, {{"steps", steps}}).ok());
}

// The simulated servos come to rest a little after the board reports their ramps done: a loaded
// servo lags its commanded pulse, as a real one does.
boost::asio::awaitable<void> settled(Stack& stack) {
    boost::asio::steady_timer tick(co_await boost::asio::this_coro::executor);
    for (int poll = 0; poll < 1000; ++poll) {
        const json truth = stack.truth();
        bool moving = false;
        for (const auto& servo : truth["servos"]) moving = moving || servo["moving"].get<bool>();
        if (!moving) co_return;
        tick.expires_after(10ms);
        co_await tick.async_wait(boost::asio::use_awaitable);
    }
    ADD_FAILURE() << "the simulated servos did not come to rest";
}

double truth_angle(Stack& stack, int joint) { return stack.truth()["joints_deg"][static_cast<std::size_t>(joint)].get<double>(); }

TEST(ProgramRun, TheArmFollowsTheStepsAndEveryStepIsRecorded) {
    Stack stack("fault-rounds.json");
    stack.run(
        [&]() -> boost::asio::awaitable<void> {
            auto service = co_await program_service(stack);
            Watch watch(*service, co_await boost::asio::this_coro::executor);
            save(*service, "three", kThreePoses);
            save(*service, "three", json::array({kThreePoses[0], {{"repeat", {{"times", 2}, {"steps", kThreePoses}}}}}));
            auto started = service->start("three", std::nullopt, false);
            CO_ASSERT(started.ok());
            EXPECT_EQ(started->version, 2);
            EXPECT_EQ(started->steps_total, 7);
            const auto ended = co_await watch.ended();
            EXPECT_EQ(ended.state, JobState::completed) << ended.message;
            EXPECT_EQ(ended.steps_done, 7);
            co_await settled(stack);
            // Where the last step put it, as the simulator's protractor reads it.
            EXPECT_NEAR(truth_angle(stack, 0), -20, 1.5);
            EXPECT_NEAR(truth_angle(stack, 2), -90, 1.5);
            const auto record = store::get_program_run(stack.store().database(), ended.id);
            CO_ASSERT(record.ok());
            EXPECT_EQ(record->version, 2);
            EXPECT_EQ(record->status, store::JobStatus::completed);
            CO_ASSERT(record->steps.size() == 7u);
            EXPECT_EQ(record->steps[2].step, "2.2");
            EXPECT_EQ(record->steps[2].pass_json, "[1]");
            EXPECT_EQ(record->steps[6].pass_json, "[2]");
            for (const auto& step : record->steps) EXPECT_EQ(step.outcome, "done") << step.step;
            std::size_t starts = 0, ends = 0;
            for (const auto& e : watch.events) (e.start ? starts : ends) += 1;
            EXPECT_EQ(starts, 7u);
            EXPECT_EQ(ends, 7u);
        },
        120s);
}

TEST(ProgramRun, PauseHoldsBetweenStepsStopEndsAfterTheStepAndStepModeRunsOneAtATime) {
    Stack stack("fault-rounds.json");
    stack.run(
        [&]() -> boost::asio::awaitable<void> {
            auto service = co_await program_service(stack);
            Watch watch(*service, co_await boost::asio::this_coro::executor);
            save(*service, "loop", json::array({{{"repeat", {{"times", 20}, {"steps", kThreePoses}}}}}));
            CO_ASSERT(service->start("loop", std::nullopt, false).ok());
            co_await watch.until([](const RunSnapshot& s) { return s.steps_done >= 1; });
            CO_ASSERT(service->pause().ok());
            const auto paused = co_await watch.until([](const RunSnapshot& s) { return s.state == JobState::paused; });
            EXPECT_FALSE(stack.device().state().any_moving()) << "paused between steps, at rest";
            CO_ASSERT(service->resume().ok());
            co_await watch.until([&](const RunSnapshot& s) { return s.steps_done > paused.steps_done; });
            CO_ASSERT(service->stop().ok());
            const auto stopped = co_await watch.ended();
            EXPECT_EQ(stopped.state, JobState::stopped) << stopped.message;
            EXPECT_LT(stopped.steps_done, 60);
            EXPECT_FALSE(service->resume().ok());

            CO_ASSERT(service->start("loop", std::nullopt, true).ok());
            const auto first = co_await watch.until([](const RunSnapshot& s) { return s.state == JobState::paused; });
            EXPECT_EQ(first.steps_done, 0) << "step mode pauses before the first step";
            CO_ASSERT(service->resume().ok());
            const auto second =
                co_await watch.until([](const RunSnapshot& s) { return s.state == JobState::paused && s.steps_done > 0; });
            EXPECT_EQ(second.steps_done, 1) << "one resume, one step";
            auto aborted = co_await service->abort();
            CO_ASSERT(aborted.ok());
            EXPECT_EQ(aborted->state, JobState::aborted);
            EXPECT_EQ(store::get_program_run(stack.store().database(), aborted->id)->status, store::JobStatus::aborted);
        },
        180s);
}

TEST(ProgramRun, AnEmergencyStopAbortsTheRunMidStep) {
    Stack stack("fault-rounds.json");
    stack.run(
        [&]() -> boost::asio::awaitable<void> {
            auto service = co_await program_service(stack);
            Watch watch(*service, co_await boost::asio::this_coro::executor);
            save(*service, "loop", json::array({{{"repeat", {{"times", 20}, {"steps", kThreePoses}}}}}));
            CO_ASSERT(service->start("loop", std::nullopt, false).ok());
            co_await watch.until([](const RunSnapshot& s) { return s.steps_done >= 2; });
            CO_ASSERT((co_await stack.service().emergency_stop()).ok());
            const auto ended = co_await watch.ended();
            EXPECT_EQ(ended.state, JobState::aborted) << ended.message;
            const auto record = store::get_program_run(stack.store().database(), ended.id);
            CO_ASSERT(record.ok() && !record->steps.empty());
            EXPECT_EQ(record->steps.back().outcome, "cancelled");
        },
        120s);
}

TEST(ProgramRun, APulledLinkOrABoardResetInterruptsTheRun) {
    Stack stack("fault-rounds.json");
    stack.run(
        [&]() -> boost::asio::awaitable<void> {
            auto service = co_await program_service(stack);
            Watch watch(*service, co_await boost::asio::this_coro::executor);
            save(*service, "loop", json::array({{{"repeat", {{"times", 20}, {"steps", kThreePoses}}}}}));

            CO_ASSERT(service->start("loop", std::nullopt, false).ok());
            co_await watch.until([](const RunSnapshot& s) { return s.steps_done >= 2; });
            stack.sim().call([](sim::Simulator& s) {
                s.set_unplugged(true);
                return 0;
            });
            const auto pulled = co_await watch.ended();
            EXPECT_EQ(pulled.state, JobState::interrupted) << pulled.message;
            stack.sim().call([](sim::Simulator& s) {
                s.set_unplugged(false);
                return 0;
            });
            CO_ASSERT((co_await stack.device().wait_ready(5000ms)).ok());

            CO_ASSERT(service->start("loop", std::nullopt, false).ok());
            co_await watch.until([](const RunSnapshot& s) { return s.steps_done >= 2 && !sorting::is_final(s.state); });
            stack.sim().call([](sim::Simulator& s) {
                s.reset_board();
                return 0;
            });
            const auto reset = co_await watch.ended();
            EXPECT_EQ(reset.state, JobState::interrupted) << reset.message;
            EXPECT_NE(reset.message.find("board_reset"), std::string::npos) << reset.message;
        },
        120s);
}

TEST(ProgramRun, ASortCycleStepSortsOneObjectUnderAJobOfItsOwn) {
    Stack stack("immediate-feed.json");
    stack.run(
        [&]() -> boost::asio::awaitable<void> {
            auto service = co_await program_service(stack);
            Watch watch(*service, co_await boost::asio::this_coro::executor);
            save(*service, "sort-one", json::array({{{"sort_cycle", {{"mode", 2}}}}, joints({0, 90, -90, 0, 0})}));
            CO_ASSERT(service->start("sort-one", std::nullopt, false).ok());
            const auto ended = co_await watch.ended();
            EXPECT_EQ(ended.state, JobState::completed) << ended.message;
            const auto record = store::get_program_run(stack.store().database(), ended.id);
            CO_ASSERT(record.ok() && record->steps.size() == 2u);
            CO_ASSERT(record->steps[0].job_id.has_value());
            const auto job = stack.store().get_job(*record->steps[0].job_id);
            CO_ASSERT(job.ok());
            EXPECT_EQ(job->status, store::JobStatus::completed) << job->message;
            EXPECT_EQ(job->mode, 2);
            EXPECT_EQ(stack.objects_of(job->id).size(), 1u);
        },
        120s);
}

}  // namespace
}  // namespace armd::programs
