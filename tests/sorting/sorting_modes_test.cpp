// The proof of the three modes: 50 objects each, heights across both classes, a few mm either side
// of the tall threshold and deep in the sensor's ambiguous near range. Every object must end
// where its true class sends it, with exactly one row of the right class, destination and
// height (within 5 mm), and the supply never over its budget.
#include <map>
#include <numbers>

#include "arm/config_loader.hpp"
#include "arm/inverse_kinematics.hpp"
#include "stack_fixture.hpp"

namespace armd::sorting {
namespace {

using testing::Stack;
using testing::true_class;

constexpr int kObjects = 50;

// Where the simulator's truth says an object of the class must be, per mode.
using Expected = std::function<std::pair<std::string, std::string>(store::HeightClass, int slot)>;

void expect_sorted(Stack& stack, const JobSnapshot& job, const Expected& expected_place,
                   const std::function<std::string(store::HeightClass, int slot)>& expected_destination) {
    EXPECT_EQ(job.state, JobState::completed) << job.message;
    EXPECT_EQ(job.sorted(), kObjects);
    const auto rows = stack.objects_of(job.id);
    const auto truth = stack.truth();
    const auto& objects = truth["objects"];
    ASSERT_EQ(rows.size(), static_cast<std::size_t>(kObjects));
    ASSERT_GE(objects.size(), static_cast<std::size_t>(kObjects));
    const Thresholds& thresholds = stack.service().config().settings.thresholds;
    std::map<store::HeightClass, int> slots;
    for (int i = 0; i < kObjects; ++i) {
        const auto& row = rows[static_cast<std::size_t>(i)];
        const auto& object = objects[static_cast<std::size_t>(i)];
        const double height_mm = object["height_mm"].get<double>();
        const auto cls = true_class(height_mm, thresholds);
        const int slot = slots[cls]++;
        SCOPED_TRACE("object " + std::to_string(i) + " of " + std::to_string(height_mm) + " mm");
        EXPECT_EQ(row.outcome, store::Outcome::placed);
        EXPECT_EQ(row.height_class, cls);
        EXPECT_NEAR(row.height_m * 1000, height_mm, 5.0);
        EXPECT_EQ(row.destination, expected_destination(cls, slot));
        const auto [place, location] = expected_place(cls, slot);
        EXPECT_EQ(object["place"], place);
        EXPECT_EQ(object["location"], location);
        if (place == "slot") {
            EXPECT_EQ(object["slot"], slot);
        }
    }
    EXPECT_LE(truth["peak_current_ma"].get<double>(), stack.arm().supply.budget_a * 1000);
}

JobParams count_of(SortMode mode) { return JobParams{mode, kObjects, std::nullopt}; }

// Each mode on armd's firmware and on a stock SSC-32U: the same page of results from both. The
// SSC-32U is polled on the host's clock, so at 20× a host that stalls 5 ms has lost 100 ms of the
// arm's: its samples then land beside the moves they belong to, which no real board at 1× sees.
// At 10× the same stall costs half as much, and the proof stays on 50 objects.
class SortingModes : public ::testing::TestWithParam<device::BoardKind> {
protected:
    double time_factor() const { return GetParam() == device::BoardKind::ssc32u ? 10.0 : 20.0; }
    testing::StackOptions options(std::string scenario) const {
        return testing::StackOptions{std::move(scenario), time_factor(), {}, GetParam()};
    }
};

TEST_P(SortingModes, ModeOneDropsFiftyObjectsInTheBucket) {
    Stack stack(options("fifty-bucket.json"));
    stack.run(
        [&]() -> boost::asio::awaitable<void> {
            co_await stack.connect();
            const auto job = co_await stack.run_job(count_of(SortMode::bucket));
            expect_sorted(
                stack, job, [](auto, int) { return std::pair<std::string, std::string>{"bin", "bucket"}; },
                [](auto, int) { return std::string("bucket"); });
        },
        std::chrono::seconds(150));
}

TEST_P(SortingModes, ModeTwoSortsFiftyObjectsIntoTheLeftAndRightBuckets) {
    Stack stack(options("fifty-sort.json"));
    stack.run(
        [&]() -> boost::asio::awaitable<void> {
            co_await stack.connect();
            const auto job = co_await stack.run_job(count_of(SortMode::by_bucket));
            const auto tall = [](store::HeightClass c) { return c == store::HeightClass::tall_object; };
            expect_sorted(
                stack, job,
                [&](store::HeightClass c, int) {
                    return std::pair<std::string, std::string>{"bin", tall(c) ? "right" : "left"};
                },
                [&](store::HeightClass c, int) { return std::string(tall(c) ? "bucket_right" : "bucket_left"); });
        },
        std::chrono::seconds(150));
}

// The shipped areas hold six objects each; this table has two 5 x 6 grids at a 26 mm pitch.
void big_grids(const arm::ArmConfig& arm, SortingConfig& config) {
    const auto down_at = [&](double x, double y) {
        arm::JointVector near = config.poses.measure.q;
        const arm::Pose pose{{x, y, 0.08}, -std::numbers::pi / 2, 0.0};
        return TaughtPose{arm::solve_ik(arm, pose, near).value(), config.poses.measure.gripper_width_m};
    };
    config.poses.area_short = {down_at(0.060, 0.120), {5, 6, {0.026, 0.026}}};
    config.poses.area_tall = {down_at(0.060, -0.120), {5, 6, {0.026, -0.026}}};
}

TEST_P(SortingModes, ModeThreePlacesFiftyObjectsInTheNextFreeSlotOfTheirArea) {
    const auto arm = arm::load_arm_config(ARMD_CONFIG_DIR "/al5d.json").value();
    Stack stack({"fifty-sort.json", time_factor(), [&](SortingConfig& c) { big_grids(arm, c); }, GetParam()});
    stack.run(
        [&]() -> boost::asio::awaitable<void> {
            co_await stack.connect();
            const auto job = co_await stack.run_job(count_of(SortMode::by_area));
            const auto area = [](store::HeightClass c) {
                return std::string(c == store::HeightClass::tall_object ? "tall" : "short");
            };
            expect_sorted(
                stack, job,
                [&](store::HeightClass c, int) { return std::pair<std::string, std::string>{"slot", area(c)}; },
                [&](store::HeightClass c, int slot) { return "area_" + area(c) + "#" + std::to_string(slot); });
        },
        std::chrono::seconds(150));
}

INSTANTIATE_TEST_SUITE_P(Boards, SortingModes,
                         ::testing::Values(device::BoardKind::botboarduino, device::BoardKind::ssc32u),
                         testing::board_name);

}  // namespace
}  // namespace armd::sorting
