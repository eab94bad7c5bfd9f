#include "device/state_publisher.hpp"

#include <gtest/gtest.h>

namespace armd::device {
namespace {

TEST(StatePublisher, DeliversToEverySubscriberUntilUnsubscribed) {
    StatePublisher publisher;
    DeviceState state;
    int a = 0, b = 0;
    auto sa = publisher.subscribe([&](const DeviceState&, const DeviceEvent&) { ++a; });
    auto sb = publisher.subscribe([&](const DeviceState&, const DeviceEvent&) { ++b; });
    publisher.publish(state, {EventKind::status, {}});
    sb.reset();
    publisher.publish(state, {EventKind::status, {}});
    EXPECT_EQ(a, 2);
    EXPECT_EQ(b, 1);
}

TEST(StatePublisher, AChangeCausedWhileDeliveringIsDeliveredAfterTheRound) {
    StatePublisher publisher;
    DeviceState state;
    std::vector<std::string> seen;
    bool nested = false;
    auto first = publisher.subscribe([&](const DeviceState& s, const DeviceEvent& e) {
        seen.push_back("first:" + e.detail);
        if (!nested) {
            nested = true;
            publisher.publish(s, {EventKind::counters, "inner"});
        }
    });
    auto second = publisher.subscribe([&](const DeviceState&, const DeviceEvent& e) { seen.push_back("second:" + e.detail); });
    publisher.publish(state, {EventKind::status, "outer"});
    EXPECT_EQ(seen, (std::vector<std::string>{"first:outer", "second:outer", "first:inner", "second:inner"}));
}

TEST(StatePublisher, UnsubscribingDuringARoundIsSafe) {
    StatePublisher publisher;
    DeviceState state;
    int later = 0;
    Subscription second;
    auto first = publisher.subscribe([&](const DeviceState&, const DeviceEvent&) { second.reset(); });
    second = publisher.subscribe([&](const DeviceState&, const DeviceEvent&) { ++later; });
    publisher.publish(state, {EventKind::status, {}});
    EXPECT_EQ(later, 0);
}

}  // namespace
}  // namespace armd::device
