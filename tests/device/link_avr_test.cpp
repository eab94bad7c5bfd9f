// The link suite's core against the real firmware image in simavr, paced to real time.
#include "link_rig.hpp"

namespace armd::device {
namespace {

using namespace testing;
using namespace std::chrono_literals;

sim::SimOptions avr() {
    sim::SimOptions o;
    o.firmware_elf = ARMFW_ELF;
    return o;
}

auto link_is(LinkState state) {
    return [state](const LinkLog::Entry& e) { return e.kind == EventKind::link && e.link == state; };
}

TEST(AvrLink, HandshakeMoveAndFirmwareErrors) {
    LinkRig rig("empty-area", avr());
    rig.run([&]() -> asio::awaitable<void> {
        co_await rig.ready();
        CO_ASSERT_TRUE(rig.device.state().banner.has_value());
        EXPECT_EQ(rig.device.state().banner->protocol, 1);
        // The chip sat 500 ms in its bootloader after the open's reset, past banner_ask_after.
        const auto& c = rig.device.state().counters;
        EXPECT_EQ(c.resets, 1u);
        EXPECT_EQ(c.timeouts, 0u);
        EXPECT_EQ(c.resends, 0u);
        CO_ASSERT_TRUE((co_await rig.device.move(group(0, 1500), 0ms)).ok());
        CO_ASSERT_TRUE((co_await rig.device.move(group(0, 1600), 300ms)).ok());
        const auto finished = co_await rig.device.wait_move_finished(5s);
        CO_ASSERT_TRUE(finished.ok(), finished.error().message);
        EXPECT_EQ(rig.device.state().pulses_us[0], 1600);
        const auto truth = rig.sim.truth();
        // Within a Hitec servo's ~8 us dead band: the AVR's pulses run a few us short of the
        // setpoint (ISR latency), which the servo cannot tell apart.
        EXPECT_NEAR(truth["servos"][0]["commanded_us"].get<double>(), 1600, 8.0) << std::string_view("pulse width decoded from pin D2");
        const auto error = co_await rig.device.send("#9P1500");
        CO_ASSERT_TRUE(!(error.ok()));
        EXPECT_EQ(errors::firmware_code(error.error()), FW_ERR_CHANNEL) << error.error().code << ": " << error.error().message;
    });
}

TEST(AvrLink, ResetMidMoveAndUnplugWithoutReplay) {
    LinkRig rig("empty-area", avr());
    rig.run([&]() -> asio::awaitable<void> {
        co_await rig.ready();
        (void)co_await rig.device.move(group(1, 1500), 0ms);
        CO_ASSERT_TRUE((co_await rig.device.move(group(1, 1900), 5000ms)).ok());
        auto mark = rig.log.size();
        rig.sim.call([](sim::Simulator& s) {
            s.reset_board();
            return 0;
        });
        CO_ASSERT_TRUE((co_await rig.log.next(mark, [](auto& e) { return e.kind == EventKind::board_reset; }, 10s)));
        CO_ASSERT_TRUE((co_await rig.log.next(mark, link_is(LinkState::ready), 10s)));
        EXPECT_EQ(rig.device.state().pulses_us[1], 0);
        mark = rig.log.size();
        const auto unplugged_at = Clock::now();
        rig.sim.call([](sim::Simulator& s) {
            s.unplug_for(500ms);
            return 0;
        });
        const auto down = co_await rig.log.next(mark, link_is(LinkState::disconnected), 5s);
        CO_ASSERT_TRUE(down.has_value());
        EXPECT_LT(down->at - unplugged_at, 1s);
        CO_ASSERT_TRUE((co_await rig.log.next(mark, link_is(LinkState::ready), 20s)));
        EXPECT_EQ(rig.sim.truth()["servos"][1]["commanded_us"].get<double>(), 0.0);
    });
}

}  // namespace
}  // namespace armd::device
