// The real armfw.elf in simavr: pulse timing on every pin, moves, safety, resets, ADC, fuzz.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "simavr_board.hpp"

namespace {

constexpr uint64_t us = SimBoard::cycles_per_us;
constexpr uint64_t ms = SimBoard::cycles_per_ms;
constexpr uint64_t frame = 20 * ms;

// Where a channel's pulse rises within its frame (the firmware's 3 ms slots after 200 µs).
uint64_t slot_offset(int ch)
{
    return 200 * us + uint64_t(ch) * 3 * ms;
}

class Firmware : public ::testing::Test {
protected:
    SimBoard b{ARMFW_ELF};

    void SetUp() override
    {
        auto banner = b.wait_prefix("ARMFW ", 100);
        ASSERT_TRUE(banner);
        EXPECT_EQ(*banner, "ARMFW 1.0.0 proto 1 ch 6 caps crc,seq,ir,wdt,eeprom reset power");
    }

    void ok(const std::string &line) { ASSERT_EQ(b.command(line), "ok") << line; }

    // Every pulse seen on ch is want_us wide within 1 µs and a frame after the one before.
    void expect_widths(int ch, uint64_t want_us, size_t at_least)
    {
        const auto &p = b.pulses(ch);
        ASSERT_GE(p.size(), at_least) << "channel " << ch;
        for (size_t i = 0; i < p.size(); i++) {
            EXPECT_NEAR(double(p[i].width), double(want_us * us), double(us))
                << "channel " << ch << " pulse " << i;
            if (i) {
                EXPECT_NEAR(double(p[i].rise - p[i - 1].rise), double(frame), double(us));
            }
        }
    }

    // Every channel ramping 1000 -> 1900 µs over 3 s: 6 µs a frame.
    void start_ramp()
    {
        ok("#0P1000#1P1000#2P1000#3P1000#4P1000#5P1000");
        b.run_ms(50);
        ok("#0P1900#1P1900#2P1900#3P1900#4P1900#5P1900T3000");
        b.run_ms(100);
    }

    struct Stop {
        uint64_t held_after;  // cycles from the last '!''s stop bit to the servos held
        uint64_t alarm_after; // cycles from that stop bit to the ALARM line: the loop's delay
    };

    // Sends burst (ending in "!!") while the ramp runs. Every pulse that rises after the last
    // '!''s stop bit must keep the width it will have from then on, on every channel.
    Stop stop_behind(const std::string &burst)
    {
        b.watch_nonzero("held");
        b.send(burst);
        EXPECT_TRUE(b.run_until([&] { return b.received_all(); }, 2000));
        const uint64_t stop_bit = b.last_stop_bit_at();
        EXPECT_TRUE(b.wait_prefix("ALARM:1 emergency stop", 1000));
        const uint64_t alarm_at = b.now();
        b.run_ms(120);
        for (int ch = 0; ch < 6; ch++) {
            const auto &p = b.pulses(ch);
            EXPECT_GE(p.size(), 4u) << ch;
            if (p.empty())
                continue;
            const uint64_t held = p.back().width;
            size_t after = 0, moved_before = 0;
            for (size_t i = 0; i < p.size(); i++) {
                if (p[i].rise > stop_bit) {
                    after++;
                    EXPECT_NEAR(double(p[i].width), double(held), double(us)) << "channel " << ch << " pulse " << i;
                } else if (i && p[i].width > p[i - 1].width + 4 * us) {
                    moved_before++;
                }
            }
            EXPECT_GE(after, 6u) << ch;
            EXPECT_GE(moved_before, 1u) << "channel " << ch << " was ramping before the stop";
        }
        EXPECT_TRUE(b.nonzero_at());
        const uint64_t held_at = b.nonzero_at().value_or(~0ull);
        EXPECT_GE(held_at, stop_bit);
        b.send("\x18");  // whatever was cut off by the stop
        EXPECT_EQ(b.command("#0P1500"), "error:8 locked");
        return {held_at - stop_bit, alarm_at - stop_bit};
    }

    // Index of the first pulse on ch with the given width (cycles, within 1 µs), or -1.
    static long first_with(const std::vector<SimBoard::Pulse> &p, uint64_t width_us, size_t from = 0)
    {
        for (size_t i = from; i < p.size(); i++)
            if (p[i].width + us >= width_us * us && p[i].width <= width_us * us + us)
                return long(i);
        return -1;
    }
};

const uint64_t widths[6] = {500, 900, 1234, 1500, 2100, 2500};
const char *all_six = "#0P500#1P900#2P1234#3P1500#4P2100#5P2500";

}  // namespace

TEST_F(Firmware, NoPulseUntilCommanded)
{
    b.run_ms(100);
    for (int ch = 0; ch < 6; ch++) {
        EXPECT_TRUE(b.pulses(ch).empty()) << ch;
        EXPECT_FALSE(b.pin_high(ch)) << ch;
    }
}

TEST_F(Firmware, PulseWidthsExactOnEveryChannel)
{
    ok("$B=5000");
    ok(all_six);
    b.run_ms(50);
    b.clear_pulses();
    b.run_ms(100);
    for (int ch = 0; ch < 6; ch++)
        expect_widths(ch, widths[ch], 5);
}

TEST_F(Firmware, PulseWidthsExactWhileSerialTrafficFlows)
{
    ok("$B=5000");
    ok(all_six);
    b.run_ms(50);
    b.clear_pulses();
    // Status requests fill the TX ring while "$$" lines keep RX and the parser busy.
    for (int i = 0; i < 40; i++)
        b.send("??$$\r");
    b.run_ms(150);  // the replies keep the TX ring full all this time
    for (int ch = 0; ch < 6; ch++)
        expect_widths(ch, widths[ch], 5);
}

TEST_F(Firmware, GroupStartsTogetherAndFinishesWithinAFrameOfT)
{
    ok("$W=0");
    ok("#0P1000#1P1000");
    b.run_ms(50);
    b.clear_pulses();
    ok("#0P2000#1P1500T1000");
    uint64_t ok_at = b.now();
    b.run_ms(1200);
    const auto &p0 = b.pulses(0), &p1 = b.pulses(1);
    long start0 = 0, start1 = 0;
    while (start0 < long(p0.size()) && p0[start0].width < 1000 * us + us)
        start0++;
    while (start1 < long(p1.size()) && p1[start1].width < 1000 * us + us)
        start1++;
    // Same frame: channel 1's slot is 3 ms after channel 0's.
    EXPECT_NEAR(double(p1[start1].rise - p0[start0].rise), double(3 * ms), double(us));
    long end0 = first_with(p0, 2000), end1 = first_with(p1, 1500);
    ASSERT_GE(end0, 0);
    ASSERT_GE(end1, 0);
    EXPECT_NEAR(double(p1[end1].rise - p0[end0].rise), double(3 * ms), double(us));
    EXPECT_GE(p0[end0].rise - slot_offset(0), ok_at + 1000 * ms - ms);
    EXPECT_LE(p0[end0].rise - slot_offset(0), ok_at + 1000 * ms + frame);
}

TEST_F(Firmware, SpeedLimitsEveryFrame)
{
    ok("$W=0");
    ok("#2P1000");
    b.run_ms(50);
    b.clear_pulses();
    ok("#2P2000S1000");  // 1000 µs at 1000 µs/s: 1 s, 20 µs per frame
    uint64_t ok_at = b.now();
    b.run_ms(1100);
    const auto &p = b.pulses(2);
    for (size_t i = 1; i < p.size(); i++)
        EXPECT_LE(double(p[i].width), double(p[i - 1].width + 20 * us + us)) << i;
    long end = first_with(p, 2000);
    ASSERT_GE(end, 0);
    EXPECT_GE(p[end].rise - slot_offset(2), ok_at + 1000 * ms - ms);
    EXPECT_LE(p[end].rise - slot_offset(2), ok_at + 1000 * ms + frame);
}

TEST_F(Firmware, EmergencyStopWithinOneFrame)
{
    ok("$W=0");
    ok("#0P1000");
    b.run_ms(50);
    ok("#0P2000T2000");
    b.run_ms(500);
    b.clear_pulses();
    b.send("!!");
    uint64_t sent = b.now();
    ASSERT_TRUE(b.wait_prefix("ALARM:1 emergency stop", 100));
    b.run_ms(200);
    const auto &p = b.pulses(0);
    std::vector<uint64_t> after;
    for (const auto &pulse : p)
        if (pulse.rise > sent + frame)
            after.push_back(pulse.width);
    ASSERT_GE(after.size(), 8u);
    for (uint64_t w : after)
        EXPECT_NEAR(double(w), double(after[0]), double(us));
    EXPECT_GT(after[0], 1200 * us);
    EXPECT_LT(after[0], 1400 * us);
    EXPECT_EQ(b.command("#0P1500"), "error:8 locked");
}

// The stop is recognised in the receive interrupt and holds the servos there: it does not wait
// for the main loop, busy here printing the settings into a full transmit ring.
TEST_F(Firmware, EmergencyStopBehindASettingsDumpHoldsEveryPulseAtOnce)
{
    ok("$W=0");
    ok("$B=20000"); // six moving channels draw 2265 mA with the factory currents
    start_ramp();
    const Stop stop = stop_behind("$$\r!!");
    EXPECT_LT(stop.held_after, 100 * us);
    RecordProperty("held_after_us", std::to_string(stop.held_after / us));
}

// Settings that differ from the factory's in every byte of the EEPROM record, so that $RST
// rewrites all of it: at 3.4 ms a byte, the longest command the firmware has.
class FirmwareLongestCommand : public Firmware {
protected:
    void SetUp() override
    {
        Firmware::SetUp();
        for (int ch = 0; ch < 6; ch++) {
            ok("$L" + std::to_string(ch) + "=600,2000");
            ok("$C" + std::to_string(ch) + "=2000");
        }
        ok("$B=13000");
        ok("$W=0");
        const uint64_t sent = b.now();
        ASSERT_EQ(b.command("$RST", 1000), "ok");
        rst_ms = (b.now() - sent) / ms;
        ASSERT_GT(rst_ms, 100u) << "$RST rewrote the whole record";
        for (int ch = 0; ch < 6; ch++) {
            ok("$L" + std::to_string(ch) + "=600,2000");
            ok("$C" + std::to_string(ch) + "=2000");
        }
        ok("$B=13000");
        ok("$W=0");
        start_ramp();
    }
    uint64_t rst_ms = 0;
};

TEST_F(FirmwareLongestCommand, EmergencyStopBehindAFactoryResetHoldsEveryPulseAtOnce)
{
    const Stop stop = stop_behind("$RST\r!!");
    EXPECT_GT(stop.alarm_after, 100 * ms) << "the main loop was busy writing EEPROM";
    EXPECT_LT(stop.held_after, 100 * us);
    RecordProperty("rst_ms", std::to_string(rst_ms));
    RecordProperty("held_after_us", std::to_string(stop.held_after / us));
}

// 200 bytes arrive during the EEPROM writes: the 64-byte receive ring is full long before the
// "!!", which the ring drops; the interrupt has seen it.
TEST_F(FirmwareLongestCommand, EmergencyStopIntoAFullReceiveRingHoldsEveryPulseAtOnce)
{
    const Stop stop = stop_behind("$RST\r" + std::string(200, 'A') + "!!");
    EXPECT_GT(stop.alarm_after, 50 * ms) << "the main loop was busy writing EEPROM";
    EXPECT_LT(stop.held_after, 100 * us);
    RecordProperty("held_after_us", std::to_string(stop.held_after / us));
}

TEST_F(Firmware, HostWatchdogStopsMotion)
{
    ok("$W=200");
    ok("#0P1000");
    b.run_ms(50);
    ok("#0P2000T3000");
    uint64_t silent_from = b.last_byte_sent_at();
    ASSERT_TRUE(b.wait_prefix("ALARM:2 host watchdog", 400));
    uint64_t alarm_at = b.now();
    EXPECT_GE(alarm_at, silent_from + 200 * ms);
    EXPECT_LE(alarm_at, silent_from + 200 * ms + 2 * frame);
    b.clear_pulses();
    b.run_ms(200);
    const auto &p = b.pulses(0);
    ASSERT_GE(p.size(), 8u);
    for (size_t i = 2; i < p.size(); i++)
        EXPECT_NEAR(double(p[i].width), double(p[1].width), double(us));
    EXPECT_LT(p[1].width, 1200 * us);
}

TEST_F(Firmware, CurrentBudgetRefusesAndNothingMoves)
{
    EXPECT_EQ(b.command(all_six), "error:7 over budget");
    b.run_ms(60);
    for (int ch = 0; ch < 6; ch++)
        EXPECT_TRUE(b.pulses(ch).empty()) << ch;
}

TEST_F(Firmware, BannerAfterEveryReset)
{
    // The hardware watchdog runs with WDE and the 500 ms prescaler (WDP2 | WDP0).
    constexpr uint16_t wdtcsr = 0x60;
    EXPECT_EQ(b.io(wdtcsr) & 0x2F, 0x0D);
    b.run_ms(600);  // kicked: no reset meanwhile
    EXPECT_FALSE(b.wait_prefix("ARMFW ", 1));

    b.external_reset();
    auto banner = b.wait_prefix("ARMFW ", 100);
    ASSERT_TRUE(banner);
    EXPECT_EQ(banner->substr(banner->rfind(' ') + 1), "external");

    b.hang();
    uint64_t hung_at = b.now();
    banner = b.wait_prefix("ARMFW ", 1000);
    ASSERT_TRUE(banner);
    EXPECT_EQ(banner->substr(banner->rfind(' ') + 1), "watchdog");
    EXPECT_LE(b.now(), hung_at + 700 * ms);
    EXPECT_EQ(b.command("VER"), "ok");

    b.power_on_reset();
    banner = b.wait_prefix("ARMFW ", 100);
    ASSERT_TRUE(banner);
    EXPECT_EQ(banner->substr(banner->rfind(' ') + 1), "power");
}

TEST_F(Firmware, InjectedVoltagesComeBackAsRawValues)
{
    ok("$P=1");
    uint64_t last_t = 0;
    for (uint32_t mv : {0u, 1000u, 2500u, 3300u, 5000u}) {
        b.set_a0_mv(mv);
        b.wait_prefix("IR:", 100);  // may have been taken before the change
        auto line = b.wait_prefix("IR:", 100);
        ASSERT_TRUE(line);
        unsigned raw = 0, t = 0;
        ASSERT_EQ(std::sscanf(line->c_str(), "IR:%u,%u", &raw, &t), 2);
        // simavr converts with 1023 full scale against AVcc = 5000 mV.
        EXPECT_EQ(raw, mv * 1023 / 5000) << mv;
        if (last_t) {
            EXPECT_EQ(t - last_t, 38u * 2);  // two sample periods per step
        }
        last_t = t;
    }
    b.send("?");
    auto status = b.wait_prefix("<Idle|", 100);
    ASSERT_TRUE(status);
    EXPECT_NE(status->find("|IR:1023,"), std::string::npos) << *status;
}

TEST_F(Firmware, HostileBytesNeverMoveAServoOutsideItsLimits)
{
    const uint16_t lo[6] = {1000, 1050, 1100, 1150, 1200, 1250};
    const uint16_t hi[6] = {2000, 1950, 1900, 1850, 1800, 1750};
    for (int ch = 0; ch < 6; ch++)
        ok("$L" + std::to_string(ch) + "=" + std::to_string(lo[ch]) + "," + std::to_string(hi[ch]));
    ok("$B=20000");
    ok("$W=0");

    std::mt19937 rng(3);
    auto pick = [&](int n) { return int(rng() % unsigned(n)); };
    std::string hostile;
    while (hostile.size() < 100000) {
        switch (pick(6)) {
        case 0:  // raw random bytes
            for (int i = pick(40); i >= 0; i--)
                hostile.push_back(char(rng()));
            break;
        case 1:  // moves in and out of limits
            for (int n = pick(6); n >= 0; n--)
                hostile += "#" + std::to_string(pick(8)) + "P" + std::to_string(300 + pick(2400)) +
                           (pick(2) ? "S" + std::to_string(pick(5000)) : "");
            hostile += (pick(2) ? "T" + std::to_string(pick(3000)) : "") + "\r";
            break;
        case 2:  // overlong line
            hostile += std::string(81 + pick(200), char('0' + pick(10))) + "\n";
            break;
        case 3:  // corrupted checksum
            hostile += "#1P1500*" + std::to_string(1000 + pick(9000)) + "\r";
            break;
        case 4:  // real-time bytes, cancel, unlock
            hostile += std::string(1, "!?\x18"[pick(3)]) + (pick(2) ? "$X\r" : "");
            break;
        default:  // numbers too big for anything
            hostile += "#" + std::string(pick(12), '9') + "P" + std::string(pick(12), '9') + "\r";
        }
    }
    hostile.resize(100000);
    b.send(hostile);
    ASSERT_TRUE(b.run_until([&] { return b.sent_all(); }, 20000));
    b.run_ms(1000);  // let the replies drain: bytes that met a full RX ring were dropped
    b.send("\x18\r$X\rN9 VER\r");
    EXPECT_TRUE(b.wait_line([](const std::string &l) { return l == "ok N9"; }));
    EXPECT_EQ(b.bad_crc_lines(), 0);
    size_t pulses = 0;
    for (int ch = 0; ch < 6; ch++) {
        for (const auto &p : b.pulses(ch)) {
            ASSERT_GE(p.width + us, lo[ch] * us) << "channel " << ch;
            ASSERT_LE(p.width, hi[ch] * us + us) << "channel " << ch;
        }
        pulses += b.pulses(ch).size();
    }
    EXPECT_GT(pulses, 1000u);  // the fuzz did move servos
}
