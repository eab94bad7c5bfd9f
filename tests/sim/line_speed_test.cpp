// Two UARTs at different speeds, decoded bit by bit: what a port opened at the wrong baud reads.
#include <gtest/gtest.h>

#include "sim/line_speed.hpp"

namespace armd::sim {
namespace {

const std::string kLine = "ARMFW 1.0.0 proto 1 ch 6\r\n";

TEST(LineSpeed, TheSameSpeedPassesEveryByte) {
    EXPECT_EQ(reframe(kLine, 115200, 115200), kLine);
    const std::string all = [] {
        std::string bytes;
        for (int b = 0; b < 256; ++b) bytes.push_back(static_cast<char>(b));
        return bytes;
    }();
    EXPECT_EQ(reframe(all, 57600, 57600), all);
}

// A 16 MHz AVR runs 57,600 and 115,200 2.1 % fast (UBRR 16); a receiver samples mid-bit, so the
// drift over a frame stays under half a bit and every byte arrives.
TEST(LineSpeed, TwoPerCentOffStillDecodes) {
    EXPECT_EQ(reframe(kLine, 117647, 115200), kLine);
    EXPECT_EQ(reframe(kLine, 115200, 117647), kLine);
    EXPECT_EQ(across_line(kLine, 58823, 57600u), kLine);
}

TEST(LineSpeed, TwiceTooFastOrSlowIsGarbage) {
    const std::string fast = reframe(kLine, 115200, 57600);
    const std::string slow = reframe(kLine, 57600, 115200);
    EXPECT_NE(fast, kLine);
    EXPECT_NE(slow, kLine);
    // Read at half speed, a frame spans two sent ones: about half as many bytes come out.
    EXPECT_LT(fast.size(), kLine.size() * 3 / 4);
    EXPECT_EQ(fast.find("ARMFW"), std::string::npos);
    EXPECT_EQ(slow.find("ARMFW"), std::string::npos);
}

TEST(LineSpeed, ALineWithoutASpeedIsPassedAsIs) {
    EXPECT_EQ(across_line(kLine, 115200, std::nullopt), kLine);
    EXPECT_EQ(across_line("", 115200, 9600u), "");
}

// 10 bits a byte: at 9600 baud a byte's stop bit ends 1041.7 µs after its start bit began.
TEST(PacedLine, EachByteArrivesAFrameAfterTheOneBefore) {
    PacedLine line;
    line.set_baud(9600);
    line.push("abc", 10'000);
    EXPECT_EQ(line.arrived(11'000), "");
    EXPECT_EQ(line.arrived(11'042), "a");
    EXPECT_EQ(line.arrived(13'000), "b");
    EXPECT_EQ(line.arrived(13'125), "c");
    EXPECT_TRUE(line.empty());
}

TEST(PacedLine, BytesWrittenWhileTheLineIsBusyQueueBehindTheRest) {
    PacedLine line;
    line.set_baud(9600);
    line.push("ab", 0);
    line.push("c", 500);  // behind b, not 1.04 ms after its own write
    EXPECT_EQ(line.arrived(3'000), "ab");
    EXPECT_EQ(line.arrived(3'124), "");
    EXPECT_EQ(line.arrived(3'125), "c");
}

TEST(PacedLine, AnIdleLineStartsTheNextByteWhenItIsWritten) {
    PacedLine line;
    line.set_baud(115'200);
    line.push("a", 0);
    EXPECT_EQ(line.arrived(1'000), "a");
    line.push("b", 50'000);
    EXPECT_EQ(line.arrived(50'086), "");
    EXPECT_EQ(line.arrived(50'087), "b");
}

}  // namespace
}  // namespace armd::sim
