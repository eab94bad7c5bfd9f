// The broker's settings: the config file's `mqtt` section, the flags over it, and every way
// they can be wrong, each refused with the field it names.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include "mqtt/mqtt_config.hpp"

namespace armd::mqtt {
namespace {

using nlohmann::json;

Result<std::optional<MqttConfig>> resolve(const json& section, const MqttFlags& flags = {}) {
    return resolve_mqtt_config(json{{"mqtt", section}}, flags, "cellhost");
}

std::string field_of(const json& section, const MqttFlags& flags = {}) {
    auto config = resolve(section, flags);
    return config ? "(accepted)" : config.error().field;
}

TEST(BrokerUrl, SchemesPortsAndHosts) {
    auto plain = parse_broker_url("mqtt://broker.plant");
    ASSERT_TRUE(plain);
    EXPECT_FALSE(plain->tls);
    EXPECT_EQ(plain->host, "broker.plant");
    EXPECT_EQ(plain->port, 1883);
    auto tls = parse_broker_url("mqtts://10.0.0.5:9883");
    ASSERT_TRUE(tls);
    EXPECT_TRUE(tls->tls);
    EXPECT_EQ(tls->port, 9883);
    auto v6 = parse_broker_url("mqtts://[fd00::1]");
    ASSERT_TRUE(v6);
    EXPECT_EQ(v6->host, "fd00::1");
    EXPECT_EQ(v6->port, 8883);
    for (const char* bad : {"tcp://broker", "mqtt://", "mqtt://broker:0", "mqtt://broker:99999", "mqtt://broker:x",
                            "mqtt://user:pw@broker", "mqtt://broker/topic", "mqtts://[fd00::1"}) {
        auto refused = parse_broker_url(bad);
        ASSERT_FALSE(refused) << bad;
        EXPECT_EQ(refused.error().code, "invalid_config") << bad;
        EXPECT_EQ(refused.error().field, "url") << bad;
    }
}

TEST(MqttConfig, OffUnlessABrokerIsNamed) {
    auto none = resolve_mqtt_config(json::object(), {}, "cellhost");
    ASSERT_TRUE(none);
    EXPECT_FALSE(*none);
    auto empty_section = resolve(json::object());
    ASSERT_TRUE(empty_section);
    EXPECT_FALSE(*empty_section);
}

TEST(MqttConfig, DefaultsFollowTheHostName) {
    auto config = resolve({{"url", "mqtt://broker"}});
    ASSERT_TRUE(config && *config);
    EXPECT_EQ((*config)->cell, "cellhost");
    EXPECT_EQ((*config)->client_id, "armd-cellhost");
    EXPECT_EQ((*config)->topic_prefix, "armd");
    EXPECT_EQ((*config)->discovery_prefix, "homeassistant");
    EXPECT_EQ((*config)->cell_topic("objects"), "armd/cellhost/objects");
}

TEST(MqttConfig, FlagsWinOverTheFile) {
    MqttFlags flags;
    flags.url = "mqtt://flagged:1884";
    flags.cell = "line3-cell2";
    flags.topic_prefix = "plant/line3";
    auto config = resolve({{"url", "mqtt://filed"}, {"cell", "filed"}, {"status_interval_ms", 250}}, flags);
    ASSERT_TRUE(config && *config) << (config ? "" : config.error().message);
    EXPECT_EQ((*config)->broker.host, "flagged");
    EXPECT_EQ((*config)->broker.port, 1884);
    EXPECT_EQ((*config)->cell_topic("status"), "plant/line3/line3-cell2/status");
    EXPECT_EQ((*config)->status_interval, std::chrono::milliseconds(250));
}

TEST(MqttConfig, ThePasswordComesFromItsFile) {
    const auto file = std::filesystem::temp_directory_path() / ("armd-mqtt-password-" + std::to_string(::getpid()));
    std::ofstream(file) << "s3cret\n";
    auto config = resolve({{"url", "mqtt://broker"}, {"username", "cell"}, {"password_file", file.string()}});
    ASSERT_TRUE(config && *config);
    EXPECT_EQ((*config)->password, "s3cret") << "the line's end is not part of the password";
    EXPECT_EQ(field_of({{"url", "mqtt://broker"}, {"password_file", file.string()}}), "password_file")
        << "a password without a username";
    std::filesystem::remove(file);
    EXPECT_EQ(field_of({{"url", "mqtt://broker"}, {"username", "cell"}, {"password_file", file.string()}}), "password_file");
}

TEST(MqttConfig, EveryMistakeNamesItsField) {
    EXPECT_EQ(field_of({{"url", "mqtt://b"}, {"colour", "red"}}), "mqtt.colour");
    EXPECT_EQ(field_of({{"url", 1883}}), "mqtt.url");
    EXPECT_EQ(field_of({{"url", "mqtt://b"}, {"cell", "a/b"}}), "cell");
    EXPECT_EQ(field_of({{"url", "mqtt://b"}, {"cell", "a+"}}), "cell");
    EXPECT_EQ(field_of({{"url", "mqtt://b"}, {"topic_prefix", "armd/#"}}), "topic_prefix");
    EXPECT_EQ(field_of({{"url", "mqtt://b"}, {"topic_prefix", "armd//x"}}), "topic_prefix");
    EXPECT_EQ(field_of({{"url", "mqtt://b"}, {"ca_file", "/etc/ssl/ca.pem"}}), "ca_file") << "a CA for a plain broker";
    EXPECT_EQ(field_of({{"url", "mqtt://b"}, {"status_interval_ms", 10}}), "mqtt.status_interval_ms");
    EXPECT_EQ(field_of({{"url", "mqtt://b"}, {"outbox_max_entries", -1}}), "mqtt.outbox_max_entries");
    EXPECT_EQ(field_of({{"url", "mqtt://b"}, {"outbox_max_age_s", 1.5}}), "mqtt.outbox_max_age_s");
    EXPECT_EQ(field_of("mqtt://b"), "mqtt");
}

}  // namespace
}  // namespace armd::mqtt
