#include "api/ws_hub.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>

namespace armd::api {

Outbox::Outbox(std::size_t event_capacity, std::function<void()> wake,
               std::function<void()> overflow)
    : event_capacity_(event_capacity), wake_(std::move(wake)), overflow_(std::move(overflow)) {}

void Outbox::subscribe(const std::string& topic, TopicKind kind, double max_rate_hz) {
    Subscription& sub = subscriptions_[topic];
    sub.kind = kind;
    sub.min_interval = max_rate_hz > 0
                           ? std::chrono::duration_cast<Clock::duration>(
                                 std::chrono::duration<double>(1.0 / max_rate_hz))
                           : Clock::duration::zero();
}

void Outbox::unsubscribe(const std::string& topic) { subscriptions_.erase(topic); }

bool Outbox::subscribed(std::string_view topic) const {
    return subscriptions_.find(topic) != subscriptions_.end();
}

void Outbox::notify() {
    if (!waiting_) return;
    waiting_ = false;
    wake_();
}

void Outbox::enqueue_event(Frame frame) {
    if (overflowed_) return;
    if (events_.size() >= event_capacity_) {
        overflowed_ = true;
        events_.clear();
        overflow_();
        return;
    }
    events_.push_back(std::move(frame));
    notify();
}

void Outbox::offer(const std::string& topic, TopicKind kind, const Frame& frame) {
    const auto it = subscriptions_.find(topic);
    if (it == subscriptions_.end()) return;
    if (kind == TopicKind::event) {
        enqueue_event(frame);
        return;
    }
    if (it->second.pending) ++dropped_samples_;
    it->second.pending = frame;
    notify();
}

void Outbox::push_direct(Frame frame) { enqueue_event(std::move(frame)); }

Outbox::Next Outbox::next(Clock::time_point now) {
    if (!events_.empty()) {
        Frame frame = std::move(events_.front());
        events_.pop_front();
        return frame;
    }
    std::optional<Clock::time_point> earliest;
    for (auto& [name, sub] : subscriptions_) {
        if (!sub.pending) continue;
        const auto due = sub.last_sent ? *sub.last_sent + sub.min_interval : now;
        if (due <= now) {
            sub.last_sent = now;
            return std::exchange(sub.pending, nullptr);
        }
        if (!earliest || due < *earliest) earliest = due;
    }
    // Waiting, even if only for a throttled sample: a new event must cut the wait short.
    waiting_ = true;
    if (earliest) return *earliest;
    return Idle{};
}

void Hub::add_topic(std::string name, TopicKind kind) {
    topics_.insert_or_assign(std::move(name), Topic{kind});
}

std::optional<TopicKind> Hub::topic_kind(std::string_view name) const {
    const auto it = topics_.find(name);
    if (it == topics_.end()) return std::nullopt;
    return it->second.kind;
}

Status Hub::publish(std::string_view name, const nlohmann::json& data) {
    const auto it = topics_.find(name);
    if (it == topics_.end()) {
        return make_error("unknown_topic", "no topic named " + std::string(name));
    }
    const double t = std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
    const nlohmann::json message{
        {"topic", it->first}, {"data", data}, {"seq", ++it->second.seq}, {"t", t}};
    const Frame frame = std::make_shared<const std::string>(message.dump());
    std::erase_if(outboxes_, [](const auto& weak) { return weak.expired(); });
    // Copied first: a client's overflow handler may end its session while we iterate.
    const auto targets = outboxes_;
    for (const auto& weak : targets) {
        if (auto outbox = weak.lock()) outbox->offer(it->first, it->second.kind, frame);
    }
    return Ok{};
}

void Hub::attach(const std::shared_ptr<Outbox>& outbox) { outboxes_.push_back(outbox); }

std::size_t Hub::client_count() {
    std::erase_if(outboxes_, [](const auto& weak) { return weak.expired(); });
    return outboxes_.size();
}

}  // namespace armd::api
