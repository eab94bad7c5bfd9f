#pragma once
// Named topics pushed to WebSocket clients. Publishing never blocks and never waits for a client:
// each client has its own bounded outbox. A "sample" topic (IR, joints) keeps only the latest
// frame per client, so a slow client skips intermediate samples; an "event" topic (job
// transitions, sorted objects, link state) must not lose frames, so an overflowing client is
// dropped rather than allowed to hold anything up. Beast-free: the session drains the outbox.
#include <nlohmann/json_fwd.hpp>

#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "common/result.hpp"

namespace armd::api {

enum class TopicKind { sample, event };

// One serialised frame, shared by every client it goes to.
using Frame = std::shared_ptr<const std::string>;

// A client's outbox: subscriptions, per-topic throttle, latest sample per topic, event queue.
class Outbox {
public:
    using Clock = std::chrono::steady_clock;
    struct Idle {};
    // What the writer should do next: send a frame, wait until a throttled sample is due, or idle.
    using Next = std::variant<Idle, Frame, Clock::time_point>;

    // `wake` is called when a frame arrives for an idle writer; `overflow` once when the event
    // queue exceeds `event_capacity`.
    Outbox(std::size_t event_capacity, std::function<void()> wake, std::function<void()> overflow);

    // 0 Hz means unthrottled. Throttling applies to sample topics only; events are never dropped.
    void subscribe(const std::string& topic, TopicKind kind, double max_rate_hz);
    void unsubscribe(const std::string& topic);
    bool subscribed(std::string_view topic) const;

    void offer(const std::string& topic, TopicKind kind, const Frame& frame);
    // A direct reply to this client (auth_ok, errors); queued with the events.
    void push_direct(Frame frame);
    Next next(Clock::time_point now);

    bool overflowed() const { return overflowed_; }
    std::uint64_t dropped_samples() const { return dropped_samples_; }

private:
    struct Subscription {
        TopicKind kind;
        Clock::duration min_interval{};
        std::optional<Clock::time_point> last_sent;
        Frame pending;
    };

    void enqueue_event(Frame frame);
    void notify();

    std::size_t event_capacity_;
    std::function<void()> wake_;
    std::function<void()> overflow_;
    std::map<std::string, Subscription, std::less<>> subscriptions_;
    std::deque<Frame> events_;
    bool overflowed_ = false;
    bool waiting_ = true;  // the writer found nothing last time and waits for a wake
    std::uint64_t dropped_samples_ = 0;
};

class Hub {
public:
    using Clock = std::chrono::system_clock;

    // Topics are fixed up front so a typo in a subscribe message is reported, not silently empty.
    void add_topic(std::string name, TopicKind kind);
    std::optional<TopicKind> topic_kind(std::string_view name) const;

    // Sends `{"topic","data","seq","t"}` to every subscriber; seq counts per topic from 1 so a
    // client can see what it skipped, t is Unix time in seconds. Error unknown_topic.
    Status publish(std::string_view topic, const nlohmann::json& data);

    // The hub holds outboxes weakly: a session that ends simply stops receiving.
    void attach(const std::shared_ptr<Outbox>& outbox);
    std::size_t client_count();

private:
    struct Topic {
        TopicKind kind;
        std::uint64_t seq = 0;
    };

    std::map<std::string, Topic, std::less<>> topics_;
    std::vector<std::weak_ptr<Outbox>> outboxes_;
};

}  // namespace armd::api
