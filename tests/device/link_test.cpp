// The device layer against armsim's firmware core through a real pty (and TCP), time factor 10.
#include <boost/asio/detached.hpp>
#include <fcntl.h>
#include <pty.h>
#include <termios.h>

#include "link_rig.hpp"

namespace armd::device {
namespace {

using namespace testing;
using namespace std::chrono_literals;

auto link_is(LinkState state) {
    return [state](const LinkLog::Entry& e) { return e.kind == EventKind::link && e.link == state; };
}

TEST(Link, HandshakeReachesReadyAndConfiguresTheBoard) {
    LinkRig rig;
    rig.run([&]() -> asio::awaitable<void> {
        co_await rig.ready();
        const auto& s = rig.device.state();
        EXPECT_EQ(s.link, LinkState::ready);
        CO_ASSERT_TRUE(s.banner.has_value());
        EXPECT_EQ(s.banner->protocol, 1);
        EXPECT_EQ(s.banner->reset_cause, std::string("external"));
        EXPECT_EQ(s.counters.resets, 1u);
        const auto settings = co_await rig.device.send("$$");
        CO_ASSERT_TRUE(settings.ok());
        const auto& lines = settings->output;
        EXPECT_NE(std::find(lines.begin(), lines.end(), std::string("$K=1")), lines.end());
        EXPECT_NE(std::find(lines.begin(), lines.end(), std::string("$P=1")), lines.end());
        EXPECT_NE(std::find(lines.begin(), lines.end(), std::string("$L1=600,2400")), lines.end());
        EXPECT_NE(std::find(lines.begin(), lines.end(), std::string("$W=5000")), lines.end());
    });
}

// A bootloader longer than banner_ask_after (5 s of board time, 0.5 s of wall time at factor 10):
// nothing the handshake sends may be lost in it. One reset, the open's; nothing lost or resent.
TEST(Link, ACleanStartCountsTheResetOnOpenAndNoFaults) {
    auto options = LinkRig::fast();
    options.boot_delay_ms = 5000;
    LinkRig rig("empty-area", options);
    rig.run([&]() -> asio::awaitable<void> {
        co_await rig.ready();
        const auto& c = rig.device.state().counters;
        EXPECT_EQ(c.resets, 1u);
        EXPECT_EQ(c.timeouts, 0u);
        EXPECT_EQ(c.resends, 0u);
        EXPECT_EQ(c.bad_crc, 0u);
        EXPECT_EQ(c.firmware_errors, 0u);
    });
}

TEST(Link, MoveIsAnsweredFinishesAndTheWorldFollows) {
    LinkRig rig;
    rig.run([&]() -> asio::awaitable<void> {
        co_await rig.ready();
        auto first = co_await rig.device.move(group(0, 1500, 1, 1500), 0ms);
        CO_ASSERT_TRUE(first.ok(), first.error().message);
        auto moved = co_await rig.device.move(group(0, 1700, 1, 1600), 800ms);
        CO_ASSERT_TRUE(moved.ok(), moved.error().message);
        const auto finished = co_await rig.device.wait_move_finished(10s);
        CO_ASSERT_TRUE(finished.ok(), finished.error().message);
        const auto& s = rig.device.state();
        EXPECT_EQ(s.pulses_us[0], 1700);
        EXPECT_EQ(s.pulses_us[1], 1600);
        CO_ASSERT_TRUE(s.joint_rad[0].has_value());
        EXPECT_NEAR(*s.joint_rad[0], 20.0 * M_PI / 180, 1e-6);
        const auto truth = rig.sim.truth();
        EXPECT_NEAR(truth["servos"][0]["commanded_us"].get<double>(), 1700, 0.5);
        EXPECT_GT(truth["peak_current_ma"].get<double>(), 180 + 830 - 1);
    });
}

TEST(Link, FirmwareErrorsAreTypedResults) {
    LinkRig rig;
    rig.run([&]() -> asio::awaitable<void> {
        co_await rig.ready();
        const auto channel = co_await rig.device.send("#9P1500");
        CO_ASSERT_TRUE(!(channel.ok()));
        EXPECT_EQ(channel.error().code, std::string("channel_out_of_range"));
        EXPECT_EQ(errors::firmware_code(channel.error()), FW_ERR_CHANNEL);
        const auto unknown = co_await rig.device.send("BOGUS");
        CO_ASSERT_TRUE(!(unknown.ok()));
        EXPECT_EQ(errors::firmware_code(unknown.error()), FW_ERR_UNKNOWN_COMMAND);
        EXPECT_EQ(rig.device.state().counters.firmware_errors, 2u);
        const auto refused = co_await rig.device.move(group(1, 2450), 0ms);
        CO_ASSERT_TRUE(!(refused.ok()));
        EXPECT_EQ(refused.error().code, errors::invalid_argument);
    });
}

TEST(Link, BoardResetMidMoveIsDetectedAndResynchronised) {
    LinkRig rig;
    rig.run([&]() -> asio::awaitable<void> {
        co_await rig.ready();
        (void)co_await rig.device.move(group(1, 1500), 0ms);
        CO_ASSERT_TRUE((co_await rig.device.move(group(1, 2000), 20000ms)).ok());
        const auto mark = rig.log.size();
        rig.sim.call([](sim::Simulator& s) {
            s.reset_board();
            return 0;
        });
        const auto finished = co_await rig.device.wait_move_finished(10s);
        EXPECT_FALSE(finished.ok());
        const auto reset = co_await rig.log.next(mark, [](auto& e) { return e.kind == EventKind::board_reset; }, 10s);
        CO_ASSERT_TRUE(reset.has_value());
        const auto again = co_await rig.log.next(mark, link_is(LinkState::ready), 10s);
        CO_ASSERT_TRUE(again.has_value());
        const auto& s = rig.device.state();
        EXPECT_EQ(s.counters.resets, 2u);
        EXPECT_EQ(s.pulses_us[1], 0) << std::string_view("a reset board drives nothing, and nothing is replayed");
        const auto status = co_await rig.device.query_status();
        CO_ASSERT_TRUE(status.ok());
        EXPECT_EQ(status->pulses_us[1], 0);
        EXPECT_EQ(rig.sim.truth()["servos"][1]["commanded_us"].get<double>(), 0.0);
    });
}

TEST(Link, GarbageIsDiscardedCountedAndTheLinkCarriesOn) {
    LinkRig rig;
    rig.run([&]() -> asio::awaitable<void> {
        co_await rig.ready();
        rig.sim.call([](sim::Simulator& s) {
            s.set_line_faults(0.003, 0.0);
            return 0;
        });
        int answered = 0;
        for (int i = 0; i < 60; ++i) {
            const auto r = co_await rig.device.send("Q");
            if (r.ok()) ++answered;
            else EXPECT_TRUE(r.error().code == errors::timeout || r.error().code == std::string("bad_checksum") ||
                             r.error().code == std::string("malformed") || r.error().code == std::string("unknown_command") ||
                             r.error().code == errors::link_down || r.error().code == errors::board_reset)
                     << r.error().code;
            if (rig.device.state().counters.bad_crc > 0 && i >= 30) break;
        }
        rig.sim.call([](sim::Simulator& s) {
            s.set_line_faults(0.0, 0.0);
            return 0;
        });
        EXPECT_GT(rig.device.state().counters.bad_crc, 0u);
        EXPECT_GT(answered, 0);
        CO_ASSERT_TRUE((co_await rig.device.wait_ready(10s)).ok());
        EXPECT_TRUE((co_await rig.device.send("Q")).ok());
    });
}

TEST(Link, UnplugDisconnectsWithinASecondAndReconnectsWithoutReplay) {
    LinkRig rig;
    rig.run([&]() -> asio::awaitable<void> {
        co_await rig.ready();
        (void)co_await rig.device.move(group(0, 1500), 0ms);
        CO_ASSERT_TRUE((co_await rig.device.move(group(0, 2000), 20000ms)).ok());
        const auto mark = rig.log.size();
        const auto unplugged_at = Clock::now();
        rig.sim.call([](sim::Simulator& s) {
            s.unplug_for(5000ms);  // board time: 0.5 s of wall time at factor 10
            return 0;
        });
        const auto finished = co_await rig.device.wait_move_finished(10s);
        CO_ASSERT_TRUE(!(finished.ok()));
        EXPECT_EQ(finished.error().code, errors::link_down);
        const auto down = co_await rig.log.next(mark, link_is(LinkState::disconnected), 5s);
        CO_ASSERT_TRUE(down.has_value());
        EXPECT_LT(down->at - unplugged_at, 1s);
        const auto cmd = co_await rig.device.send("Q");
        EXPECT_EQ(cmd.error().code, errors::link_down);
        const auto up = co_await rig.log.next(mark, link_is(LinkState::ready), 20s);
        CO_ASSERT_TRUE(up.has_value());
        EXPECT_EQ(rig.device.state().pulses_us[0], 0);
        const auto truth = rig.sim.truth();
        EXPECT_EQ(truth["servos"][0]["commanded_us"].get<double>(), 0.0) << std::string_view("nothing replayed after reconnect");
        EXPECT_GE(rig.device.state().counters.disconnects, 1u);
    });
}

// True once the simulator's truth shows a client on its pty (`present`) or none, false at the
// deadline. The next step depends on the board having seen the port come or go (DTR), which the
// simulator's loop learns from the pty's open and close events, with no event of its own to wait
// for: this polls its truth.
asio::awaitable<bool> simulator_sees_client(LinkRig& rig, bool present) {
    const auto deadline = Clock::now() + 5s;
    asio::steady_timer poll(co_await asio::this_coro::executor);
    while (rig.sim.truth()["ports"][0]["open"].get<bool>() != present) {
        if (Clock::now() > deadline) co_return false;
        poll.expires_after(5ms);  // a poll interval, the simulator's own
        co_await poll.async_wait(asio::use_awaitable);
    }
    co_return true;
}

// Another program on the port: it opens it, sets HUPCL, and closes it once the simulator has
// seen it come, then waits for the simulator to see it go.
asio::awaitable<void> open_with_hangup(LinkRig& rig) {
    const int fd = ::open(rig.link_path.c_str(), O_RDWR | O_NOCTTY);
    EXPECT_GE(fd, 0);
    termios tio{};
    ::tcgetattr(fd, &tio);
    tio.c_cflag |= HUPCL;
    ::tcsetattr(fd, TCSANOW, &tio);
    EXPECT_TRUE(co_await simulator_sees_client(rig, true));
    ::close(fd);
    EXPECT_TRUE(co_await simulator_sees_client(rig, false));
}

// armd clears HUPCL, so DTR stays up when it closes the port or dies: the next armd finds the
// board as the last one left it, servos powered where they were (an Arduino resets on a rising
// DTR). A program that leaves HUPCL set drops DTR on close, and the next open resets the board.
TEST(Link, ANewConnectionFindsTheBoardAsTheLastOneLeftItUnlessDtrFell) {
    LinkRig rig;
    rig.run([&]() -> asio::awaitable<void> {
        co_await rig.ready();
        CO_ASSERT_TRUE((co_await rig.device.move(group(0, 1700, 1, 1600), 0ms)).ok());
        rig.device.stop();
        CO_ASSERT_TRUE(co_await simulator_sees_client(rig, false));
        Device next(rig.io.get_executor(), test_options(rig.link_path.string()), shipped_arm(), shipped_sensor());
        next.start();
        const auto ready = co_await next.wait_ready(10s);
        CO_ASSERT_TRUE(ready.ok(), ready.error().message);
        EXPECT_EQ(next.state().pulses_us[0], 1700);
        EXPECT_EQ(next.state().pulses_us[1], 1600);
        EXPECT_EQ(next.state().counters.resets, 0u) << std::string_view("the banner that answers $I is no start");
        EXPECT_EQ(next.state().counters.timeouts, 0u);
        EXPECT_NEAR(rig.sim.truth()["servos"][0]["commanded_us"].get<double>(), 1700, 0.5);
        next.stop();
        CO_ASSERT_TRUE(co_await simulator_sees_client(rig, false));
        co_await open_with_hangup(rig);
        Device after_hangup(rig.io.get_executor(), test_options(rig.link_path.string()), shipped_arm(), shipped_sensor());
        after_hangup.start();
        const auto again = co_await after_hangup.wait_ready(10s);
        CO_ASSERT_TRUE(again.ok(), again.error().message);
        EXPECT_EQ(after_hangup.state().pulses_us[0], 0) << std::string_view("the board reset: every servo limp");
        EXPECT_EQ(rig.sim.truth()["servos"][0]["commanded_us"].get<double>(), 0.0);
        after_hangup.stop();
    });
}

// About one line in ten damaged on the way: the board refuses it unexecuted or its reply is lost,
// and the line goes again, so practically every command still succeeds.
TEST(Link, DamagedLinesAreSentAgainUntilTheyGetThrough) {
    LinkRig rig;
    rig.run([&]() -> asio::awaitable<void> {
        co_await rig.ready();
        rig.sim.call([](sim::Simulator& s) {
            s.set_line_faults(0.002, 0.0);
            return 0;
        });
        constexpr int kCommands = 60;
        int answered = 0;
        for (int i = 0; i < kCommands; ++i) {
            if ((co_await rig.device.send("Q")).ok()) ++answered;
        }
        rig.sim.call([](sim::Simulator& s) {
            s.set_line_faults(0.0, 0.0);
            return 0;
        });
        EXPECT_GT(rig.device.state().counters.resends, 0u);
        // Failing needs four damaged tries in a row, about 1e-4 per command here.
        EXPECT_GE(answered, kCommands - 2);
    });
}

TEST(Link, SilentBoardIsDisconnectedWithinASecond) {
    LinkRig rig;
    rig.run([&]() -> asio::awaitable<void> {
        co_await rig.ready();
        const auto mark = rig.log.size();
        const auto muted_at = Clock::now();
        rig.sim.call([](sim::Simulator& s) {
            s.set_line_faults(0.0, 1.0);
            return 0;
        });
        const auto down = co_await rig.log.next(mark, link_is(LinkState::disconnected), 5s);
        CO_ASSERT_TRUE(down.has_value());
        EXPECT_LT(down->at - muted_at, 1s);
        EXPECT_NE(rig.device.state().reason.find("no valid line"), std::string::npos) << rig.device.state().reason;
        rig.sim.call([](sim::Simulator& s) {
            s.set_line_faults(0.0, 0.0);
            return 0;
        });
        EXPECT_TRUE((co_await rig.device.wait_ready(20s)).ok());
    });
}

TEST(Link, EmergencyStopLocksUntilCleared) {
    LinkRig rig;
    rig.run([&]() -> asio::awaitable<void> {
        co_await rig.ready();
        (void)co_await rig.device.move(group(2, 1500), 0ms);
        CO_ASSERT_TRUE((co_await rig.device.move(group(2, 1900), 20000ms)).ok());
        const auto stopped = co_await rig.device.emergency_stop();
        CO_ASSERT_TRUE(stopped.ok(), stopped.error().message);
        EXPECT_EQ(rig.device.state().firmware, FirmwareState::estop);
        const auto locked = co_await rig.device.move(group(2, 1600), 0ms);
        CO_ASSERT_TRUE(!(locked.ok()));
        EXPECT_EQ(errors::firmware_code(locked.error()), FW_ERR_LOCKED);
        CO_ASSERT_TRUE((co_await rig.device.clear_alarm()).ok());
        EXPECT_TRUE((co_await rig.device.move(group(2, 1600), 0ms)).ok());
    });
}

TEST(Link, IrSamplesArriveAsEventsAndReadTheEmptyArea) {
    LinkRig rig;
    rig.run([&]() -> asio::awaitable<void> {
        co_await rig.ready();
        CO_ASSERT_TRUE((co_await rig.device.move(pose_group(shipped_arm(), measuring_pose()), 1000ms)).ok());
        CO_ASSERT_TRUE((co_await rig.device.wait_move_finished(10s)).ok());
        (void)co_await rig.device.wait_ir_samples(3, 5s);  // let samples taken on the way pass
        const auto samples = co_await rig.device.wait_ir_samples(20, 10s);
        CO_ASSERT_TRUE(samples.ok(), samples.error().message);
        double sum = 0;
        for (const auto& s : *samples) sum += s.distance.distance_m;
        EXPECT_NEAR(sum / 20, 0.138, 0.006);
        EXPECT_EQ(samples->back().distance.range, sensor::Range::in_range);
    });
}

TEST(Link, WorksOverTcp) {
    LinkRig rig("empty-area", LinkRig::fast(), true);
    rig.run([&]() -> asio::awaitable<void> {
        co_await rig.ready();
        EXPECT_TRUE((co_await rig.device.send("Q")).ok());
    });
}

TEST(Link, ABoardThatNeverSpeaksGivesAClearError) {
    int master = -1, slave = -1;
    char name[128];
    ASSERT_EQ(::openpty(&master, &slave, name, nullptr, nullptr), 0);
    ::close(slave);
    asio::io_context io;
    auto options = test_options(name);
    options.banner_timeout = 200ms;
    Device device(io.get_executor(), options, shipped_arm(), shipped_sensor());
    std::string reason;
    auto sub = device.subscribe([&](const DeviceState& s, const DeviceEvent&) {
        if (s.link == LinkState::disconnected && s.reason.find("banner") != std::string::npos) {
            reason = s.reason;
            io.stop();
        }
    });
    device.start();
    io.run_for(10s);
    ::close(master);
    EXPECT_NE(reason.find("no ARMFW banner"), std::string::npos) << reason;
}

}  // namespace
}  // namespace armd::device
