// The SSC-32U's link alone, against the simulated board behind a real pty: finding its baud, a
// wrong one named, a group read back at its target, and what the board cannot do refused.
#include "link_rig.hpp"

namespace armd::device {
namespace {

using testing::LinkRig;
using testing::UrlForm;
using namespace std::chrono_literals;

// The rates armd tries are the rates the simulated board can be set to: the same fact from its
// user guide, declared on each side of the line.
static_assert(kSsc32uBauds == sim::kSsc32uBauds);

// The channels at these pulses, at once, and read back there.
boost::asio::awaitable<bool> settle_at(LinkRig& rig, const std::vector<arm::ServoTarget>& group) {
    co_return (co_await rig.device.move(group, 0ms)).ok() && (co_await rig.device.wait_move_finished(5s)).ok();
}

sim::SimOptions ssc32u_at(std::uint32_t baud) {
    auto options = LinkRig::fast();
    options.board = sim::BoardKind::ssc32u;
    options.ssc32u.baud = baud;
    return options;
}

TEST(Ssc32uLink, FindsTheBaudTheBoardIsSetTo) {
    LinkRig rig("empty-area", ssc32u_at(38400), false, UrlForm{"ssc32u:", ""});
    rig.run([&]() -> boost::asio::awaitable<void> {
        co_await rig.ready();
        const auto& state = rig.device.state();
        EXPECT_EQ(state.board, BoardKind::ssc32u);
        EXPECT_EQ(state.baud, 38400u);
        EXPECT_NE(state.reason.find("at 38400 baud"), std::string::npos) << state.reason;
        CO_ASSERT_TRUE(state.banner.has_value());
        EXPECT_TRUE(state.banner->firmware_version.starts_with("SSC32")) << state.banner->firmware_version;
    });
}

TEST(Ssc32uLink, ABaudNamedWrongIsAClearError) {
    LinkRig rig("empty-area", ssc32u_at(9600), false, UrlForm{"ssc32u:", "?baud=115200"});
    rig.run([&]() -> boost::asio::awaitable<void> {
        rig.device.start();
        const auto ready = co_await rig.device.wait_ready(3s);
        EXPECT_FALSE(ready.ok()) << "a board at 9600 answered at 115200";
        const auto& reason = rig.device.state().reason;
        EXPECT_NE(reason.find("no SSC-32U answered VER"), std::string::npos) << reason;
        EXPECT_NE(reason.find("115200"), std::string::npos) << reason;
    });
}

TEST(Ssc32uLink, AGroupEndsReadBackAtItsTargetAndWhatTheBoardCannotDoIsRefused) {
    LinkRig rig("empty-area", ssc32u_at(9600), false, UrlForm{"ssc32u:", ""});
    rig.run([&]() -> boost::asio::awaitable<void> {
        co_await rig.ready();
        const std::vector<arm::ServoTarget> group{{0, 1600, 0}, {1, 1500, 0}};
        const auto moved = co_await rig.device.move(group, 300ms);
        CO_ASSERT_TRUE(moved.ok(), moved.error().message);
        const auto finished = co_await rig.device.wait_move_finished(5s);
        CO_ASSERT_TRUE(finished.ok(), finished.error().message);
        EXPECT_EQ(rig.device.state().pulses_us[0], 1600);
        EXPECT_EQ(rig.device.state().pulses_us[1], 1500);
        const auto truth = rig.sim.truth();
        EXPECT_NEAR(truth["servos"][0]["commanded_us"].get<double>(), 1600, 1) << truth["servos"].dump();

        const std::vector<arm::ServoTarget> beyond{{0, 3000, 0}};
        const auto outside = co_await rig.device.move(beyond, 0ms);
        EXPECT_EQ(outside.error().code, errors::invalid_argument);
        EXPECT_EQ((co_await rig.device.save_settings()).error().code, errors::unsupported);
        EXPECT_EQ((co_await rig.device.send("$$")).error().code, errors::unsupported);
    });
}

// Another writer on the port keeps sending channel 0 elsewhere: the read-back sees it off its
// course, armd corrects it six times, then gives up, stops every channel where it is, and alarms.
TEST(Ssc32uLink, AChannelThatWillNotStayWhereSentIsGivenUpAndEveryChannelStops) {
    LinkRig rig("empty-area", ssc32u_at(38400), false, UrlForm{"ssc32u:", ""});
    rig.run([&]() -> boost::asio::awaitable<void> {
        co_await rig.ready();
        const std::vector<arm::ServoTarget> start{{0, 1500, 0}, {1, 1500, 0}};
        CO_ASSERT_TRUE(co_await settle_at(rig, start));
        const std::vector<arm::ServoTarget> slow{{0, 1700, 0}, {1, 1900, 0}};  // 20 s of board time
        CO_ASSERT_TRUE((co_await rig.device.move(slow, 20000ms)).ok());
        const auto deadline = testing::Clock::now() + 5s;
        while (rig.device.state().firmware != FirmwareState::alarm && testing::Clock::now() < deadline) {
            rig.sim.call([](sim::Simulator& s) { s.inject("#0P1000\r"); });
            co_await rig.pause(5ms);
        }
        const auto& state = rig.device.state();
        CO_ASSERT_TRUE(state.firmware == FirmwareState::alarm, std::string(to_string(state.firmware)));
        CO_ASSERT_TRUE(state.last_alarm.has_value());
        EXPECT_NE(state.last_alarm->text.find("channel 0"), std::string::npos) << state.last_alarm->text;
        EXPECT_GE(state.counters.resends, 6u);
        // Channel 1 was a few per cent into its 20 s group: it stays where it was stopped.
        const auto before = rig.commanded_us(1);
        co_await rig.pause(200ms);  // 2 s of board time
        const auto after = rig.commanded_us(1);
        EXPECT_NEAR(after, before, 10.0);
        EXPECT_LT(after, 1800.0);
        const auto refused = co_await rig.device.move(start, 0ms);
        EXPECT_EQ(refused.error().code, errors::firmware_error(FW_ERR_LOCKED, "").code);
    });
}

// The jog's dead-man holds the arm mid-move: every channel stops where it is, at once, though
// two read-backs of a channel still turning at 400 µs/s never agree.
TEST(Ssc32uLink, HoldStopsAChannelStillTurningWhereItIs) {
    LinkRig rig("empty-area", ssc32u_at(9600), false, UrlForm{"ssc32u:", ""});
    rig.run([&]() -> boost::asio::awaitable<void> {
        co_await rig.ready();
        const std::vector<arm::ServoTarget> start{{0, 1500, 0}};
        CO_ASSERT_TRUE(co_await settle_at(rig, start));
        const std::vector<arm::ServoTarget> turn{{0, 2300, 0}};
        CO_ASSERT_TRUE((co_await rig.device.move(turn, 2000ms)).ok());
        co_await rig.pause(60ms);  // 600 ms of board time: about 240 µs on its way
        const auto held = co_await rig.device.hold();
        CO_ASSERT_TRUE(held.ok(), held.error().message);
        EXPECT_EQ(rig.device.state().firmware, FirmwareState::idle);
        const auto stopped = rig.commanded_us(0);
        co_await rig.pause(150ms);
        EXPECT_NEAR(rig.commanded_us(0), stopped, 10.0);
        EXPECT_LT(stopped, 2100.0);
        EXPECT_GT(stopped, 1550.0);
        // Held, not stopped: the next move goes.
        CO_ASSERT_TRUE((co_await rig.device.move(start, 0ms)).ok());
    });
}

// A channel found off its course goes back no faster than its group was planned: a pulse that
// outran its servo would read at its target with the arm still on its way.
TEST(Ssc32uLink, AChannelPutOffCourseGoesBackNoFasterThanItsGroupWasPlanned) {
    LinkRig rig("empty-area", ssc32u_at(38400), false, UrlForm{"ssc32u:", ""});
    rig.run([&]() -> boost::asio::awaitable<void> {
        co_await rig.ready();
        const std::vector<arm::ServoTarget> start{{0, 1500, 0}};
        CO_ASSERT_TRUE(co_await settle_at(rig, start));
        const std::vector<arm::ServoTarget> slow{{0, 1700, 0}};  // 50 µs/s over 4 s of board time
        CO_ASSERT_TRUE((co_await rig.device.move(slow, 4000ms)).ok());
        rig.sim.call([](sim::Simulator& s) { s.inject("#0P1000\r"); });
        const auto deadline = testing::Clock::now() + 5s;
        while (rig.device.state().counters.resends == 0 && testing::Clock::now() < deadline) {
            co_await rig.pause(5ms);
        }
        CO_ASSERT_TRUE(rig.device.state().counters.resends > 0, "the read-back never saw channel 0 off its course");
        co_await rig.pause(20ms);  // the correction's line on the wire
        const auto first = rig.commanded_us(0);
        co_await rig.pause(100ms);  // 1 s of board time
        const auto second = rig.commanded_us(0);
        EXPECT_GT(second, first) << "on its way back";
        EXPECT_LT(second - first, 50.0 * 1.5) << "faster than the group's 50 µs/s";
        EXPECT_EQ(rig.device.state().firmware, FirmwareState::idle);
    });
}

}  // namespace
}  // namespace armd::device
