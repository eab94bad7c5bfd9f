#include "fleet/fleet_subscriber.hpp"

#include "common/log.hpp"

namespace armd::fleet {

FleetSubscriber::FleetSubscriber(const mqtt::MqttConfig& config, std::function<void()> changed)
    : view_(config.topic_prefix), broker_{config.url, false, std::nullopt}, changed_(std::move(changed)) {}

Result<std::unique_ptr<FleetSubscriber>> FleetSubscriber::start(boost::asio::any_io_executor executor,
                                                                const mqtt::MqttConfig& config,
                                                                std::function<void()> changed) {
    auto subscriber = std::unique_ptr<FleetSubscriber>(new FleetSubscriber(config, std::move(changed)));
    FleetSubscriber* self = subscriber.get();
    mqtt::LinkEvents events{
        .connected = [self] { self->on_connected(); },
        .disconnected = [self](std::string why) { self->on_disconnected(std::move(why)); },
        .acknowledged = nullptr,
        .message = [self](std::string topic, std::string payload) { self->on_message(topic, payload); },
    };
    auto link = mqtt::MqttLink::start(std::move(executor), config, will(config), std::move(events));
    if (!link) return link.error();
    subscriber->link_ = std::move(link).value();
    return subscriber;
}

// MqttLink always sets a will, and a view has nobody to tell that it is gone: it publishes
// nothing, and may log in as a user that can only read. So the will lies outside every cell's
// `<prefix>/<cell>/` topics, where no view's subscription and no cell's name can meet it, and is
// empty: a broker that may publish it stores nothing (an empty retained message clears the
// topic), and one whose ACL forbids it drops it (mosquitto 2.0 still accepts the connection).
mqtt::Will FleetSubscriber::will(const mqtt::MqttConfig& config) {
    return {config.topic_prefix + "/fleet/" + config.client_id + "/online", ""};
}

Snapshot FleetSubscriber::snapshot(std::chrono::steady_clock::time_point now) const {
    return {broker_, view_.rows(now)};
}

void FleetSubscriber::on_connected() {
    broker_.connected = true;
    broker_.last_error.reset();
    for (const auto& pattern : view_.subscriptions()) {
        if (auto subscribed = link_->subscribe(pattern, 1); !subscribed) {
            log::warn("fleet.subscribe_failed", {{"pattern", pattern}, {"error", subscribed.error().message}});
            broker_.last_error = subscribed.error().message;
        }
    }
    log::info("fleet.connected", {{"broker", broker_.url}});
    changed_();
}

void FleetSubscriber::on_disconnected(std::string why) {
    broker_.connected = false;
    log::warn("fleet.disconnected", {{"broker", broker_.url}, {"why", why}});
    broker_.last_error = std::move(why);
    changed_();
}

void FleetSubscriber::on_message(const std::string& topic, const std::string& payload) {
    if (auto applied = view_.apply(topic, payload, Instant::now()); !applied) {
        // A cell that keeps sending what this view cannot read would otherwise fill the log.
        if (reported_.insert(topic).second) log::warn("fleet.bad_message", {{"error", applied.error().message}});
        return;
    }
    changed_();
}

}  // namespace armd::fleet
