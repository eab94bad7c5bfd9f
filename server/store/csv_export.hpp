#pragma once
// The history as CSV, streamed: rows are read one at a time and handed to the sink in chunks,
// so an export of a million rows never holds them all in memory.
#include <cstddef>
#include <functional>
#include <string_view>

#include "common/result.hpp"
#include "store/database.hpp"
#include "store/filter.hpp"

namespace armd::store {

// Receives the next chunk; returns false to stop the export (the client went away).
using CsvSink = std::function<bool(std::string_view chunk)>;

inline constexpr std::size_t default_csv_chunk_bytes = 64 * 1024;

// Header row first. Columns: id, job_id, time_utc (ISO 8601, microseconds), mode, class,
// outcome, height_mm, distance_mm, confidence, destination, cycle_time_s, raw_samples (JSON).
// A sink that stops the export gives "export_cancelled".
Status export_csv(Database& db, const ObjectFilter& filter, const Ordering& ordering,
                  const CsvSink& sink, std::size_t chunk_bytes = default_csv_chunk_bytes);

}  // namespace armd::store
