// The one place a board's kind is chosen: every URL form, and every mistake named.
#include <gtest/gtest.h>

#include "device/board_url.hpp"

namespace armd::device {
namespace {

TEST(BoardUrl, APlainPortIsArmdFirmware) {
    for (const char* url : {"/dev/ttyUSB0", "/dev/pts/7", "tcp://127.0.0.1:5555"}) {
        const auto board = parse_board_url(url);
        ASSERT_TRUE(board.ok()) << url;
        EXPECT_EQ(board->kind, BoardKind::botboarduino);
        EXPECT_EQ(board->transport, url);
        EXPECT_FALSE(board->baud);
    }
}

TEST(BoardUrl, Ssc32uWithoutParametersDetectsTheBaudAndReadsInputA) {
    const auto board = parse_board_url("ssc32u:/dev/ttyUSB0");
    ASSERT_TRUE(board.ok());
    EXPECT_EQ(board->kind, BoardKind::ssc32u);
    EXPECT_EQ(board->transport, "/dev/ttyUSB0");
    EXPECT_FALSE(board->baud);
    EXPECT_EQ(board->ir_input, 'A');
}

TEST(BoardUrl, Ssc32uTakesItsBaudAndInput) {
    const auto board = parse_board_url("ssc32u:tcp://10.0.0.2:4000?baud=115200&ir=C");
    ASSERT_TRUE(board.ok());
    EXPECT_EQ(board->transport, "tcp://10.0.0.2:4000");
    EXPECT_EQ(board->baud, 115200u);
    EXPECT_EQ(board->ir_input, 'C');
}

TEST(BoardUrl, EveryMistakeIsNamed) {
    const std::pair<const char*, const char*> cases[] = {
        {"", "empty"},
        {"ssc32u:", "no port"},
        {"ssc32u:/dev/ttyUSB0?baud=57600", "baud must be 9600, 38400 or 115200"},
        {"ssc32u:/dev/ttyUSB0?baud=96OO", "baud must be"},
        {"ssc32u:/dev/ttyUSB0?ir=J", "ir must name an analog input A..H"},
        {"ssc32u:/dev/ttyUSB0?ir=", "ir must name"},
        {"ssc32u:/dev/ttyUSB0?speed=9600", "unknown parameter 'speed'"},
    };
    for (const auto& [url, why] : cases) {
        const auto board = parse_board_url(url);
        ASSERT_FALSE(board.ok()) << url;
        EXPECT_EQ(board.error().code, "bad_url") << url;
        EXPECT_NE(board.error().message.find(why), std::string::npos) << url << ": " << board.error().message;
    }
}

}  // namespace
}  // namespace armd::device
