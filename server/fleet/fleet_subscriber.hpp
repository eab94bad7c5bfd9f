#pragma once
// The plant view kept up to date from a broker: one MqttLink (mqtt/mqtt_link.hpp) that
// subscribes to every cell's topics on each connection (its clean session keeps no
// subscription), with every message applied to a FleetView on the caller's executor. It only
// reads: a read-only user (the tests' `viewer`) is all it needs.
#include <boost/asio/any_io_executor.hpp>

#include <chrono>
#include <functional>
#include <memory>
#include <set>
#include <string>

#include "fleet/fleet_json.hpp"
#include "fleet/fleet_view.hpp"
#include "mqtt/mqtt_config.hpp"
#include "mqtt/mqtt_link.hpp"

namespace armd::fleet {

class FleetSubscriber {
public:
    // `changed` runs on the executor whenever what snapshot() shows may have changed. Error
    // "mqtt_failed" when libmosquitto refuses the settings (a CA file it cannot use).
    static Result<std::unique_ptr<FleetSubscriber>> start(boost::asio::any_io_executor executor,
                                                          const mqtt::MqttConfig& config, std::function<void()> changed);
    FleetSubscriber(const FleetSubscriber&) = delete;
    FleetSubscriber& operator=(const FleetSubscriber&) = delete;

    Snapshot snapshot(std::chrono::steady_clock::time_point now) const;
    const BrokerState& broker() const { return broker_; }

    // The last will MqttLink requires (see the .cpp for why it is this one).
    static mqtt::Will will(const mqtt::MqttConfig& config);

private:
    FleetSubscriber(const mqtt::MqttConfig& config, std::function<void()> changed);
    void on_connected();
    void on_disconnected(std::string why);
    void on_message(const std::string& topic, const std::string& payload);

    FleetView view_;
    BrokerState broker_;
    std::function<void()> changed_;
    std::set<std::string, std::less<>> reported_;  // topics whose bad message was logged once already
    std::unique_ptr<mqtt::MqttLink> link_;  // last: stopped first, so no event reaches a half-destroyed view
};

}  // namespace armd::fleet
