#include "device/state_publisher.hpp"

namespace armd::device {

Subscription& Subscription::operator=(Subscription&& other) noexcept {
    if (this != &other) {
        reset();
        cancel_ = std::exchange(other.cancel_, nullptr);
    }
    return *this;
}

void Subscription::reset() {
    if (cancel_) std::exchange(cancel_, nullptr)();
}

Subscription StatePublisher::subscribe(StateObserver observer) {
    entries_->push_back({std::move(observer), true});
    const auto it = std::prev(entries_->end());
    std::weak_ptr<std::list<Entry>> weak = entries_;
    // Marked inactive rather than erased so a round in progress keeps valid iterators.
    return Subscription([weak, it] {
        if (auto entries = weak.lock()) it->active = false;
    });
}

void StatePublisher::publish(const DeviceState& state, DeviceEvent event) {
    queued_.push_back(std::move(event));
    if (delivering_) return;
    delivering_ = true;
    while (!queued_.empty()) {
        const DeviceEvent next = std::move(queued_.front());
        queued_.pop_front();
        for (auto& entry : *entries_) {
            if (entry.active) entry.observer(state, next);
        }
    }
    std::erase_if(*entries_, [](const Entry& e) { return !e.active; });
    delivering_ = false;
}

}  // namespace armd::device
