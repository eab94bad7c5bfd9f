// The firmware core behind the simulated board: boot delay, banner, frames, bytes lost in reset.
#include "sim/core_board.hpp"

#include <gtest/gtest.h>

#include "device/device_messages.hpp"
#include "device/line_framing.hpp"

namespace armd::sim {
namespace {

struct Capture {
    std::string bytes;
    std::vector<device::DeviceLine> lines() {
        device::LineSplitter splitter;
        std::vector<device::DeviceLine> out;
        for (const auto& line : splitter.feed(bytes)) {
            const auto body = device::checked_body(line);
            EXPECT_TRUE(body.has_value()) << line;
            if (body) out.push_back(device::parse_device_line(*body));
        }
        return out;
    }
};

TEST(CoreBoard, PrintsTheBannerAfterTheBootDelay) {
    CoreBoard board(500);
    Capture out;
    board.set_output([&](std::string_view b) { out.bytes += b; });
    board.reset(FW_RESET_EXTERNAL, 0);
    board.advance_to(499);
    EXPECT_TRUE(out.bytes.empty());
    board.advance_to(520);
    const auto lines = out.lines();
    ASSERT_EQ(lines.size(), 1u);
    const auto* banner = std::get_if<device::BannerLine>(&lines[0]);
    ASSERT_NE(banner, nullptr);
    EXPECT_EQ(banner->protocol, 1);
    EXPECT_EQ(banner->reset_cause, "external");
}

TEST(CoreBoard, BytesDuringResetAreLostAndLaterOnesAnswered) {
    CoreBoard board(100);
    Capture out;
    board.set_output([&](std::string_view b) { out.bytes += b; });
    board.reset(FW_RESET_EXTERNAL, 0);
    board.receive("VER\n", 10);
    board.advance_to(200);
    out.bytes.clear();
    board.receive(device::frame_command(7, "#0P1500"), 210);
    const auto lines = out.lines();
    ASSERT_EQ(lines.size(), 1u);
    const auto* reply = std::get_if<device::ReplyLine>(&lines[0]);
    ASSERT_NE(reply, nullptr);
    EXPECT_TRUE(reply->ok);
    EXPECT_EQ(reply->seq, 7);
    board.advance_to(260);
    EXPECT_DOUBLE_EQ(board.pulses_us()[0], 1500.0);
}

TEST(CoreBoard, ResetMakesEveryServoLimp) {
    CoreBoard board(100);
    board.advance_to(200);
    board.receive(device::frame_command(1, "#0P1500"), 200);
    board.advance_to(260);
    ASSERT_DOUBLE_EQ(board.pulses_us()[0], 1500.0);
    board.reset(FW_RESET_EXTERNAL, 300);
    EXPECT_DOUBLE_EQ(board.pulses_us()[0], 0.0);
}

}  // namespace
}  // namespace armd::sim
