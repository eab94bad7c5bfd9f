#include "store/wal_checkpointer.hpp"

#include "common/log.hpp"

namespace armd::store {

Result<std::unique_ptr<WalCheckpointer>> WalCheckpointer::start(const std::string& path,
                                                                std::chrono::milliseconds period) {
    auto db = Database::open(path);
    if (!db) return db.error();
    return std::unique_ptr<WalCheckpointer>(new WalCheckpointer(std::move(db).value(), period));
}

WalCheckpointer::WalCheckpointer(Database db, std::chrono::milliseconds period)
    : db_(std::move(db)), period_(period), thread_([this](std::stop_token stop) { run(std::move(stop)); }) {}

// The jthread, destroyed first, asks the loop to stop (which wakes its wait) and joins it.
WalCheckpointer::~WalCheckpointer() = default;

CheckpointProgress WalCheckpointer::progress() const {
    std::lock_guard lock(mutex_);
    return progress_;
}

void WalCheckpointer::run(std::stop_token stop) {
    std::unique_lock lock(mutex_);
    while (true) {
        wake_.wait_for(lock, stop, period_, [] { return false; });
        if (stop.stop_requested()) return;
        lock.unlock();
        checkpoint();
        lock.lock();
    }
}

void WalCheckpointer::checkpoint() {
    // The pragma answers one row: busy flag, frames in the WAL, frames checkpointed.
    auto statement = db_.prepare("PRAGMA wal_checkpoint(PASSIVE)");
    if (!statement) {
        log::warn("store.checkpoint_failed", {{"message", statement.error().message}});
        return;
    }
    auto row = statement->step();
    if (!row || !*row) {
        log::warn("store.checkpoint_failed", {{"message", row ? "no result row" : row.error().message}});
        return;
    }
    std::lock_guard lock(mutex_);
    progress_.wal_frames = statement->column_int64(1);
    progress_.checkpointed_frames = statement->column_int64(2);
    ++progress_.runs;
}

}  // namespace armd::store
