#pragma once
// A plain MQTT client for the tests, on libmosquitto's own thread: it keeps every message it
// receives, and the tests wait on them with a deadline (a condition variable, never a sleep).
// A persistent session (clean_session false, QoS 1) when asked, so that messages published
// while it was cut off from a restarted broker still reach it.
#include <mosquitto.h>

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace armd::mqtt::test {

struct Message {
    std::string topic;
    std::string payload;
    bool retained = false;
};

class Subscriber {
public:
    // user empty: anonymous.
    Subscriber(std::uint16_t port, const std::string& client_id, const std::string& user, bool persistent = false);
    ~Subscriber();

    // CONNACK's code (0 accepted) once the broker answered, or nullopt at the deadline.
    std::optional<int> wait_connected(std::chrono::seconds deadline = std::chrono::seconds(10));
    void subscribe(const std::string& pattern);
    // True once sent with QoS 1, and with wait_ack once the broker acknowledged it.
    bool publish(const std::string& topic, const std::string& payload, bool wait_ack = true);

    // Waits until `done` holds for the messages so far; false at the deadline.
    bool wait_for(const std::function<bool(const std::vector<Message>&)>& done,
                  std::chrono::seconds deadline = std::chrono::seconds(30));
    // The latest message on `topic`, if any.
    std::optional<Message> latest(const std::string& topic);
    std::vector<Message> messages();

private:
    mosquitto* client_ = nullptr;
    std::mutex mutex_;
    std::condition_variable changed_;
    std::vector<Message> messages_;
    std::optional<int> connack_;
    std::vector<int> acked_;
};

}  // namespace armd::mqtt::test
