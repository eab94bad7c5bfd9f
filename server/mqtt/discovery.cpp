#include "mqtt/discovery.hpp"

#include <cctype>

namespace armd::mqtt {

namespace {

using nlohmann::json;

// Home Assistant's node and object ids take [a-zA-Z0-9_-] only.
std::string node_id(const std::string& cell) {
    std::string id = "armd_";
    for (const char c : cell) id += std::isalnum(static_cast<unsigned char>(c)) || c == '-' ? c : '_';
    return id;
}

struct Sensor {
    const char* id;
    const char* name;
    const char* topic;  // the cell's topic it reads
    const char* value_template;
    const char* unit = nullptr;
    const char* device_class = nullptr;
    const char* state_class = nullptr;
};

// Templates guard against the null members of the status (no sample yet, no job yet).
constexpr Sensor kSensors[] = {
    {"ir_distance", "IR distance", "status", "{{ value_json.ir.distance_mm | round(1) if value_json.ir else None }}",
     "mm", "distance", "measurement"},
    {"link_state", "Link", "status", "{{ value_json.link.state }}"},
    {"job_state", "Job", "status", "{{ value_json.job.status if value_json.job else 'none' }}"},
    {"objects_short", "Short objects sorted", "counts", "{{ value_json.short }}", "objects", nullptr, "total_increasing"},
    {"objects_tall", "Tall objects sorted", "counts", "{{ value_json.tall }}", "objects", nullptr, "total_increasing"},
    {"objects_flagged", "Objects flagged", "counts", "{{ value_json.flagged }}", "objects", nullptr, "total_increasing"},
    {"objects_dropped", "Objects dropped", "counts", "{{ value_json.dropped }}", "objects", nullptr, "total_increasing"},
};

}  // namespace

std::vector<DiscoveryMessage> discovery_messages(const MqttConfig& config) {
    std::vector<DiscoveryMessage> messages;
    if (config.discovery_prefix.empty()) return messages;
    const std::string node = node_id(config.cell);
    const json device = {{"identifiers", json::array({node})},
                         {"name", "armd " + config.cell},
                         {"manufacturer", "armd"},
                         {"model", "5-DOF sorting arm cell"}};
    for (const auto& sensor : kSensors) {
        json body = {{"name", sensor.name},
                     {"unique_id", node + "_" + sensor.id},
                     {"object_id", node + "_" + sensor.id},
                     {"state_topic", config.cell_topic(sensor.topic)},
                     {"value_template", sensor.value_template},
                     {"availability_topic", config.cell_topic("online")},
                     {"payload_available", "online"},
                     {"payload_not_available", "offline"},
                     {"device", device}};
        if (sensor.unit) body["unit_of_measurement"] = sensor.unit;
        if (sensor.device_class) body["device_class"] = sensor.device_class;
        if (sensor.state_class) body["state_class"] = sensor.state_class;
        messages.push_back({config.discovery_prefix + "/sensor/" + node + "/" + sensor.id + "/config", std::move(body)});
    }
    return messages;
}

}  // namespace armd::mqtt
