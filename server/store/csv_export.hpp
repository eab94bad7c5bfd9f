#pragma once
// The history as CSV, read a chunk at a time: each call steps the query on until the chunk is
// full, so an export of a million rows never holds more than one chunk, and its reader (the HTTP
// session) can send each chunk before asking for the next.
#include <cstddef>
#include <optional>
#include <string>

#include "common/result.hpp"
#include "store/database.hpp"
#include "store/filter.hpp"

namespace armd::store {

inline constexpr std::size_t default_csv_chunk_bytes = 64 * 1024;

// Columns: id, job_id, time_utc (ISO 8601, microseconds), mode, class, outcome, height_mm,
// distance_mm, confidence, destination, cycle_time_s, raw_samples (JSON).
class CsvExport {
public:
    // Refuses a bad filter ("invalid_filter") before anything is read. `own` is the connection
    // the export reads on and keeps, when it has one of its own; else it reads on `db`.
    static Result<CsvExport> open(Database& db, const ObjectFilter& filter, const Ordering& ordering,
                                  std::optional<Database> own = std::nullopt);

    // The header row first, then whole records until a chunk reaches `chunk_bytes` (it ends at
    // the first record past that size); "" once every row has been read.
    Result<std::string> next(std::size_t chunk_bytes = default_csv_chunk_bytes);

private:
    CsvExport(std::optional<Database> own, Statement select) : own_(std::move(own)), select_(std::move(select)) {}

    std::optional<Database> own_;  // before select_: the statement is finalized first
    Statement select_;
    bool header_sent_ = false;
    bool done_ = false;
};

}  // namespace armd::store
