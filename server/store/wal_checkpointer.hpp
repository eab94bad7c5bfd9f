#pragma once
// Checkpoints the history file's WAL from a connection and a thread of its own. Left to SQLite,
// the commit that crosses the autocheckpoint threshold copies the WAL back into the database and
// fsyncs it, inside that commit: one object's insert during sorting then takes hundreds of
// milliseconds instead of a fraction of one. The store turns autocheckpoint off and this runs a
// PASSIVE checkpoint (never waits for, never blocks the writer or readers) every `period`.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "common/result.hpp"
#include "store/database.hpp"

namespace armd::store {

// What the last checkpoint found: frames in the WAL, and how many of them are now in the database.
struct CheckpointProgress {
    std::int64_t wal_frames = 0;
    std::int64_t checkpointed_frames = 0;
    std::uint64_t runs = 0;
};

class WalCheckpointer {
public:
    static Result<std::unique_ptr<WalCheckpointer>> start(const std::string& path, std::chrono::milliseconds period);
    WalCheckpointer(const WalCheckpointer&) = delete;
    WalCheckpointer& operator=(const WalCheckpointer&) = delete;
    // Stops the thread; the store's own connection checkpoints what is left when it closes.
    ~WalCheckpointer();

    CheckpointProgress progress() const;

private:
    WalCheckpointer(Database db, std::chrono::milliseconds period);
    void run(std::stop_token stop);
    void checkpoint();

    Database db_;
    std::chrono::milliseconds period_;
    mutable std::mutex mutex_;
    std::condition_variable_any wake_;
    CheckpointProgress progress_;
    std::jthread thread_;  // last: it starts once everything it uses exists
};

}  // namespace armd::store
