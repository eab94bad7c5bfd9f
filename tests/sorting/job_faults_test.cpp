// Faults under a running job, through the simulator's fault injection: the link pulled out in
// every phase of the sort cycle (100 times), the board reset mid-job, an object left in the jaws
// for the next job, and byte noise on the line for a whole job. A pulled link or a reset
// interrupts the job and nothing moves until someone acts; noise only costs lines sent again, and
// the job completes with every object in its bin. Each time the database holds exactly the
// objects the simulator's truth has in the bins.
#include <algorithm>
#include <array>
#include <cstdio>
#include <map>

#include "stack_fixture.hpp"

namespace armd::sorting {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using testing::Stack;

constexpr JobParams kSortForever{SortMode::by_bucket, std::nullopt, std::nullopt};

// Link state changes with the wall time they were seen, for "within 1 s" checks.
class LinkWatch {
public:
    explicit LinkWatch(device::Device& device)
        : subscription_(device.subscribe([this](const device::DeviceState& s, const device::DeviceEvent&) {
              if (changes_.empty() || changes_.back().first != s.link) changes_.emplace_back(s.link, Clock::now());
          })) {}

    // When the link first entered `state` at or after `since`, if it has.
    std::optional<Clock::time_point> entered(device::LinkState state, Clock::time_point since) const {
        for (const auto& [link, at] : changes_) {
            if (link == state && at >= since) return at;
        }
        return std::nullopt;
    }

private:
    std::vector<std::pair<device::LinkState, Clock::time_point>> changes_;
    device::Subscription subscription_;
};

// Objects per bin by the simulator's truth, and placed rows per destination in the database.
std::map<std::string, int> binned_in_truth(const nlohmann::json& truth) {
    std::map<std::string, int> bins;
    for (const auto& object : truth["objects"]) {
        if (object["place"] == "bin") ++bins[object["location"].get<std::string>()];
    }
    return bins;
}

std::map<std::string, int> placed_in_store(store::Store& store) {
    std::map<std::string, int> bins;
    store::ObjectQuery query;
    query.filter.outcome = store::Outcome::placed;
    query.limit = 1000;
    const auto page = store.query_objects(query);
    EXPECT_TRUE(page.ok());
    if (page) {
        // Destinations are pose names; mode 2's "bucket_left" is the bin the table calls "left".
        for (const auto& row : page->rows) {
            const std::string_view destination = row.destination;
            ++bins[std::string(destination.starts_with("bucket_") ? destination.substr(7) : destination)];
        }
    }
    return bins;
}

std::array<double, 6> servo_positions(Stack& stack) {
    const auto truth = stack.truth();
    std::array<double, 6> positions{};
    for (std::size_t ch = 0; ch < positions.size(); ++ch) positions[ch] = truth["servos"][ch]["position_us"].get<double>();
    return positions;
}

// The arm holds still with nobody asking. Whatever the host sent as the link came back (a move
// replayed, a job resumed) is on the line ahead of a status query sent now, so by the board's
// answer to it the moment has passed: its pulses and the simulator's servos are as they were.
boost::asio::awaitable<bool> holds_still(Stack& stack) {
    const auto before = servo_positions(stack);
    const auto pulses_before = stack.device().state().pulses_us;
    const auto status = co_await stack.device().query_status();
    EXPECT_TRUE(status.ok()) << (status.ok() ? "" : status.error().message);
    co_return status.ok() && status->pulses_us == pulses_before && servo_positions(stack) == before;
}

void set_unplugged(Stack& stack, bool unplugged) {
    stack.sim().call([unplugged](sim::Simulator& s) {
        s.set_unplugged(unplugged);
        return 0;
    });
}

// What the rounds saw, for docs/reliability.md (scripts/reliability reads the "figure:" lines).
struct RoundFigures {
    std::chrono::duration<double, std::milli> worst_down{0};
    std::chrono::duration<double, std::milli> worst_up{0};
};

constexpr std::array kPhases{JobPhase::measuring, JobPhase::picking, JobPhase::verifying, JobPhase::placing,
                             JobPhase::returning};

// One round: a job reaches `phase`, the cable comes out, goes back in.
boost::asio::awaitable<void> disconnect_round(Stack& stack, LinkWatch& watch, JobPhase phase, RoundFigures& figures) {
    auto started = stack.service().start_job(kSortForever);
    CO_ASSERT(started.ok());
    co_await stack.until_job([&](const JobSnapshot& s) { return s.phase == phase || is_final(s.state); });
    const auto unplugged_at = Clock::now();
    set_unplugged(stack, true);
    const auto ended = co_await stack.service().wait_until_idle();
    CO_ASSERT(ended.has_value());
    EXPECT_EQ(ended->state, JobState::interrupted) << ended->message;
    EXPECT_EQ(stack.store().get_job(ended->id)->status, store::JobStatus::interrupted);
    const auto down = watch.entered(device::LinkState::disconnected, unplugged_at);
    CO_ASSERT(down.has_value());
    EXPECT_LT(*down - unplugged_at, 1s);
    figures.worst_down = std::max<std::chrono::duration<double, std::milli>>(figures.worst_down, *down - unplugged_at);

    const auto plugged_at = Clock::now();
    set_unplugged(stack, false);
    CO_ASSERT((co_await stack.device().wait_ready(5000ms)).ok());
    CO_ASSERT(watch.entered(device::LinkState::ready, plugged_at).has_value());
    const auto up = *watch.entered(device::LinkState::ready, plugged_at) - plugged_at;
    EXPECT_LT(up, 1s);
    figures.worst_up = std::max<std::chrono::duration<double, std::milli>>(figures.worst_up, up);
    EXPECT_TRUE(co_await holds_still(stack)) << "the arm moved after the reconnect with nobody asking";
    EXPECT_FALSE(stack.service().busy());
}

// On armd's firmware and on a stock SSC-32U alike. Against byte noise the firmware's checksum
// refuses a damaged line; the SSC-32U has none, and reading its pulses back catches a damaged
// group: either way no object ends anywhere but where its class sends it.
class JobFaultsOnBothBoards : public ::testing::TestWithParam<device::BoardKind> {
protected:
    device::BoardKind board() const { return GetParam(); }
};

TEST_P(JobFaultsOnBothBoards, ALinkPulledOutInEveryPhaseAHundredTimesLosesNothing) {
    constexpr int kRounds = 100;
    Stack stack(testing::StackOptions{"fault-rounds.json", 20.0, {}, board()});
    stack.run(
        [&]() -> boost::asio::awaitable<void> {
            co_await stack.connect();
            LinkWatch watch(stack.device());
            RoundFigures figures;
            for (int round = 0; round < kRounds; ++round) {
                SCOPED_TRACE("round " + std::to_string(round));
                co_await disconnect_round(stack, watch, kPhases[static_cast<std::size_t>(round) % kPhases.size()],
                                          figures);
                if (::testing::Test::HasFailure()) co_return;
            }
            EXPECT_GE(stack.device().state().counters.disconnects, static_cast<std::uint64_t>(kRounds));
            const auto truth = binned_in_truth(stack.truth());
            EXPECT_EQ(placed_in_store(stack.store()), truth);
            int placed = 0;
            for (const auto& [bin, count] : truth) placed += count;
            EXPECT_GT(placed, 0) << "some rounds must have placed an object before the cable came out";
            std::printf("figure: disconnect_rounds %d\nfigure: disconnect_worst_down_ms %.1f\n"
                        "figure: disconnect_worst_up_ms %.1f\nfigure: disconnect_objects_placed %d\n",
                        kRounds, figures.worst_down.count(), figures.worst_up.count(), placed);
        },
        std::chrono::seconds(600));
}

TEST_P(JobFaultsOnBothBoards, ABoardResetMidJobInterruptsItAndTheLinkResyncs) {
    Stack stack(testing::StackOptions{"fault-rounds.json", 20.0, {}, board()});
    stack.run(
        [&]() -> boost::asio::awaitable<void> {
            co_await stack.connect();
            const auto resets_before = stack.device().state().counters.resets;
            auto started = stack.service().start_job(kSortForever);
            CO_ASSERT(started.ok());
            co_await stack.until_job([](const JobSnapshot& s) { return s.phase == JobPhase::placing; });
            stack.sim().call([](sim::Simulator& s) {
                s.reset_board();
                return 0;
            });
            const auto ended = co_await stack.service().wait_until_idle();
            CO_ASSERT(ended.has_value());
            EXPECT_EQ(ended->state, JobState::interrupted) << ended->message;
            EXPECT_TRUE(ended->message.starts_with("board_reset: ")) << ended->message;
            CO_ASSERT((co_await stack.device().wait_ready(5000ms)).ok());
            EXPECT_GT(stack.device().state().counters.resets, resets_before);
            EXPECT_TRUE(co_await holds_still(stack)) << "the arm moved after the reset with nobody asking";
            EXPECT_EQ(placed_in_store(stack.store()), binned_in_truth(stack.truth()));
        },
        std::chrono::seconds(90));
}

// The link closed by the host while an object is carried (DTR stays up, so the board keeps
// holding it, as when armd dies): the next job finds it in the jaws, says so once, and places it.
// An unplugged cable would not do: the board resets when the port opens again and drops it.
TEST(JobFaults, AJobThatFindsAnObjectInTheJawsPublishesIt) {
    Stack stack("fault-rounds.json");
    stack.run(
        [&]() -> boost::asio::awaitable<void> {
            co_await stack.connect();
            auto first = stack.service().start_job(kSortForever);
            CO_ASSERT(first.ok());
            co_await stack.until_job([](const JobSnapshot& s) { return s.phase == JobPhase::placing; });
            stack.device().stop();
            CO_ASSERT((co_await stack.service().wait_until_idle()).has_value());
            stack.device().start();
            CO_ASSERT((co_await stack.device().wait_ready(5000ms)).ok());
            std::vector<CarriedObjectEvent> seen;
            auto subscription = stack.service().subscribe_carried([&](const CarriedObjectEvent& c) { seen.push_back(c); });
            auto second = stack.service().start_job({SortMode::by_bucket, 1, std::nullopt});
            CO_ASSERT(second.ok());
            const auto ended = co_await stack.service().wait_until_idle();
            CO_ASSERT(ended.has_value());
            EXPECT_EQ(ended->state, JobState::completed) << ended->message;
            CO_ASSERT(seen.size() == 1u);
            EXPECT_EQ(seen[0].job_id, second->id);
            EXPECT_EQ(seen[0].from_job_id, first->id);
            EXPECT_EQ(seen[0].phase, store::CarryPhase::carrying);
            EXPECT_EQ(seen[0].fate, CarriedFate::place);
            EXPECT_FALSE(seen[0].object_id.has_value());
            EXPECT_GT(seen[0].height_m, 0.01);
            EXPECT_EQ(placed_in_store(stack.store()), binned_in_truth(stack.truth()));
        },
        std::chrono::seconds(120));
}

TEST_P(JobFaultsOnBothBoards, ByteNoiseOnTheLineIsCaughtAndSortingStaysRight) {
    constexpr int kObjects = 10;
    Stack stack(testing::StackOptions{"fault-rounds.json", 20.0, {}, board()});
    stack.run(
        [&]() -> boost::asio::awaitable<void> {
            co_await stack.connect();
            // About one byte in a thousand garbled and one in a thousand lost, both ways.
            stack.sim().call([](sim::Simulator& s) {
                s.set_line_faults(0.001, 0.001);
                return 0;
            });
            const auto ended = co_await stack.run_job({SortMode::by_bucket, kObjects, std::nullopt});
            stack.sim().call([](sim::Simulator& s) {
                s.set_line_faults(0.0, 0.0);
                return 0;
            });
            // A damaged line is refused by its checksum and sent again (or, on an SSC-32U, shows
            // in the pulses read back and is sent again), so the noise costs time, not objects:
            // the job completes with every object sorted.
            EXPECT_EQ(ended.state, JobState::completed) << to_string(ended.state) << ": " << ended.message;
            EXPECT_EQ(ended.sorted(), kObjects) << ended.message;
            // A byte damaged into a '!' is no emergency stop: that takes two in a row.
            EXPECT_NE(stack.device().state().firmware, device::FirmwareState::estop) << ended.message;
            const auto& counters = stack.device().state().counters;
            EXPECT_GT(counters.bad_crc + counters.firmware_errors + counters.timeouts, 0u) << "the noise was noticed";
            // No garbled command moved anything: all of them sit in the bin their class sends them to.
            const auto truth = stack.truth();
            const auto& thresholds = stack.service().config().settings.thresholds;
            int binned = 0;
            for (const auto& object : truth["objects"]) {
                if (object["place"] != "bin") continue;
                ++binned;
                const auto cls = testing::true_class(object["height_mm"].get<double>(), thresholds);
                EXPECT_EQ(object["location"], cls == store::HeightClass::tall_object ? "right" : "left");
            }
            EXPECT_EQ(binned, kObjects);
            EXPECT_EQ(placed_in_store(stack.store()), binned_in_truth(truth));
            std::printf("figure: noise_board_minutes %.1f\nfigure: noise_objects_sorted %lld\n"
                        "figure: noise_bad_crc %llu\nfigure: noise_resends %llu\nfigure: noise_timeouts %llu\n"
                        "figure: noise_job_end %s\n",
                        truth["time_s"].get<double>() / 60, static_cast<long long>(ended.sorted()),
                        static_cast<unsigned long long>(counters.bad_crc),
                        static_cast<unsigned long long>(counters.resends),
                        static_cast<unsigned long long>(counters.timeouts), std::string(to_string(ended.state)).c_str());
            EXPECT_LE(truth["peak_current_ma"].get<double>(), stack.arm().supply.budget_a * 1000);
        },
        std::chrono::seconds(240));
}

INSTANTIATE_TEST_SUITE_P(Boards, JobFaultsOnBothBoards,
                         ::testing::Values(device::BoardKind::botboarduino, device::BoardKind::ssc32u),
                         testing::board_name);

}  // namespace
}  // namespace armd::sorting
