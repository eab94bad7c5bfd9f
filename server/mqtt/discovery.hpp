#pragma once
// Home Assistant's MQTT discovery (docs/fleet.md "Home Assistant"): one retained config message
// per sensor under <discovery_prefix>/sensor/<node>/<sensor>/config, each reading its value out
// of the cell's own retained topics, available while `online` says so.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "mqtt/mqtt_config.hpp"

namespace armd::mqtt {

struct DiscoveryMessage {
    std::string topic;
    nlohmann::json config;
};

// The IR distance, the link's and the job's state, and the history's objects per class and
// outcome. Empty when discovery is off (an empty discovery prefix).
std::vector<DiscoveryMessage> discovery_messages(const MqttConfig& config);

}  // namespace armd::mqtt
