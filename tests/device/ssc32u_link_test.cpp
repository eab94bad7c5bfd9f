// The SSC-32U's link alone, against the simulated board behind a real pty: finding its baud, a
// wrong one named, a group read back at its target, and what the board cannot do refused.
#include "link_rig.hpp"

namespace armd::device {
namespace {

using testing::LinkRig;
using testing::UrlForm;
using namespace std::chrono_literals;

sim::SimOptions ssc32u_at(std::uint32_t baud) {
    auto options = LinkRig::fast();
    options.board = sim::BoardKind::ssc32u;
    options.ssc32u.baud = baud;
    return options;
}

TEST(Ssc32uLink, FindsTheBaudTheBoardIsSetTo) {
    LinkRig rig("empty-area", ssc32u_at(38400), false, UrlForm{"ssc32u:", ""});
    rig.run([&]() -> boost::asio::awaitable<void> {
        co_await rig.ready();
        const auto& state = rig.device.state();
        EXPECT_EQ(state.board, BoardKind::ssc32u);
        EXPECT_EQ(state.baud, 38400u);
        EXPECT_NE(state.reason.find("at 38400 baud"), std::string::npos) << state.reason;
        CO_ASSERT_TRUE(state.banner.has_value());
        EXPECT_TRUE(state.banner->firmware_version.starts_with("SSC32")) << state.banner->firmware_version;
    });
}

TEST(Ssc32uLink, ABaudNamedWrongIsAClearError) {
    LinkRig rig("empty-area", ssc32u_at(9600), false, UrlForm{"ssc32u:", "?baud=115200"});
    rig.run([&]() -> boost::asio::awaitable<void> {
        rig.device.start();
        const auto ready = co_await rig.device.wait_ready(3s);
        EXPECT_FALSE(ready.ok()) << "a board at 9600 answered at 115200";
        const auto& reason = rig.device.state().reason;
        EXPECT_NE(reason.find("no SSC-32U answered VER"), std::string::npos) << reason;
        EXPECT_NE(reason.find("115200"), std::string::npos) << reason;
    });
}

TEST(Ssc32uLink, AGroupEndsReadBackAtItsTargetAndWhatTheBoardCannotDoIsRefused) {
    LinkRig rig("empty-area", ssc32u_at(9600), false, UrlForm{"ssc32u:", ""});
    rig.run([&]() -> boost::asio::awaitable<void> {
        co_await rig.ready();
        const std::vector<arm::ServoTarget> group{{0, 1600, 0}, {1, 1500, 0}};
        const auto moved = co_await rig.device.move(group, 300ms);
        CO_ASSERT_TRUE(moved.ok(), moved.error().message);
        const auto finished = co_await rig.device.wait_move_finished(5s);
        CO_ASSERT_TRUE(finished.ok(), finished.error().message);
        EXPECT_EQ(rig.device.state().pulses_us[0], 1600);
        EXPECT_EQ(rig.device.state().pulses_us[1], 1500);
        const auto truth = rig.sim.truth();
        EXPECT_NEAR(truth["servos"][0]["commanded_us"].get<double>(), 1600, 1) << truth["servos"].dump();

        const std::vector<arm::ServoTarget> beyond{{0, 3000, 0}};
        const auto outside = co_await rig.device.move(beyond, 0ms);
        EXPECT_EQ(outside.error().code, errors::invalid_argument);
        EXPECT_EQ((co_await rig.device.save_settings()).error().code, errors::unsupported);
        EXPECT_EQ((co_await rig.device.send("$$")).error().code, errors::unsupported);
    });
}

}  // namespace
}  // namespace armd::device
