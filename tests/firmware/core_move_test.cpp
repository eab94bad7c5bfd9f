// Group moves: immediate moves, ramps, S and T, limits, budget, locks, host watchdog.
#include "core_fixture.hpp"

namespace {

// Frames until no channel moves; the pulse history of channel ch, one entry per frame.
std::vector<uint16_t> run_until_idle(FakeBoard &b, int ch, int limit = 10000)
{
    std::vector<uint16_t> history;
    for (int i = 0; i < limit; i++) {
        b.frames(1);
        history.push_back(b.pulse.at(ch));
        auto out = b.bytes("?");
        if (!out.empty() && out[0].find("|M:000000|") != std::string::npos)
            break;
    }
    return history;
}

}  // namespace

TEST_F(Core, NoPulseBeforeTheFirstCommand)
{
    b.frames(10);
    EXPECT_EQ(b.set_pulse_calls, 0);
    EXPECT_EQ(status_field("P"), "0,0,0,0,0,0");
}

TEST_F(Core, FirstMoveIsImmediateAndHalfMicrosecondsReachTheBoard)
{
    EXPECT_EQ(b.reply("#0P1500#3P1750T2000"), "ok");
    EXPECT_EQ(b.pulse[0], 3000);
    EXPECT_EQ(b.pulse[3], 3500);
    EXPECT_EQ(status_field("M"), "100100");
    b.frames(1);
    EXPECT_EQ(status_field("M"), "000000");
    EXPECT_EQ(status_field("P"), "1500,0,0,1750,0,0");
}

TEST_F(Core, GroupStartsAndFinishesTogetherOverT)
{
    b.reply("#0P1000#1P1000");
    b.frames(1);
    EXPECT_EQ(b.reply("#0P2000#1P1100T1000"), "ok");
    EXPECT_EQ(status_field("State"), "Run");
    b.frames(1);
    EXPECT_GT(b.pulse[0], 2000);
    EXPECT_GT(b.pulse[1], 2000);
    int frames = 1;
    for (; frames < 200 && b.pulse[0] != 4000; frames++) {
        EXPECT_NE(b.pulse[1], 2200) << "channel 1 finished before channel 0";
        b.bytes("\n");  // feeds the host watchdog
        b.frames(1);
    }
    EXPECT_EQ(b.pulse[1], 2200);
    EXPECT_EQ(frames, 1000 / 20);
    EXPECT_EQ(status_field("State"), "Idle");
}

TEST_F(Core, RampIsLinearInHalfMicroseconds)
{
    b.reply("#2P1000");
    b.frames(1);
    b.reply("#2P1001T100");
    std::vector<uint16_t> seen;
    for (int i = 0; i < 5; i++) {
        b.frames(1);
        seen.push_back(b.pulse[2]);
    }
    EXPECT_EQ(seen, (std::vector<uint16_t>{2000, 2000, 2001, 2001, 2002}));
}

TEST_F(Core, SpeedLimitsEveryStep)
{
    b.reply("#0P1000");
    b.frames(1);
    EXPECT_EQ(b.reply("#0P2000S500"), "ok");
    auto history = run_until_idle(b, 0);
    uint16_t last = 2000;
    for (uint16_t p : history) {
        EXPECT_LE(p - last, 2 * 500 * 20 / 1000);  // half-µs per frame at 500 µs/s
        last = p;
    }
    EXPECT_EQ(history.back(), 4000);
    EXPECT_EQ(history.size(), 100u);  // 1000 µs at 500 µs/s: 2 s
}

TEST_F(Core, DurationIsTheLongestOfTAndEverySpeed)
{
    b.reply("#0P1000#1P1000");
    b.frames(1);
    b.reply("#0P1200S100#1P1100T500");  // channel 0: 2 s by S, longer than T
    auto history = run_until_idle(b, 1);
    EXPECT_EQ(history.size(), 100u);
    EXPECT_EQ(history.back(), 2200);
}

TEST_F(Core, NewGroupReplacesOnlyTheChannelsItNames)
{
    b.reply("#0P1000#1P1000");
    b.frames(1);
    b.reply("#0P2000#1P2000T1000");
    b.frames(10);
    b.reply("#0P1000");
    b.frames(1);
    EXPECT_EQ(b.pulse[0], 2000);
    EXPECT_EQ(status_field("M"), "010000");
}

TEST_F(Core, HoldStopsWhereItIs)
{
    b.reply("#0P1000");
    b.frames(1);
    b.reply("#0P2000T1000");
    b.frames(10);
    uint16_t at = b.pulse[0];
    EXPECT_EQ(b.reply("H"), "ok");
    b.frames(10);
    EXPECT_EQ(b.pulse[0], at);
    EXPECT_EQ(status_field("State"), "Idle");
}

TEST_F(Core, LimpMakesTheChannelSilentAndForgetsItsPosition)
{
    b.reply("#4P1500");
    EXPECT_EQ(b.reply("#4P0"), "ok");
    EXPECT_EQ(b.pulse[4], 0);
    EXPECT_EQ(b.reply("#4P1000T2000"), "ok");
    EXPECT_EQ(b.pulse[4], 2000);  // unknown position again: immediate
}

TEST_F(Core, MalformedGroups)
{
    for (const char *line : {"#", "#0", "#0P", "#0X1500", "#0P1500S", "#0P1500S0", "#0P1500T",
                             "#0P1500#0P1600", "#0P1500T100T100", "#0P1500 junk", "#0P99999",
                             "#0P1500T1#1P1500", "T1000"}) {
        std::string r = b.reply(line);
        EXPECT_TRUE(r == "error:4 bad number" || r == "error:3 unknown command") << line << ": " << r;
    }
    EXPECT_EQ(b.reply("T1000"), "error:3 unknown command");
    EXPECT_EQ(b.set_pulse_calls, 0);
}

TEST_F(Core, SpacesBetweenElementsAsOnTheSsc32)
{
    EXPECT_EQ(b.reply("#0 P1500 S750 #1P1500 T100 "), "ok");
}

TEST_F(Core, ChannelOutOfRangeRefusesTheWholeGroup)
{
    EXPECT_EQ(b.reply("#0P1500#6P1500"), "error:5 bad channel");
    EXPECT_EQ(b.reply("#31P1500"), "error:5 bad channel");
    EXPECT_EQ(b.set_pulse_calls, 0);
}

TEST_F(Core, PulseOutsideLimitsRefusedNeverClamped)
{
    EXPECT_EQ(b.reply("$L2=1000,2000"), "ok");
    EXPECT_EQ(b.reply("#0P1500#2P999"), "error:6 outside limits");
    EXPECT_EQ(b.reply("#2P2001"), "error:6 outside limits");
    EXPECT_EQ(b.reply("#0P499"), "error:6 outside limits");
    EXPECT_EQ(b.reply("#0P2501"), "error:6 outside limits");
    EXPECT_EQ(b.set_pulse_calls, 0);
    EXPECT_EQ(b.reply("#2P1000#0P500"), "ok");
    EXPECT_EQ(b.reply("#2P2000#0P2500"), "ok");
}

TEST_F(Core, CurrentBudgetRefusesTheGroup)
{
    // The paper's six servos draw 2265 mA moving together against a 2250 mA supply.
    EXPECT_EQ(b.reply("#0P1500#1P1500#2P1500#3P1500#4P1500#5P1500"), "error:7 over budget");
    EXPECT_EQ(b.set_pulse_calls, 0);
    EXPECT_EQ(b.reply("#0P1500#1P1500#2P1500#3P1500#4P1500"), "ok");
    b.frames(1);
    // Channel 1 ramping (830) + 5 (340) fit; adding 3 (450) and 2 (285) and 0, 4 do not.
    EXPECT_EQ(b.reply("#1P1000T2000"), "ok");
    EXPECT_EQ(b.reply("#0P1000#2P1000#3P1000#4P1000#5P1000T2000"), "error:7 over budget");
    EXPECT_EQ(b.reply("#0P1500#2P1500#3P1500#4P1500#5P1500T2000"), "ok");  // only channel 5, never commanded, moves
    EXPECT_EQ(b.reply("$B=3000"), "ok");
    EXPECT_EQ(b.reply("#0P1000#2P1000#3P1000#4P1000#5P1000T2000"), "ok");
}

// Noise on the line can turn any byte into a '!': only two in a row stop the arm, and a lone one
// inside a line makes the board refuse that line rather than run what is left of it.
TEST_F(Core, ALoneBangNeitherStopsNorLetsADamagedLineRun)
{
    EXPECT_TRUE(b.bytes("!").empty());
    EXPECT_EQ(b.bytes("?!?").size(), 2u);  // the status reports alone
    EXPECT_EQ(status_field("State"), "Idle");
    EXPECT_EQ(b.send("#0P15!00").at(0).rfind("error:4", 0), 0u);
    EXPECT_EQ(b.pulse[0], 0);
    EXPECT_EQ(b.reply("#0P1500"), "ok");
}

TEST_F(Core, EstopStopsEverythingUntilCleared)
{
    b.reply("#0P1000");
    b.frames(1);
    b.reply("#0P2000T1000");
    b.frames(5);
    uint16_t at = b.pulse[0];
    auto out = b.bytes("!!");
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0], "ALARM:1 emergency stop");
    b.frames(5);
    EXPECT_EQ(b.pulse[0], at);
    EXPECT_EQ(status_field("State"), "Estop");
    EXPECT_EQ(b.reply("#0P1500"), "error:8 locked");
    EXPECT_EQ(b.reply("#0P0"), "ok");
    EXPECT_EQ(b.reply("$X"), "ok");
    EXPECT_EQ(status_field("State"), "Idle");
    EXPECT_EQ(b.reply("#0P1500"), "ok");
}

// The receive interrupt stops the outputs while the main loop is still busy (frames keep
// advancing the ramp in the core); fw_estop then takes over where the board held them.
TEST_F(Core, EstopHoldsThePulsesFromTheInterruptOnAndTheCoreTakesThemOver)
{
    b.reply("#0P1000#1P1000");
    b.frames(1);
    b.reply("#0P2000#1P1500T1000");
    b.frames(5);
    const auto at = b.pulse;
    b.interrupt('!');
    b.interrupt('!');
    EXPECT_TRUE(b.frames(10).empty());
    EXPECT_EQ(b.pulse, at) << "held while the core's ramps still ran";
    auto out = b.main_loop_estop();
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0], "ALARM:1 emergency stop");
    EXPECT_FALSE(b.held);
    EXPECT_EQ(status_field("P"), std::to_string(at[0] / 2) + "," + std::to_string(at[1] / 2) + ",0,0,0,0");
    EXPECT_EQ(status_field("M"), "000000");
    b.frames(5);
    EXPECT_EQ(b.pulse, at);
    EXPECT_EQ(b.reply("$X"), "ok");
    EXPECT_EQ(b.reply("#0P1500T1000"), "ok");
    b.frames(1);
    EXPECT_EQ(b.pulse[0], at[0] + (3000 - at[0]) / 50) << "the next ramp starts where the arm stopped";
}

TEST_F(Core, OnlyTwoBangsInARowStop)
{
    uint8_t previous = 0;
    const auto stops = [&](const std::string &bytes) {
        int n = 0;
        for (char ch : bytes)
            n += fw_rt_estop(&previous, static_cast<uint8_t>(ch));
        return n;
    };
    EXPECT_EQ(stops("!"), 0);
    EXPECT_EQ(stops("X!"), 0) << "a byte between breaks the pair";
    EXPECT_EQ(stops("?!"), 0);
    EXPECT_EQ(stops("!"), 1);
    EXPECT_EQ(stops("!"), 0) << "a third starts a new pair";
    EXPECT_EQ(stops("!!!"), 2);
}

TEST_F(Core, HostWatchdogStopsMotionWhenTheHostFallsSilent)
{
    EXPECT_EQ(b.reply("$W=100"), "ok");
    b.reply("#0P1000");
    b.frames(1);
    b.reply("#0P2000T2000");
    auto out = b.frames(4);
    EXPECT_TRUE(out.empty());
    out = b.frames(1);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0], "ALARM:2 host watchdog");
    uint16_t at = b.pulse[0];
    b.frames(5);
    EXPECT_EQ(b.pulse[0], at);
    EXPECT_EQ(status_field("State"), "Alarm");
    EXPECT_EQ(b.reply("#0P1500"), "error:8 locked");
    EXPECT_EQ(b.reply("$X"), "ok");
    EXPECT_EQ(b.reply("#0P1500"), "ok");
}

TEST_F(Core, HostWatchdogIsQuietWhileIdleOrFed)
{
    b.reply("$W=100");
    EXPECT_TRUE(b.frames(50).empty());
    b.reply("#0P1000");
    b.frames(1);
    b.reply("#0P2000T2000");
    for (int i = 0; i < 50; i++) {
        b.frames(1);
        b.bytes("?");
    }
    EXPECT_EQ(status_field("State"), "Run");
}

TEST_F(Core, HostWatchdogOff)
{
    b.reply("$W=0");
    b.reply("#0P1000");
    b.frames(1);
    b.reply("#0P2000T2000");
    EXPECT_TRUE(b.frames(100).empty());
    EXPECT_EQ(b.pulse[0], 4000);
}
