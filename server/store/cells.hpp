#pragma once
// Fast filtered totals. A COUNT(*) over a million matching rows costs tens of milliseconds, so
// every object belongs to a cell (mode, class, outcome, 1 mm height bin) and carries its rank
// in that cell in (time, id) order. The number of a cell's objects in [from, to) is then
// rank(before to) - rank(before from): two index seeks per cell, independent of the row count.
// Height bins only partly inside the filter's range are counted row by row. See docs/store.md.
#include <cstdint>

#include "common/result.hpp"
#include "store/database.hpp"
#include "store/filter.hpp"
#include "store/records.hpp"

namespace armd::store {

struct Cell {
    int mode;
    HeightClass height_class;
    Outcome outcome;
    std::int64_t height_bin;
};

std::int64_t height_bin_of(double height_mm);

// Within the caller's write transaction, before the row is inserted: moves the cell's later
// objects up one rank and returns the new object's rank. Objects normally arrive in time
// order, so nothing moves.
Result<std::int64_t> take_rank(Database& db, const Cell& cell, std::int64_t time_us);

// The number of objects a validated filter matches.
Result<std::int64_t> count_objects(Database& db, const ObjectFilter& filter);

}  // namespace armd::store
