#include "mqtt/outbox_publisher.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>

#include "common/log.hpp"
#include "routes/domain_json.hpp"

namespace armd::mqtt {

namespace {

// Bounds are enforced this often, and at start; between two trims the outbox may pass its entry
// bound by what one period sorts, a few entries.
constexpr auto kTrimPeriod = std::chrono::seconds(10);

double seconds_since(store::Timestamp then) {
    return std::chrono::duration<double>(store::timestamp_now() - then).count();
}

}  // namespace

OutboxPublisher::OutboxPublisher(boost::asio::any_io_executor executor, store::Database& db, store::OutboxBounds bounds,
                                 std::string cell, Send send, Delivered delivered)
    : db_(db), bounds_(bounds), cell_(std::move(cell)), send_(std::move(send)), delivered_(std::move(delivered)),
      trim_timer_(std::move(executor)) {
    trim();
    schedule_trim();
}

void OutboxPublisher::connected() {
    connected_ = true;
    in_flight_.clear();
    last_sent_seq_ = 0;
    fill();
}

void OutboxPublisher::disconnected() { connected_ = false; }

void OutboxPublisher::wake() {
    ++figures_.depth;
    fill();
}

void OutboxPublisher::acknowledged(int mid) {
    const auto it = in_flight_.find(mid);
    if (it == in_flight_.end()) return;  // a message sent before the last reconnect, sent again since
    const InFlight entry = it->second;
    in_flight_.erase(it);
    if (auto removed = store::remove_outbox_entry(db_, entry.seq); removed) {
        --figures_.depth;
        ++figures_.delivered_total;
        figures_.last_delivery_lag_s = seconds_since(entry.enqueued_at);
        if (delivered_) delivered_(figures_.last_delivery_lag_s);
    } else if (removed.error().code != "not_found") {
        log::error("mqtt.outbox_failed", {{"seq", entry.seq}, {"error", removed.error().message}});
    }
    fill();
}

void OutboxPublisher::fill() {
    while (connected_ && static_cast<int>(in_flight_.size()) < kWindow) {
        auto entries = store::outbox_after(db_, last_sent_seq_, kWindow - static_cast<int>(in_flight_.size()));
        if (!entries) {
            log::error("mqtt.outbox_failed", {{"error", entries.error().message}});
            return;
        }
        if (entries->empty()) return;
        for (const auto& entry : *entries) {
            if (!send_entry(entry)) return;
        }
    }
}

bool OutboxPublisher::send_entry(const store::OutboxEntry& entry) {
    auto object = store::outbox_object(db_, entry.object_id);
    if (!object) {
        // The row went (the history was cleared): nothing is left to deliver.
        log::warn("mqtt.outbox_dropped", {{"seq", entry.seq}, {"object_id", entry.object_id}, {"why", object.error().message}});
        if (store::remove_outbox_entry(db_, entry.seq)) --figures_.depth;
        ++figures_.dropped_total;
        last_sent_seq_ = entry.seq;
        return true;
    }
    const nlohmann::json payload = {{"cell", cell_}, {"object", routes::object_json(*object)}};
    auto mid = send_(payload.dump());
    if (!mid) return false;  // told again when the link is back
    in_flight_[*mid] = {entry.seq, entry.enqueued_at};
    last_sent_seq_ = entry.seq;
    return true;
}

void OutboxPublisher::trim() {
    auto dropped = store::trim_outbox(db_, bounds_, store::timestamp_now());
    if (!dropped) {
        log::error("mqtt.outbox_failed", {{"error", dropped.error().message}});
    } else if (*dropped > 0) {
        figures_.dropped_total += *dropped;
        log::warn("mqtt.outbox_trimmed", {{"dropped", *dropped}, {"max_entries", bounds_.max_entries},
                                          {"max_age_s", static_cast<long long>(bounds_.max_age.count())}});
    }
    refresh_depth();
}

void OutboxPublisher::schedule_trim() {
    trim_timer_.expires_after(kTrimPeriod);
    trim_timer_.async_wait([this](boost::system::error_code ec) {
        if (ec) return;
        trim();
        schedule_trim();
    });
}

// A count of the whole table: at start and after trims only; sends and acks keep it between.
void OutboxPublisher::refresh_depth() {
    if (auto depth = store::outbox_depth(db_); depth) figures_.depth = *depth;
}

OutboxFigures OutboxPublisher::figures() const {
    OutboxFigures out = figures_;
    out.in_flight = static_cast<std::int64_t>(in_flight_.size());
    auto oldest = store::oldest_outbox_entry(db_);
    out.oldest_age_s = oldest && *oldest ? std::max(0.0, seconds_since(**oldest)) : 0.0;
    return out;
}

}  // namespace armd::mqtt
