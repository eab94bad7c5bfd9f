#pragma once
// Requests over MQTT (docs/fleet.md "Requests"): a JSON message on <prefix>/<cell>/api/request
// names a REST route and carries what its HTTP request would (token, lease id, body); it goes
// through the server's own pipeline, so a request without the token is refused by armd even
// when the broker let it through, and the lease rules are the HTTP ones. The answer goes to
// <prefix>/<cell>/api/response/<client>, with the request's id.
#include <boost/asio/any_io_executor.hpp>
#include <nlohmann/json.hpp>

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "api/server.hpp"
#include "common/result.hpp"

namespace armd::mqtt {

// A request message, checked: error code "invalid_request" with the field.
struct MqttRequest {
    nlohmann::json id;  // a string or number, echoed
    std::string client;  // the response topic's last level
    std::string method;
    std::string path;
    std::optional<nlohmann::json> body;
    std::string token;
    std::string lease_id;
};
Result<MqttRequest> parse_mqtt_request(std::string_view payload);

// The response message: `{"id", "status", "result"}` or `{"id", "status", "error"}`.
nlohmann::json mqtt_response(const nlohmann::json& id, const api::Response& response);

class RequestBridge {
public:
    // Publishes one response (QoS 1, not retained) to the client's topic.
    using Reply = std::function<void(const std::string& client, const std::string& payload)>;

    RequestBridge(boost::asio::any_io_executor executor, api::Server& server, std::string cell, Reply reply);
    // One message from the request topic. A message too broken to name its client can be
    // answered nowhere: it is logged and dropped.
    void on_message(const std::string& payload);

private:
    boost::asio::any_io_executor executor_;
    api::Server& server_;
    std::string cell_;
    Reply reply_;
    // Held weakly by requests in flight: the answer of one that outlives the bridge is dropped.
    std::shared_ptr<bool> alive_ = std::make_shared<bool>(true);
};

}  // namespace armd::mqtt
