#include "mqtt/cell_publisher.hpp"

#include "common/log.hpp"
#include "mqtt/discovery.hpp"
#include "routes/domain_json.hpp"

namespace armd::mqtt {

namespace {

using nlohmann::json;

constexpr const char* kOnline = "online";
constexpr const char* kOffline = "offline";

}  // namespace

Result<std::unique_ptr<CellPublisher>> CellPublisher::start(boost::asio::any_io_executor executor, MqttConfig config,
                                                            routes::Domain& domain, api::Server& server) {
    auto& db = domain.store->database();
    if (auto enabled = store::set_outbox_enabled(db, true); !enabled) return enabled.error();
    auto counts = store::history_counts(db);
    if (!counts) return counts.error();
    auto publisher = std::unique_ptr<CellPublisher>(new CellPublisher(executor, std::move(config), domain, server, *counts));
    auto* self = publisher.get();
    LinkEvents events{.connected = [self] { self->on_connected(); },
                      .disconnected = [self](std::string why) { self->on_disconnected(why); },
                      .acknowledged = [self](int mid) { self->outbox_.acknowledged(mid); },
                      .message = [self](std::string topic, std::string payload) { self->on_message(topic, payload); }};
    auto link = MqttLink::start(executor, self->config_, Will{self->config_.cell_topic(kOnline), kOffline}, std::move(events));
    if (!link) return link.error();
    self->link_ = std::move(link).value();
    self->register_metrics(server.metrics());
    log::info("mqtt.started", {{"broker", self->config_.url}, {"cell", self->config_.cell}, {"client_id", self->config_.client_id}});
    return publisher;
}

CellPublisher::CellPublisher(boost::asio::any_io_executor executor, MqttConfig config, routes::Domain& domain,
                             api::Server& server, store::JobCounts counts)
    : executor_(executor), config_(std::move(config)), domain_(domain), server_(server), counts_(counts),
      status_timer_(executor),
      outbox_(executor, domain.store->database(), config_.outbox, config_.cell,
              [this](const std::string& payload) {
                  if (!link_) return Result<int>(make_error("mqtt_not_connected", "not started"));
                  return link_->publish(config_.cell_topic("objects"), payload, 1, false);
              },
              [this](double lag_s) {
                  if (delivery_lag_) delivery_lag_->observe(lag_s);
              }),
      requests_(executor, server, config_.cell, [this](const std::string& client, const std::string& payload) {
          if (link_) (void)link_->publish(config_.cell_topic("api/response/" + client), payload, 1, false);
      }) {
    device_events_ = domain_.device->subscribe([this](const device::DeviceState& s, const device::DeviceEvent& e) { on_device(s, e); });
    jobs_ = domain_.sorting->subscribe_jobs([this](const sorting::JobSnapshot& job) {
        publish("job", routes::job_json(job), 1, false);
        status_changed();
    });
    objects_ = domain_.sorting->subscribe_objects([this](const store::SortedObject& object) { on_object(object); });
}

CellPublisher::~CellPublisher() {
    if (connected_) publish(kOnline, kOffline, 1, true);
    log::info("mqtt.stopped", {{"broker", config_.url}});
}

void CellPublisher::on_connected() {
    connected_ = true;
    last_error_.reset();
    log::info("mqtt.connected", {{"broker", config_.url}});
    publish(kOnline, kOnline, 1, true);
    for (const auto& message : discovery_messages(config_)) {
        if (auto sent = link_->publish(message.topic, message.config.dump(), 1, true); !sent) {
            log::warn("mqtt.publish_failed", {{"topic", message.topic}, {"error", sent.error().message}});
        }
    }
    if (auto subscribed = link_->subscribe(config_.cell_topic("api/request"), 1); !subscribed) {
        log::warn("mqtt.subscribe_failed", {{"error", subscribed.error().message}});
    }
    last_status_ = nullptr;  // the broker may have lost the retained one: send it again
    last_status_at_ = {};
    publish_status();
    publish_counts();
    outbox_.connected();
}

void CellPublisher::on_disconnected(const std::string& why) {
    const bool was = connected_;
    connected_ = false;
    last_error_ = why;
    outbox_.disconnected();
    if (was) log::warn("mqtt.disconnected", {{"broker", config_.url}, {"why", why}});
    else log::warn("mqtt.unreachable", {{"broker", config_.url}, {"why", why}});
}

void CellPublisher::on_message(const std::string& topic, const std::string& payload) {
    if (topic == config_.cell_topic("api/request")) requests_.on_message(payload);
}

void CellPublisher::on_device(const device::DeviceState& state, const device::DeviceEvent& event) {
    if (event.kind == device::EventKind::ir_sample && config_.ir_interval.count() > 0) {
        const auto now = std::chrono::steady_clock::now();
        const auto latest = state.ir.latest(1);
        if (!latest.empty() && now - last_ir_at_ >= config_.ir_interval) {
            last_ir_at_ = now;
            publish("ir", routes::ir_json(latest.front()), 0, false);
        }
        return;
    }
    if (event.kind == device::EventKind::status || event.kind == device::EventKind::link) status_changed();
}

void CellPublisher::on_object(const store::SortedObject& object) {
    counts_.add(object.outcome, object.height_class);
    outbox_.wake();
    publish_counts();
    status_changed();
}

void CellPublisher::status_changed() {
    if (status_pending_) return;
    const auto due = last_status_at_ + config_.status_interval;
    if (std::chrono::steady_clock::now() >= due) {
        publish_status();
        return;
    }
    status_pending_ = true;
    status_timer_.expires_at(due);
    status_timer_.async_wait([this](boost::system::error_code ec) {
        if (ec) return;
        status_pending_ = false;
        publish_status();
    });
}

void CellPublisher::publish_status() {
    if (!connected_) return;
    json status = routes::status_json(domain_, server_.lease_state());
    if (status == last_status_) return;
    last_status_at_ = std::chrono::steady_clock::now();
    publish("status", status, 1, true);
    last_status_ = std::move(status);
}

void CellPublisher::register_metrics(api::Metrics& metrics) {
    delivery_lag_ = &metrics.histogram("armd_mqtt_delivery_lag_seconds", "Sorted object committed to the broker's PUBACK",
                                       {0.005, 0.01, 0.02, 0.05, 0.1, 0.5, 1, 5, 30, 300});
    auto& connected = metrics.gauge("armd_mqtt_connected", "1 while armd is connected to its MQTT broker");
    auto& depth = metrics.gauge("armd_mqtt_outbox_depth", "Sorted objects not yet acknowledged by the broker");
    auto& oldest = metrics.gauge("armd_mqtt_outbox_oldest_age_seconds", "Age of the oldest undelivered object: how far delivery lags");
    auto& delivered = metrics.counter("armd_mqtt_delivered_total", "Sorted objects the broker acknowledged");
    auto& dropped = metrics.counter("armd_mqtt_outbox_dropped_total", "Sorted objects dropped past the outbox's bounds");
    metrics.on_collect([alive = std::weak_ptr<CellPublisher*>(alive_), &connected, &depth, &oldest, &delivered, &dropped] {
        const auto self = alive.lock();
        if (!self) {
            connected.set(0);
            return;
        }
        const auto figures = (*self)->outbox_.figures();
        connected.set((*self)->connected_ ? 1 : 0);
        depth.set(static_cast<double>(figures.depth));
        oldest.set(figures.oldest_age_s);
        delivered.inc(static_cast<double>(figures.delivered_total) - delivered.value());
        dropped.inc(static_cast<double>(figures.dropped_total) - dropped.value());
    });
}

void CellPublisher::publish_counts() { publish("counts", routes::counts_json(counts_), 1, true); }

void CellPublisher::publish(const std::string& leaf, const json& payload, int qos, bool retain) {
    if (!connected_ || !link_) return;
    const std::string text = payload.is_string() ? payload.get<std::string>() : payload.dump();
    if (auto sent = link_->publish(config_.cell_topic(leaf), text, qos, retain); !sent) {
        log::warn("mqtt.publish_failed", {{"topic", config_.cell_topic(leaf)}, {"error", sent.error().message}});
    }
}

json CellPublisher::state_json() const {
    const auto figures = outbox_.figures();
    return {{"broker", config_.url},
            {"cell", config_.cell},
            {"topic_prefix", config_.topic_prefix},
            {"page_url", config_.page_url.empty() ? json(nullptr) : json(config_.page_url)},
            {"connected", connected_},
            {"last_error", last_error_ ? json(*last_error_) : json(nullptr)},
            {"outbox",
             {{"depth", figures.depth},
              {"in_flight", figures.in_flight},
              {"delivered_total", figures.delivered_total},
              {"dropped_total", figures.dropped_total},
              {"oldest_age_s", figures.oldest_age_s},
              {"last_delivery_lag_s", figures.last_delivery_lag_s}}}};
}

}  // namespace armd::mqtt
