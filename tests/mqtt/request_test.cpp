// Requests over MQTT as messages: what is accepted, what is refused with its field, and the
// response's shape; Home Assistant's discovery messages.
#include <gtest/gtest.h>

#include "api/response.hpp"
#include "mqtt/discovery.hpp"
#include "mqtt/request_bridge.hpp"

namespace armd::mqtt {
namespace {

using nlohmann::json;

std::string refused_field(const json& message) {
    auto request = parse_mqtt_request(message.dump());
    return request ? "(accepted)" : request.error().field;
}

TEST(MqttRequest, AWellFormedRequestCarriesWhatHttpWould) {
    auto request = parse_mqtt_request(json{{"id", 7}, {"client", "plant"}, {"method", "POST"}, {"path", "/api/jobs"},
                                           {"body", {{"mode", 2}}}, {"token", "t"}, {"lease_id", "l"}}.dump());
    ASSERT_TRUE(request) << request.error().message;
    EXPECT_EQ(request->id, 7);
    EXPECT_EQ(request->client, "plant");
    EXPECT_EQ(request->method, "POST");
    EXPECT_EQ(request->path, "/api/jobs");
    EXPECT_EQ((*request->body)["mode"], 2);
    EXPECT_EQ(request->token, "t");
    EXPECT_EQ(request->lease_id, "l");
}

TEST(MqttRequest, MistakesNameTheirField) {
    const json good = {{"id", "a"}, {"client", "plant"}, {"method", "GET"}, {"path", "/api/status"}};
    EXPECT_EQ(refused_field(good), "(accepted)");
    auto without = [&](const char* key) { json m = good; m.erase(key); return m; };
    auto with = [&](const char* key, json value) { json m = good; m[key] = std::move(value); return m; };
    EXPECT_EQ(refused_field(without("client")), "client");
    EXPECT_EQ(refused_field(with("client", "a/b")), "client");
    EXPECT_EQ(refused_field(without("id")), "id");
    EXPECT_EQ(refused_field(with("id", 1.5)), "id");
    EXPECT_EQ(refused_field(with("method", "PATCH")), "method");
    EXPECT_EQ(refused_field(with("path", "/index.html")), "path");
    EXPECT_EQ(refused_field(with("token", 5)), "token");
    EXPECT_EQ(refused_field(with("lease", "x")), "lease");
    auto not_json = parse_mqtt_request("{");
    ASSERT_FALSE(not_json);
    EXPECT_EQ(not_json.error().code, "invalid_request");
}

TEST(MqttResponse, ResultOrErrorWithTheStatus) {
    const json ok = mqtt_response("a", api::json_response({{"rows", json::array()}}));
    EXPECT_EQ(ok["id"], "a");
    EXPECT_EQ(ok["status"], 200);
    EXPECT_EQ(ok["result"]["rows"], json::array());
    EXPECT_FALSE(ok.contains("error"));
    const json refused = mqtt_response(3, api::error_response(409, "lease_held", "another client holds the control lease"));
    EXPECT_EQ(refused["status"], 409);
    EXPECT_EQ(refused["error"]["code"], "lease_held");
    EXPECT_FALSE(refused.contains("result"));
    const json empty = mqtt_response(4, api::no_content());
    EXPECT_EQ(empty["status"], 204);
    EXPECT_TRUE(empty["result"].is_null());
}

TEST(Discovery, EverySensorReadsTheCellsOwnTopics) {
    MqttConfig config;
    config.cell = "line 3.cell";
    const auto messages = discovery_messages(config);
    ASSERT_EQ(messages.size(), 7u);
    for (const auto& m : messages) {
        EXPECT_TRUE(m.topic.starts_with("homeassistant/sensor/armd_line_3_cell/")) << m.topic;
        EXPECT_TRUE(m.topic.ends_with("/config")) << m.topic;
        EXPECT_EQ(m.config["availability_topic"], "armd/line 3.cell/online");
        EXPECT_TRUE(m.config["state_topic"].get<std::string>().starts_with("armd/line 3.cell/"));
        EXPECT_EQ(m.config["device"]["identifiers"][0], "armd_line_3_cell");
    }
    config.discovery_prefix.clear();
    EXPECT_TRUE(discovery_messages(config).empty());
}

}  // namespace
}  // namespace armd::mqtt
