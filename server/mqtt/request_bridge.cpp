#include "mqtt/request_bridge.hpp"

#include <boost/asio/co_spawn.hpp>
#include <boost/asio/detached.hpp>

#include <memory>
#include <set>

#include "common/log.hpp"

namespace armd::mqtt {

namespace {

using nlohmann::json;

Error invalid(std::string field, std::string message) {
    return Error{.code = "invalid_request", .message = field + ": " + message, .field = std::move(field)};
}

Result<std::string> required_text(const json& message, const char* name) {
    const auto it = message.find(name);
    if (it == message.end() || !it->is_string() || it->get<std::string>().empty()) return invalid(name, "a non-empty string is required");
    return it->get<std::string>();
}

Result<std::string> optional_text(const json& message, const char* name) {
    const auto it = message.find(name);
    if (it == message.end()) return std::string();
    if (!it->is_string()) return invalid(name, "must be a string");
    return it->get<std::string>();
}

bool is_topic_level(const std::string& s) {
    return !s.empty() && s.find_first_of("/+#") == std::string::npos && s.find('\0') == std::string::npos;
}

Status check_members(const json& message) {
    static const std::set<std::string> kMembers = {"id", "client", "method", "path", "body", "token", "lease_id"};
    for (const auto& [key, value] : message.items()) {
        if (!kMembers.contains(key)) return invalid(key, "is not a member of a request (docs/fleet.md)");
    }
    return Ok{};
}

}  // namespace

Result<MqttRequest> parse_mqtt_request(std::string_view payload) {
    const json message = json::parse(payload, nullptr, false);
    if (message.is_discarded() || !message.is_object()) return invalid("request", "is not a JSON object");
    MqttRequest request;
    if (auto client = required_text(message, "client"); client) {
        request.client = *client;
    } else {
        return client.error();
    }
    if (!is_topic_level(request.client)) return invalid("client", "must be one topic level (no '/', '+', '#')");
    const auto id = message.find("id");
    if (id == message.end() || !(id->is_string() || id->is_number_integer())) return invalid("id", "a string or integer is required");
    request.id = *id;
    if (auto checked = check_members(message); !checked) return checked.error();
    static const std::set<std::string> kMethods = {"GET", "POST", "PUT", "DELETE"};
    auto method = required_text(message, "method");
    if (!method) return method.error();
    if (!kMethods.contains(*method)) return invalid("method", "'" + *method + "' is not GET, POST, PUT or DELETE");
    request.method = *method;
    auto path = required_text(message, "path");
    if (!path) return path.error();
    if (!path->starts_with("/api/")) return invalid("path", "must name a route under /api/");
    request.path = *path;
    if (const auto body = message.find("body"); body != message.end()) request.body = *body;
    auto token = optional_text(message, "token");
    if (!token) return token.error();
    request.token = *token;
    auto lease = optional_text(message, "lease_id");
    if (!lease) return lease.error();
    request.lease_id = *lease;
    return request;
}

json mqtt_response(const json& id, const api::Response& response) {
    json out = {{"id", id}, {"status", response.status}};
    json body = response.body.empty() ? json(nullptr) : json::parse(response.body, nullptr, false);
    if (body.is_discarded()) body = response.body;  // not JSON (a CSV page): as text
    if (response.status >= 400 && body.is_object() && body.contains("error")) {
        out["error"] = body["error"];
    } else {
        out["result"] = std::move(body);
    }
    return out;
}

RequestBridge::RequestBridge(boost::asio::any_io_executor executor, api::Server& server, std::string cell, Reply reply)
    : executor_(std::move(executor)), server_(server), cell_(std::move(cell)), reply_(std::move(reply)) {}

void RequestBridge::on_message(const std::string& payload) {
    auto request = parse_mqtt_request(payload);
    if (!request) {
        // Answerable when at least the client and id could be read.
        const json message = json::parse(payload, nullptr, false);
        const auto client = message.is_object() ? message.value("client", std::string()) : std::string();
        log::warn("mqtt.bad_request", {{"error", request.error().message}});
        if (!is_topic_level(client)) return;
        const json id = message.contains("id") ? message["id"] : json(nullptr);
        reply_(client, mqtt_response(id, api::error_response(400, request.error())).dump());
        return;
    }
    api::Request http{.method = request->method, .target = request->path, .headers = {},
                      .body = request->body ? request->body->dump() : std::string(),
                      .client_address = "mqtt:" + request->client, .secure = true};
    if (!request->token.empty()) http.headers.emplace_back("x-api-key", request->token);
    if (!request->lease_id.empty()) http.headers.emplace_back("x-lease-id", request->lease_id);
    if (request->body) http.headers.emplace_back("content-type", "application/json");
    auto ctx = std::make_shared<api::RequestContext>(std::move(http));
    boost::asio::co_spawn(
        executor_,
        [this, alive = std::weak_ptr<bool>(alive_), ctx, id = request->id, client = request->client]() -> boost::asio::awaitable<void> {
            api::Response response = co_await server_.handle(*ctx);
            if (alive.expired()) co_return;  // armd is shutting down
            // A streamed answer (the CSV export) stays on HTTP: a message is one payload.
            if (response.chunks) response = api::error_response(400, "http_only", "this route streams its answer: use HTTP");
            reply_(client, mqtt_response(id, response).dump());
        },
        boost::asio::detached);
}

}  // namespace armd::mqtt
