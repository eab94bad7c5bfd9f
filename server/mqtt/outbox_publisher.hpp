#pragma once
// Drains the outbox (store/outbox.hpp) to the broker: entries in seq order, QoS 1, at most a
// window of them unacknowledged; an entry is deleted only when its PUBACK arrives. After a
// reconnect everything still in the outbox is sent again from its head, so a message the
// broker never acknowledged is never lost, and a consumer may see one twice: it drops repeats
// by (cell, object id), which every message carries. Trims what outgrew the bounds, counting it.
#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/steady_timer.hpp>

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <string>

#include "common/result.hpp"
#include "store/database.hpp"
#include "store/outbox.hpp"

namespace armd::mqtt {

struct OutboxFigures {
    std::int64_t depth = 0;            // entries not yet acknowledged
    std::int64_t in_flight = 0;        // sent, waiting for their PUBACK
    std::int64_t delivered_total = 0;  // acknowledged since start
    std::int64_t dropped_total = 0;    // trimmed by the bounds, or naming a row that is gone
    double oldest_age_s = 0;           // the head's age: how far delivery lags now
    double last_delivery_lag_s = 0;    // commit to PUBACK of the last acknowledged entry
};

class OutboxPublisher {
public:
    // Publishes one payload to the objects topic with QoS 1: its message id, or an error.
    using Send = std::function<Result<int>(const std::string& payload)>;
    // Told of every acknowledged entry's lag (commit to PUBACK), for the metrics.
    using Delivered = std::function<void(double lag_s)>;
    static constexpr int kWindow = 32;

    OutboxPublisher(boost::asio::any_io_executor executor, store::Database& db, store::OutboxBounds bounds,
                    std::string cell, Send send, Delivered delivered = {});
    OutboxPublisher(const OutboxPublisher&) = delete;
    OutboxPublisher& operator=(const OutboxPublisher&) = delete;

    void connected();
    void disconnected();
    void acknowledged(int mid);
    // A row was committed (with its entry): send it if the window allows.
    void wake();

    // Reads the outbox's head for its age.
    OutboxFigures figures() const;

private:
    struct InFlight {
        std::int64_t seq;
        store::Timestamp enqueued_at;
    };

    void fill();
    // False when nothing more can go now (not connected, or the link refused).
    bool send_entry(const store::OutboxEntry& entry);
    void trim();
    void schedule_trim();
    void refresh_depth();

    store::Database& db_;
    store::OutboxBounds bounds_;
    std::string cell_;
    Send send_;
    Delivered delivered_;
    bool connected_ = false;
    std::int64_t last_sent_seq_ = 0;
    std::map<int, InFlight> in_flight_;  // by message id
    OutboxFigures figures_;
    boost::asio::steady_timer trim_timer_;
};

}  // namespace armd::mqtt
