// Steps rendered in the firmware's SSC-32 grammar (docs/protocol.md).
#include <gtest/gtest.h>

#include "motion/wire_command.hpp"

namespace armd::motion {
namespace {

TEST(WireCommand, GivesEachChannelItsSpeedCap) {
    MotionStep step;
    step.targets = {{1, 1700, 500}, {2, 1420, 600}};
    EXPECT_EQ(wire_command(step), "#1P1700S500#2P1420S600");
}

TEST(WireCommand, EndsASynchronisedGroupWithItsDuration) {
    MotionStep step;
    step.targets = {{1, 1700, 0}, {2, 1420, 0}, {3, 905, 0}};
    step.duration_ms = 340;
    EXPECT_EQ(wire_command(step), "#1P1700#2P1420#3P905T340");
}

TEST(WireCommand, FitsFiveTimedChannelsIntoOneLineWithRoomForSequenceAndChecksum) {
    MotionStep step;
    for (int ch : {0, 1, 2, 3, 5}) step.targets.push_back({ch, 2400, 0});
    step.duration_ms = 65535;
    EXPECT_LE(wire_command(step).size(), kMaxCommandBytes);
}

}  // namespace
}  // namespace armd::motion
