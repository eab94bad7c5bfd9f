#pragma once
// Subscribers to one kind of event (job snapshots, sorted objects, flash progress). Delivery is
// synchronous on the io_context thread; a subscriber may unsubscribe, even itself, while being
// told.
#include <functional>
#include <list>
#include <memory>

#include "device/state_publisher.hpp"

namespace armd::device {

template <typename Event>
class Observers {
public:
    using Observer = std::function<void(const Event&)>;

    Subscription subscribe(Observer observer) {
        auto entry = entries_->insert(entries_->end(), std::make_shared<Observer>(std::move(observer)));
        std::weak_ptr<std::list<std::shared_ptr<Observer>>> list = entries_;
        return Subscription([list, entry] {
            if (auto l = list.lock()) l->erase(entry);
        });
    }

    void publish(const Event& event) const {
        // A copy: subscribers may come and go while being told.
        const auto current = *entries_;
        for (const auto& observer : current) (*observer)(event);
    }

private:
    std::shared_ptr<std::list<std::shared_ptr<Observer>>> entries_ =
        std::make_shared<std::list<std::shared_ptr<Observer>>>();
};

}  // namespace armd::device
