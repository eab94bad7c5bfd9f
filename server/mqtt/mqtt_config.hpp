#pragma once
// How armd reaches a broker (docs/fleet.md "Configuration"): the config file's `mqtt` section,
// with `armd serve`'s --mqtt flags laid over it. Off unless a broker URL is given. The password
// is read from a file, never taken on the command line, where `ps` would show it.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>

#include "common/result.hpp"
#include "store/outbox.hpp"

namespace armd::mqtt {

struct BrokerAddress {
    bool tls = false;  // mqtts://
    std::string host;
    std::uint16_t port = 1883;
};

// "mqtt://host[:port]" (1883) or "mqtts://host[:port]" (8883); an IPv6 host in brackets.
// Error code "invalid_config" naming what is wrong.
Result<BrokerAddress> parse_broker_url(std::string_view url);

struct MqttConfig {
    std::string url;  // as given, for the status
    BrokerAddress broker;
    std::filesystem::path ca_file;  // mqtts: the broker's CA; empty trusts the system's CAs
    std::string username;           // empty: connect without credentials
    std::filesystem::path password_file;
    std::string password;           // read from password_file by load_password
    std::string client_id;          // default "armd-<cell>"
    std::string cell;               // default the host name
    std::string topic_prefix = "armd";
    std::string discovery_prefix = "homeassistant";  // empty: no Home Assistant discovery
    store::OutboxBounds outbox;
    std::chrono::milliseconds status_interval{1000};  // the least time between two status messages
    std::chrono::milliseconds ir_interval{0};         // 0: no `ir` topic
    std::chrono::seconds keepalive{15};
    // Where a plant's view links to this cell's page; default http://<host name>:<port>/.
    std::string page_url;

    // "<prefix>/<cell>/": every topic of this cell starts with it.
    std::string cell_topic(std::string_view leaf) const;
};

// What `armd serve` was given on its command line; set fields win over the file's.
struct MqttFlags {
    std::optional<std::string> url;
    std::optional<std::filesystem::path> ca_file;
    std::optional<std::string> username;
    std::optional<std::filesystem::path> password_file;
    std::optional<std::string> client_id;
    std::optional<std::string> cell;
    std::optional<std::string> topic_prefix;
};

// The config document's `mqtt` section (absent: nothing from the file) with the flags laid over
// it; nullopt when neither names a broker. Error code "invalid_config" with the field: an
// unknown member, a wrong type, a bad URL, a cell or prefix that is not a topic level, a
// password file that cannot be read.
Result<std::optional<MqttConfig>> resolve_mqtt_config(const nlohmann::json& document, const MqttFlags& flags,
                                                      std::string_view host_name);

}  // namespace armd::mqtt
