// Group moves rendered in the firmware's SSC-32 grammar (docs/protocol.md), as Device::move sends them.
#include <gtest/gtest.h>

#include <vector>

#include "device/move_command.hpp"

namespace armd::device {
namespace {

using std::chrono::milliseconds;

TEST(MoveCommand, GivesEachChannelItsSpeedCap) {
    const std::vector<arm::ServoTarget> group{{1, 1700, 500}, {2, 1420, 600}};
    EXPECT_EQ(move_command(group, milliseconds(0)), "#1P1700S500#2P1420S600");
}

TEST(MoveCommand, EndsASynchronisedGroupWithItsDuration) {
    const std::vector<arm::ServoTarget> group{{1, 1700, 0}, {2, 1420, 0}, {3, 905, 0}};
    EXPECT_EQ(move_command(group, milliseconds(340)), "#1P1700#2P1420#3P905T340");
}

TEST(MoveCommand, FitsFiveTimedChannelsIntoOneLineWithRoomForSequenceAndChecksum) {
    std::vector<arm::ServoTarget> group;
    for (int ch : {0, 1, 2, 3, 5}) group.push_back({ch, 2400, 0});
    EXPECT_LE(move_command(group, milliseconds(65535)).size(), kMaxCommandBytes);
}

}  // namespace
}  // namespace armd::device
