#pragma once
// One connection to the broker, through libmosquitto, kept up for as long as it lives: a thread
// of its own runs the protocol and reconnects after any failure (refused, lost, the broker not
// there yet) with a backoff from 0.25 s to 2 s, so a broker that comes back is found within 2 s.
// What happens on the wire is told on the caller's executor, never on that thread, so the
// owner's state stays single-threaded. Publishing is thread-safe in libmosquitto and done from
// the caller's thread.
#include <boost/asio/any_io_executor.hpp>

#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "common/result.hpp"
#include "mqtt/mqtt_config.hpp"

namespace armd::mqtt {

struct LinkEvents {
    std::function<void()> connected;                     // the broker accepted us (CONNACK 0)
    std::function<void(std::string why)> disconnected;   // refused, lost, or closed; a retry follows
    std::function<void(int mid)> acknowledged;           // a QoS 1 message's PUBACK
    std::function<void(std::string topic, std::string payload)> message;
};

// Set as the last will: the broker publishes it, retained, when the connection drops unasked.
struct Will {
    std::string topic;
    std::string payload;
};

class MqttLink {
public:
    // Error code "mqtt_failed" when libmosquitto refuses the settings (a CA file it cannot use).
    static Result<std::unique_ptr<MqttLink>> start(boost::asio::any_io_executor executor, const MqttConfig& config,
                                                   const Will& will, LinkEvents events);
    // Disconnects (no will: this is a clean goodbye) and joins the thread.
    ~MqttLink();
    MqttLink(const MqttLink&) = delete;
    MqttLink& operator=(const MqttLink&) = delete;

    // The message id (for `acknowledged`, QoS 1) or error "mqtt_not_connected", "mqtt_failed".
    Result<int> publish(const std::string& topic, std::string_view payload, int qos, bool retain);
    Status subscribe(const std::string& pattern, int qos);

    struct Impl;

private:
    explicit MqttLink(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace armd::mqtt
