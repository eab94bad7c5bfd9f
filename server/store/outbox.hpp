#pragma once
// The MQTT outbox table (db/migrations/0005_outbox.sql): entries naming sorted objects still to
// be delivered, in commit order. A trigger writes an entry inside the INSERT of every object row
// while the outbox is enabled; the publisher reads the head, deletes what the broker acknowledged
// and trims what outgrew the bounds.
#include <chrono>
#include <cstdint>
#include <optional>
#include <vector>

#include "common/result.hpp"
#include "store/database.hpp"
#include "store/records.hpp"

namespace armd::store {

struct OutboxEntry {
    std::int64_t seq = 0;
    std::int64_t object_id = 0;
    Timestamp enqueued_at;
};

// How much undelivered history the outbox keeps while the broker is away: the oldest entries
// beyond either bound are dropped (and counted by the caller). Zero means no bound of that kind.
struct OutboxBounds {
    std::int64_t max_entries = 100000;
    std::chrono::seconds max_age = std::chrono::hours(24 * 7);
};

// Whether objects recorded from now on get an entry; kept in the file, so set it at every start.
Status set_outbox_enabled(Database& db, bool enabled);
// Up to `limit` entries after `after_seq`, oldest first.
Result<std::vector<OutboxEntry>> outbox_after(Database& db, std::int64_t after_seq, int limit);
// Error "not_found" when the entry is gone already (trimmed, or acknowledged twice).
Status remove_outbox_entry(Database& db, std::int64_t seq);
Result<std::int64_t> outbox_depth(Database& db);
// The oldest entry's time, when there is one: how far delivery lags.
Result<std::optional<Timestamp>> oldest_outbox_entry(Database& db);
// Deletes the entries beyond the bounds as of `now`; returns how many.
Result<std::int64_t> trim_outbox(Database& db, const OutboxBounds& bounds, Timestamp now);
// The sorted object an entry names; error "not_found" if its row is gone.
Result<SortedObject> outbox_object(Database& db, std::int64_t object_id);

}  // namespace armd::store
