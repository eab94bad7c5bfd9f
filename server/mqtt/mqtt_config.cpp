#include "mqtt/mqtt_config.hpp"

#include <charconv>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>

#include "common/config_file.hpp"

namespace armd::mqtt {

namespace {

using nlohmann::json;

Error invalid(std::string field, std::string message) {
    return Error{.code = "invalid_config", .message = field + ": " + message, .field = std::move(field)};
}

// A topic level of our own naming: no separators, no wildcards, nothing MQTT forbids.
bool is_topic_level(std::string_view level) {
    if (level.empty()) return false;
    for (const char c : level) {
        if (c == '/' || c == '+' || c == '#' || c == '\0' || static_cast<unsigned char>(c) < 0x20) return false;
    }
    return true;
}

// The prefix may span levels ("plant/line3"), each a topic level.
bool is_topic_prefix(std::string_view prefix) {
    if (prefix.empty()) return false;
    std::size_t start = 0;
    while (true) {
        const auto slash = prefix.find('/', start);
        if (!is_topic_level(prefix.substr(start, slash - start))) return false;
        if (slash == std::string_view::npos) return true;
        start = slash + 1;
    }
}

Result<std::uint16_t> parse_port(std::string_view text, std::string_view url) {
    unsigned port = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), port);
    if (ec != std::errc{} || end != text.data() + text.size() || port == 0 || port > 65535)
        return invalid("url", "'" + std::string(url) + "' has no valid port");
    return static_cast<std::uint16_t>(port);
}

using MemberSetter = std::function<Status(MqttConfig&, const json&)>;

MemberSetter text(std::string MqttConfig::*member, const char* name) {
    return [member, name](MqttConfig& c, const json& v) -> Status {
        if (!v.is_string()) return invalid(name, "must be a string");
        c.*member = v.get<std::string>();
        return Ok{};
    };
}

MemberSetter file(std::filesystem::path MqttConfig::*member, const char* name) {
    return [member, name](MqttConfig& c, const json& v) -> Status {
        if (!v.is_string() || v.get<std::string>().empty()) return invalid(name, "must be a file name");
        c.*member = v.get<std::string>();
        return Ok{};
    };
}

// A whole number within [low, high], handed to `set`.
MemberSetter whole(const char* name, std::int64_t low, std::int64_t high, std::function<void(MqttConfig&, std::int64_t)> set) {
    return [=](MqttConfig& c, const json& v) -> Status {
        if (!v.is_number_integer() || v.get<std::int64_t>() < low || v.get<std::int64_t>() > high)
            return invalid(name, "must be a whole number from " + std::to_string(low) + " to " + std::to_string(high));
        set(c, v.get<std::int64_t>());
        return Ok{};
    };
}

const std::map<std::string, MemberSetter, std::less<>>& members() {
    using std::chrono::milliseconds, std::chrono::seconds;
    static const std::map<std::string, MemberSetter, std::less<>> kMembers = {
        {"url", text(&MqttConfig::url, "url")},
        {"ca_file", file(&MqttConfig::ca_file, "ca_file")},
        {"username", text(&MqttConfig::username, "username")},
        {"password_file", file(&MqttConfig::password_file, "password_file")},
        {"client_id", text(&MqttConfig::client_id, "client_id")},
        {"cell", text(&MqttConfig::cell, "cell")},
        {"topic_prefix", text(&MqttConfig::topic_prefix, "topic_prefix")},
        {"discovery_prefix", text(&MqttConfig::discovery_prefix, "discovery_prefix")},
        {"page_url", text(&MqttConfig::page_url, "page_url")},
        {"outbox_max_entries", whole("outbox_max_entries", 0, 100'000'000, [](MqttConfig& c, std::int64_t n) { c.outbox.max_entries = n; })},
        {"outbox_max_age_s", whole("outbox_max_age_s", 0, 365LL * 86400, [](MqttConfig& c, std::int64_t n) { c.outbox.max_age = seconds(n); })},
        {"status_interval_ms", whole("status_interval_ms", 50, 3'600'000, [](MqttConfig& c, std::int64_t n) { c.status_interval = milliseconds(n); })},
        {"ir_interval_ms", whole("ir_interval_ms", 0, 3'600'000, [](MqttConfig& c, std::int64_t n) { c.ir_interval = milliseconds(n); })},
        {"keepalive_s", whole("keepalive_s", 5, 3600, [](MqttConfig& c, std::int64_t n) { c.keepalive = seconds(n); })},
    };
    return kMembers;
}

Status apply_section(MqttConfig& config, const json& section) {
    if (!section.is_object()) return invalid("mqtt", "must be an object");
    for (const auto& [key, value] : section.items()) {
        const auto it = members().find(key);
        if (it == members().end()) return invalid("mqtt." + key, "is not an mqtt setting (docs/fleet.md)");
        if (auto set = it->second(config, value); !set) {
            Error error = set.error();
            error.field = "mqtt." + error.field;
            error.message = "mqtt." + error.message;
            return error;
        }
    }
    return Ok{};
}

void apply_flags(MqttConfig& c, const MqttFlags& f) {
    if (f.url) c.url = *f.url;
    if (f.ca_file) c.ca_file = *f.ca_file;
    if (f.username) c.username = *f.username;
    if (f.password_file) c.password_file = *f.password_file;
    if (f.client_id) c.client_id = *f.client_id;
    if (f.cell) c.cell = *f.cell;
    if (f.topic_prefix) c.topic_prefix = *f.topic_prefix;
}

Status load_password(MqttConfig& c) {
    if (c.password_file.empty()) return Ok{};
    if (c.username.empty()) return invalid("password_file", "a password needs a username");
    auto text = read_text(c.password_file);
    if (!text) return invalid("password_file", text.error().message);
    std::string password = std::move(*text);
    while (!password.empty() && (password.back() == '\n' || password.back() == '\r')) password.pop_back();
    if (password.empty()) return invalid("password_file", c.password_file.string() + " is empty");
    c.password = std::move(password);
    return Ok{};
}

Status check(MqttConfig& c, std::string_view host_name) {
    auto broker = parse_broker_url(c.url);
    if (!broker) return broker.error();
    c.broker = *broker;
    if (c.cell.empty()) c.cell = std::string(host_name);
    if (!is_topic_level(c.cell)) return invalid("cell", "'" + c.cell + "' cannot be a topic level (no '/', '+', '#')");
    if (!is_topic_prefix(c.topic_prefix)) return invalid("topic_prefix", "'" + c.topic_prefix + "' is not a topic prefix");
    if (!c.discovery_prefix.empty() && !is_topic_prefix(c.discovery_prefix))
        return invalid("discovery_prefix", "'" + c.discovery_prefix + "' is not a topic prefix");
    if (!c.ca_file.empty() && !c.broker.tls) return invalid("ca_file", "a CA file needs an mqtts:// broker");
    if (c.client_id.empty()) c.client_id = "armd-" + c.cell;
    // MQTT 3.1.1 lets a broker refuse ids beyond 23 bytes; mosquitto takes up to 65535.
    if (c.client_id.size() > 65535) return invalid("client_id", "is longer than MQTT allows");
    return load_password(c);
}

}  // namespace

Result<BrokerAddress> parse_broker_url(std::string_view url) {
    BrokerAddress address;
    std::string_view rest;
    if (url.starts_with("mqtt://")) {
        rest = url.substr(7);
    } else if (url.starts_with("mqtts://")) {
        rest = url.substr(8);
        address.tls = true;
        address.port = 8883;
    } else {
        return invalid("url", "'" + std::string(url) + "' is not mqtt://host[:port] or mqtts://host[:port]");
    }
    if (!rest.empty() && rest.back() == '/') rest.remove_suffix(1);
    if (rest.find_first_of("/@?#") != std::string_view::npos)
        return invalid("url", "'" + std::string(url) + "': give only host and port (credentials go in username and password_file)");
    std::string_view host = rest, port;
    if (rest.starts_with('[')) {
        const auto close = rest.find(']');
        if (close == std::string_view::npos) return invalid("url", "'" + std::string(url) + "': unclosed '['");
        host = rest.substr(1, close - 1);
        const auto after = rest.substr(close + 1);
        if (!after.empty() && !after.starts_with(':')) return invalid("url", "'" + std::string(url) + "': junk after ']'");
        if (!after.empty()) port = after.substr(1);
    } else if (const auto colon = rest.rfind(':'); colon != std::string_view::npos) {
        host = rest.substr(0, colon);
        port = rest.substr(colon + 1);
    }
    if (host.empty()) return invalid("url", "'" + std::string(url) + "' names no host");
    address.host = std::string(host);
    if (!port.empty()) {
        auto number = parse_port(port, url);
        if (!number) return number.error();
        address.port = *number;
    }
    return address;
}

std::string MqttConfig::cell_topic(std::string_view leaf) const {
    return topic_prefix + "/" + cell + "/" + std::string(leaf);
}

Result<std::optional<MqttConfig>> resolve_mqtt_config(const json& document, const MqttFlags& flags,
                                                      std::string_view host_name) {
    MqttConfig config;
    if (document.is_object() && document.contains("mqtt")) {
        if (auto applied = apply_section(config, document.at("mqtt")); !applied) return applied.error();
    }
    apply_flags(config, flags);
    if (config.url.empty()) return std::optional<MqttConfig>();
    if (auto checked = check(config, host_name); !checked) return checked.error();
    return std::optional<MqttConfig>(std::move(config));
}

}  // namespace armd::mqtt
