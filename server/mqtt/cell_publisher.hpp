#pragma once
// This cell on the broker (docs/fleet.md): `online` (retained; the last will sets it offline),
// `status` (retained, on change, at most once per status interval), `job` (every transition),
// `counts` (retained: the history's objects per class and outcome), `objects` (every sorted
// object through the outbox, QoS 1), `ir` (optional, rate-limited), Home Assistant's discovery,
// and requests on `api/request`. armd runs the same while the broker is away: the status says so.
#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/steady_timer.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "api/server.hpp"
#include "mqtt/mqtt_config.hpp"
#include "mqtt/mqtt_link.hpp"
#include "mqtt/outbox_publisher.hpp"
#include "mqtt/request_bridge.hpp"
#include "routes/domain.hpp"

namespace armd::mqtt {

class CellPublisher {
public:
    // Enables the store's outbox and starts connecting; error "mqtt_failed" (libmosquitto
    // refused the settings) or a store error.
    static Result<std::unique_ptr<CellPublisher>> start(boost::asio::any_io_executor executor, MqttConfig config,
                                                        routes::Domain& domain, api::Server& server);
    // Says goodbye: `online` set offline (the will is only for when armd dies), then disconnects.
    ~CellPublisher();
    CellPublisher(const CellPublisher&) = delete;
    CellPublisher& operator=(const CellPublisher&) = delete;

    // The status's `mqtt` member (MqttState).
    nlohmann::json state_json() const;
    bool connected() const { return connected_; }
    OutboxFigures outbox() const { return outbox_.figures(); }

private:
    CellPublisher(boost::asio::any_io_executor executor, MqttConfig config, routes::Domain& domain, api::Server& server,
                  store::JobCounts counts);
    void on_connected();
    void on_disconnected(const std::string& why);
    void on_message(const std::string& topic, const std::string& payload);
    void on_device(const device::DeviceState& state, const device::DeviceEvent& event);
    void on_object(const store::SortedObject& object);
    // The status goes out now if the interval allows, else when it does.
    void status_changed();
    void publish_status();
    void publish_counts();
    void publish(const std::string& leaf, const nlohmann::json& payload, int qos, bool retain);
    // The link and the outbox on /metrics; refreshed at each scrape for as long as this lives.
    void register_metrics(api::Metrics& metrics);

    boost::asio::any_io_executor executor_;
    MqttConfig config_;
    routes::Domain& domain_;
    api::Server& server_;
    store::JobCounts counts_;  // the whole history's, kept up to date from the objects published
    bool connected_ = false;
    std::optional<std::string> last_error_;
    nlohmann::json last_status_;
    std::chrono::steady_clock::time_point last_status_at_{};
    std::chrono::steady_clock::time_point last_ir_at_{};
    boost::asio::steady_timer status_timer_;
    bool status_pending_ = false;
    OutboxPublisher outbox_;
    RequestBridge requests_;
    device::Subscription device_events_;
    device::Subscription jobs_;
    device::Subscription objects_;
    api::Histogram* delivery_lag_ = nullptr;
    std::shared_ptr<CellPublisher*> alive_ = std::make_shared<CellPublisher*>(this);  // held weakly by the scrape
    std::unique_ptr<MqttLink> link_;  // last: stopped first, so no event arrives for a half-destroyed publisher
};

}  // namespace armd::mqtt
