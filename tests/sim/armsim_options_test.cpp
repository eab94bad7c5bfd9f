// armsim's board flags: which board, and the SSC-32U's baud and IR input, only with it.
#include "sim/armsim_options.hpp"

#include <gtest/gtest.h>

namespace armd::sim {
namespace {

Result<ArmsimOptions> parse(std::vector<std::string> args) { return parse_armsim_options(args, "/config"); }

// The usage error's first line: what was wrong.
std::string why(const Result<ArmsimOptions>& options) {
    EXPECT_FALSE(options.ok());
    if (options.ok()) return {};
    EXPECT_EQ(options.error().code, "usage");
    return options.error().message.substr(0, options.error().message.find('\n'));
}

TEST(ArmsimOptions, TheBotBoarduinoByDefault) {
    const auto options = parse({});
    ASSERT_TRUE(options.ok());
    EXPECT_EQ(options->sim.board, BoardKind::botboarduino);
}

TEST(ArmsimOptions, AnSsc32uWithItsBaudAndInputInAnyOrder) {
    const auto options = parse({"--ir-input", "C", "--baud", "38400", "--board", "ssc32u"});
    ASSERT_TRUE(options.ok());
    EXPECT_EQ(options->sim.board, BoardKind::ssc32u);
    EXPECT_EQ(options->sim.ssc32u.baud, 38400u);
    EXPECT_EQ(options->sim.ssc32u.ir_input, 'C');
    const auto defaults = parse({"--board", "ssc32u"});
    ASSERT_TRUE(defaults.ok());
    EXPECT_EQ(defaults->sim.ssc32u.baud, 9600u);
    EXPECT_EQ(defaults->sim.ssc32u.ir_input, 'A');
}

TEST(ArmsimOptions, BadValuesNameTheFlagAndWhatItTakes) {
    EXPECT_EQ(why(parse({"--board", "uno"})), "bad value for --board: uno (botboarduino or ssc32u)");
    EXPECT_EQ(why(parse({"--board", "ssc32u", "--baud", "57600"})), "bad value for --baud: 57600 (9600, 38400 or 115200)");
    EXPECT_EQ(why(parse({"--board", "ssc32u", "--ir-input", "I"})), "bad value for --ir-input: I (A..H)");
    EXPECT_EQ(why(parse({"--board", "ssc32u", "--ir-input", "AB"})), "bad value for --ir-input: AB (A..H)");
}

TEST(ArmsimOptions, Ssc32uFlagsNeedTheSsc32u) {
    EXPECT_EQ(why(parse({"--baud", "9600"})), "--baud needs --board ssc32u");
    EXPECT_EQ(why(parse({"--board", "botboarduino", "--ir-input", "B"})), "--ir-input needs --board ssc32u");
    EXPECT_EQ(why(parse({"--board", "ssc32u", "--firmware", "armfw.elf"})),
              "--board ssc32u takes no --firmware or --bootloader (the SSC-32U runs its own firmware)");
}

}  // namespace
}  // namespace armd::sim
