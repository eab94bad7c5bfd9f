#include "store/outbox.hpp"

#include <string>

#include "store/object_rows.hpp"
#include "store/sql_filter.hpp"

namespace armd::store {

namespace {

Result<std::int64_t> single_integer(Database& db, const std::string& sql) {
    auto query = db.cached(sql);
    if (!query) return query.error();
    auto row = (*query)->step();
    if (!row) return row.error();
    return *row ? (*query)->column_int64(0) : 0;
}

Result<std::int64_t> run_counting(Database& db, const std::string& sql, const std::vector<SqlValue>& values) {
    auto statement = db.cached(sql);
    if (!statement) return statement.error();
    if (auto bound = (*statement)->bind_all(values); !bound) return bound.error();
    if (auto ran = (*statement)->run(); !ran) return ran.error();
    return db.changes();
}

}  // namespace

Status set_outbox_enabled(Database& db, bool enabled) {
    auto set = run_counting(db, "UPDATE outbox_state SET enabled = ? WHERE id = 1", {std::int64_t{enabled ? 1 : 0}});
    if (!set) return set.error();
    return Ok{};
}

Result<std::vector<OutboxEntry>> outbox_after(Database& db, std::int64_t after_seq, int limit) {
    auto query = db.cached("SELECT seq, object_id, enqueued_us FROM outbox WHERE seq > ? ORDER BY seq LIMIT ?");
    if (!query) return query.error();
    if (auto bound = (*query)->bind_all({after_seq, std::int64_t{limit}}); !bound) return bound.error();
    std::vector<OutboxEntry> entries;
    while (true) {
        auto row = (*query)->step();
        if (!row) return row.error();
        if (!*row) break;
        entries.push_back({(*query)->column_int64(0), (*query)->column_int64(1), from_us((*query)->column_int64(2))});
    }
    return entries;
}

Status remove_outbox_entry(Database& db, std::int64_t seq) {
    auto removed = run_counting(db, "DELETE FROM outbox WHERE seq = ?", {seq});
    if (!removed) return removed.error();
    if (*removed == 0) return make_error("not_found", "no outbox entry " + std::to_string(seq));
    return Ok{};
}

Result<std::int64_t> outbox_depth(Database& db) { return single_integer(db, "SELECT count(*) FROM outbox"); }

Result<std::optional<Timestamp>> oldest_outbox_entry(Database& db) {
    auto query = db.cached("SELECT enqueued_us FROM outbox ORDER BY seq LIMIT 1");
    if (!query) return query.error();
    auto row = (*query)->step();
    if (!row) return row.error();
    if (!*row) return std::optional<Timestamp>();
    return std::optional<Timestamp>(from_us((*query)->column_int64(0)));
}

Result<std::int64_t> trim_outbox(Database& db, const OutboxBounds& bounds, Timestamp now) {
    std::int64_t dropped = 0;
    if (bounds.max_age.count() > 0) {
        const auto cutoff = now - std::chrono::duration_cast<std::chrono::microseconds>(bounds.max_age);
        auto aged = run_counting(db, "DELETE FROM outbox WHERE enqueued_us < ?", {to_us(cutoff)});
        if (!aged) return aged.error();
        dropped += *aged;
    }
    if (bounds.max_entries > 0) {
        // The newest max_entries stay: everything below the seq of the max_entries-th newest goes.
        auto excess = run_counting(db,
                                   "DELETE FROM outbox WHERE seq <= (SELECT seq FROM outbox ORDER BY seq DESC "
                                   "LIMIT 1 OFFSET ?)",
                                   {bounds.max_entries});
        if (!excess) return excess.error();
        dropped += *excess;
    }
    return dropped;
}

Result<SortedObject> outbox_object(Database& db, std::int64_t object_id) {
    auto query = db.cached("SELECT " + std::string(object_columns) + " FROM objects WHERE id = ?");
    if (!query) return query.error();
    if (auto bound = (*query)->bind(1, object_id); !bound) return bound.error();
    auto row = (*query)->step();
    if (!row) return row.error();
    if (!*row) return make_error("not_found", "no object " + std::to_string(object_id));
    return read_object(**query);
}

}  // namespace armd::store
