#pragma once
// Observers of the device state. A subscriber gets a const snapshot and the event; if it causes
// another change while being told (a command that fails at once, say), that change is delivered
// after the current round rather than inside it, so no subscriber ever sees state mid-update.
#include <deque>
#include <functional>
#include <list>
#include <memory>

#include "device/device_event.hpp"
#include "device/device_state.hpp"

namespace armd::device {

using StateObserver = std::function<void(const DeviceState&, const DeviceEvent&)>;

// Unsubscribes when destroyed.
class Subscription {
public:
    Subscription() = default;
    explicit Subscription(std::function<void()> cancel) : cancel_(std::move(cancel)) {}
    Subscription(Subscription&& other) noexcept : cancel_(std::exchange(other.cancel_, nullptr)) {}
    Subscription& operator=(Subscription&& other) noexcept;
    Subscription(const Subscription&) = delete;
    Subscription& operator=(const Subscription&) = delete;
    ~Subscription() { reset(); }
    void reset();

private:
    std::function<void()> cancel_;
};

class StatePublisher {
public:
    Subscription subscribe(StateObserver observer);
    void publish(const DeviceState& state, DeviceEvent event);

private:
    struct Entry {
        StateObserver observer;
        bool active = true;
    };
    std::shared_ptr<std::list<Entry>> entries_ = std::make_shared<std::list<Entry>>();
    std::deque<DeviceEvent> queued_;
    bool delivering_ = false;
};

}  // namespace armd::device
