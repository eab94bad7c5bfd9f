// avrdude's messages, as Debian's avrdude 7.1 prints them, turned into stable error codes.
#include <gtest/gtest.h>

#include "flash/avrdude.hpp"

namespace armd::flash {
namespace {

const AvrdudeRequest kRequest{.port = "/dev/ttyUSB0", .baud = 57600, .hex = "armfw.hex"};

std::string code_of(const std::string& output) { return classify_avrdude_failure(output, kRequest).code; }

TEST(AvrdudeFailure, NoAnswerIsNotInSyncAndNamesPortAndSpeed) {
    const auto error = classify_avrdude_failure(
        "avrdude error: programmer is not responding\n"
        "avrdude warning: attempt 2 of 2: not in sync: resp=0x00\n"
        "avrdude error: unable to open programmer arduino on port /dev/ttyUSB0\n",
        kRequest);
    EXPECT_EQ(error.code, "not_in_sync");
    EXPECT_NE(error.message.find("/dev/ttyUSB0 at 57600 baud"), std::string::npos) << error.message;
}

TEST(AvrdudeFailure, EachKnownMessageHasItsCode) {
    EXPECT_EQ(code_of("avrdude OS error: cannot open port /dev/ttyUSB0: Permission denied\n"), "open_failed");
    EXPECT_EQ(code_of("avrdude error: Expected signature for ATmega328P is 1E 95 0F\n"), "wrong_mcu");
    EXPECT_EQ(code_of("Writing | #### | 100% 1.7s\nReading | ####\n"
                      "avrdude error: verification error, first mismatch at byte 0x0100\n"),
              "verify_failed");
    EXPECT_EQ(code_of("Writing | ##########\navrdude error: programmer is not responding\n"), "flash_interrupted");
    EXPECT_EQ(code_of("Writing | ##########\navrdude error: unable to write to port\n"), "flash_interrupted");
    EXPECT_EQ(code_of("avrdude error: something new\n"), "flash_failed");
}

TEST(AvrdudeFailure, TheMessageQuotesAvrdudesLastError) {
    const auto error = classify_avrdude_failure("avrdude error: first\navrdude error: the last one\n", kRequest);
    EXPECT_EQ(error.message, "avrdude error: the last one");
}

}  // namespace
}  // namespace armd::flash
