#include "fleet/snapshot_pacer.hpp"

namespace armd::fleet {

SnapshotPacer::SnapshotPacer(boost::asio::any_io_executor executor, Clock::duration interval, Take take, Emit emit)
    : timer_(std::move(executor)), interval_(interval), take_(std::move(take)), emit_(std::move(emit)) {}

void SnapshotPacer::poke() {
    if (Clock::now() >= next_) look();
}

void SnapshotPacer::look() {
    const auto now = Clock::now();
    Snapshot snapshot = take_(now);
    if (!last_ || *last_ != snapshot) {
        emit_(snapshot);
        last_ = std::move(snapshot);
        next_ = now + interval_;
    }
    wake_at(now + interval_);
}

void SnapshotPacer::wake_at(Clock::time_point at) {
    timer_.expires_at(at);  // cancels the wait before, whose handler then does nothing
    timer_.async_wait([this](boost::system::error_code ec) {
        if (!ec) look();
    });
}

}  // namespace armd::fleet
