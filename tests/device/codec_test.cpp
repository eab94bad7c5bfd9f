#include <gtest/gtest.h>

#include <set>

#include "device/command_error.hpp"
#include "device/crc16.hpp"
#include "device/device_messages.hpp"
#include "device/line_framing.hpp"

namespace armd::device {
namespace {

TEST(Crc16, MatchesTheCheckValue) { EXPECT_EQ(crc16_ccitt_false("123456789"), 0x29B1); }

TEST(Framing, FramesACommandWithItsNumberAndChecksum) {
    const auto line = frame_command(12, "#0P1500");
    EXPECT_TRUE(line.starts_with("N12 #0P1500*"));
    EXPECT_EQ(line.back(), '\n');
    EXPECT_EQ(checked_body(line.substr(0, line.size() - 1)), "N12 #0P1500");
}

TEST(Framing, RefusesABadChecksum) {
    auto line = frame_command(3, "H");
    line.pop_back();
    line[1] = '4';
    EXPECT_FALSE(checked_body(line));
    EXPECT_FALSE(checked_body("ok"));
    EXPECT_FALSE(checked_body("ok*12G4"));
}

TEST(Splitter, SplitsOnCrOrLfAndDropsOverlongLines) {
    LineSplitter splitter(8);
    auto lines = splitter.feed("ok\r\nab");
    ASSERT_EQ(lines.size(), 1u);
    lines = splitter.feed("c\n0123456789\nx\n");
    ASSERT_EQ(lines.size(), 2u);
    EXPECT_EQ(lines[0], "abc");
    EXPECT_EQ(lines[1], "x");
    EXPECT_EQ(splitter.overlong_lines(), 1u);
}

TEST(Messages, ParsesReplies) {
    const auto ok = std::get<ReplyLine>(parse_device_line("ok N7"));
    EXPECT_TRUE(ok.ok);
    EXPECT_EQ(ok.seq, 7);
    const auto err = std::get<ReplyLine>(parse_device_line("error:6 N8 pulse outside limits"));
    EXPECT_FALSE(err.ok);
    EXPECT_EQ(err.code, 6);
    EXPECT_EQ(err.seq, 8);
    EXPECT_EQ(err.text, "pulse outside limits");
    const auto bare = std::get<ReplyLine>(parse_device_line("error:1 bad checksum"));
    EXPECT_FALSE(bare.seq);
}

TEST(Messages, ParsesTheBanner) {
    const auto b = std::get<BannerLine>(
        parse_device_line("ARMFW 1.0.0 proto 1 ch 6 caps crc,seq,ir,wdt,eeprom reset external"));
    EXPECT_EQ(b.firmware_version, "1.0.0");
    EXPECT_EQ(b.protocol, 1);
    EXPECT_EQ(b.channels, 6);
    EXPECT_EQ(b.reset_cause, "external");
}

TEST(Messages, ParsesAStatusReport) {
    const auto s = std::get<StatusLine>(parse_device_line("<Run|P:1512,1500,1500,0,0,0|M:100000|IR:311,10432|T:10450>"));
    EXPECT_EQ(s.state, FirmwareState::run);
    EXPECT_EQ(s.pulses_us[0], 1512);
    EXPECT_TRUE(s.moving[0]);
    EXPECT_FALSE(s.moving[1]);
    EXPECT_EQ(s.ir_raw, 311);
    EXPECT_EQ(s.now_ms, 10450u);
}

TEST(Messages, ParsesIrAndAlarmsAndKeepsTheRestAsText) {
    EXPECT_EQ(std::get<IrLine>(parse_device_line("IR:356,99")).raw, 356);
    EXPECT_EQ(std::get<AlarmLine>(parse_device_line("ALARM:2 host watchdog")).code, 2);
    EXPECT_EQ(std::get<TextLine>(parse_device_line("$L0=500,2500")).text, "$L0=500,2500");
    EXPECT_TRUE(std::holds_alternative<TextLine>(parse_device_line("<Run|P:1>")));
}

TEST(CommandError, NamesFirmwareCodesAndReadsThemBack) {
    const auto e = errors::firmware_error(6, "pulse outside limits");
    EXPECT_EQ(e.code, "pulse_out_of_limits");
    EXPECT_EQ(e.message, "error:6 pulse outside limits");
    EXPECT_EQ(errors::firmware_code(e), FW_ERR_LIMITS);
    EXPECT_FALSE(errors::firmware_code(make_error(errors::timeout, "no reply")));
}

TEST(CommandError, EveryFirmwareStatusHasItsOwnCodeAndTheFieldsAtFaultAreNamed) {
    std::set<std::string_view> codes;
    for (int status = FW_OK + 1; status < FW_STATUS_COUNT; ++status) {
        const auto& kind = errors::firmware_error_kind(status);
        EXPECT_EQ(kind.status, status);
        EXPECT_TRUE(codes.insert(kind.code).second) << kind.code;
        EXPECT_EQ(errors::firmware_code(errors::firmware_error(status, "")), kind.status);
    }
    EXPECT_EQ(errors::firmware_error_kind(FW_ERR_CHANNEL).field, "channel");
    EXPECT_EQ(errors::firmware_error_kind(FW_ERR_LIMITS).field, "pulse_us");
    EXPECT_EQ(errors::firmware_error_kind(FW_ERR_BUDGET).field, "");
    EXPECT_EQ(errors::firmware_error(99, "new").code, "firmware_error") << std::string_view("a newer firmware's code");
    EXPECT_FALSE(errors::firmware_code(errors::firmware_error(99, "new")));
}

TEST(CommandError, OnlyLinesTheWireDamagedAreSentAgain) {
    for (int status = FW_OK + 1; status < FW_STATUS_COUNT; ++status) {
        const bool damaged = status == FW_ERR_CHECKSUM || status == FW_ERR_LINE_TOO_LONG || status == FW_ERR_MALFORMED;
        EXPECT_EQ(errors::firmware_error_kind(status).garbled, damaged) << status;
    }
}

}  // namespace
}  // namespace armd::device
