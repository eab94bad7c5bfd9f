#include "subscriber.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "broker.hpp"

namespace armd::mqtt::test {

Subscriber::Subscriber(std::uint16_t port, const std::string& client_id, const std::string& user, bool persistent) {
    mosquitto_lib_init();
    client_ = mosquitto_new(client_id.c_str(), !persistent, this);
    if (!user.empty()) mosquitto_username_pw_set(client_, user.c_str(), Broker::password(user).c_str());
    mosquitto_reconnect_delay_set(client_, 1, 1, false);
    mosquitto_connect_callback_set(client_, [](mosquitto*, void* self, int rc) {
        auto& s = *static_cast<Subscriber*>(self);
        std::lock_guard lock(s.mutex_);
        s.connack_ = rc;
        s.changed_.notify_all();
    });
    mosquitto_message_callback_set(client_, [](mosquitto*, void* self, const mosquitto_message* m) {
        auto& s = *static_cast<Subscriber*>(self);
        std::lock_guard lock(s.mutex_);
        s.messages_.push_back({m->topic, std::string(static_cast<const char*>(m->payload), static_cast<std::size_t>(m->payloadlen)), m->retain});
        s.changed_.notify_all();
    });
    mosquitto_publish_callback_set(client_, [](mosquitto*, void* self, int mid) {
        auto& s = *static_cast<Subscriber*>(self);
        std::lock_guard lock(s.mutex_);
        s.acked_.push_back(mid);
        s.changed_.notify_all();
    });
    EXPECT_EQ(mosquitto_connect_async(client_, "127.0.0.1", port, 10), MOSQ_ERR_SUCCESS);
    EXPECT_EQ(mosquitto_loop_start(client_), MOSQ_ERR_SUCCESS);
}

Subscriber::~Subscriber() {
    mosquitto_disconnect(client_);
    mosquitto_loop_stop(client_, false);
    mosquitto_destroy(client_);
}

std::optional<int> Subscriber::wait_connected(std::chrono::seconds deadline) {
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, deadline, [&] { return connack_.has_value(); });
    return connack_;
}

void Subscriber::subscribe(const std::string& pattern) {
    EXPECT_EQ(mosquitto_subscribe(client_, nullptr, pattern.c_str(), 1), MOSQ_ERR_SUCCESS) << pattern;
}

bool Subscriber::publish(const std::string& topic, const std::string& payload, bool wait_ack) {
    int mid = 0;
    if (mosquitto_publish(client_, &mid, topic.c_str(), static_cast<int>(payload.size()), payload.data(), 1, false) != MOSQ_ERR_SUCCESS)
        return false;
    if (!wait_ack) return true;
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, std::chrono::seconds(10), [&] { return std::ranges::find(acked_, mid) != acked_.end(); });
}

bool Subscriber::wait_for(const std::function<bool(const std::vector<Message>&)>& done, std::chrono::seconds deadline) {
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, deadline, [&] { return done(messages_); });
}

std::optional<Message> Subscriber::latest(const std::string& topic) {
    std::lock_guard lock(mutex_);
    for (auto it = messages_.rbegin(); it != messages_.rend(); ++it) {
        if (it->topic == topic) return *it;
    }
    return std::nullopt;
}

std::vector<Message> Subscriber::messages() {
    std::lock_guard lock(mutex_);
    return messages_;
}

}  // namespace armd::mqtt::test
