#pragma once
// Fast filtered totals. A COUNT(*) over a million matching rows costs tens of milliseconds, so
// every object belongs to a cell (mode, class, outcome, 1 mm height bin) and carries its rank
// in that cell in (time, id) order. The number of a cell's objects in [from, to) is then
// rank(before to) - rank(before from): two index seeks per cell, independent of the row count.
// Height bins only partly inside the filter's range are counted row by row. Each object also
// carries its cell's height sums up to itself, so statistics are differences of sums in the same
// way. See docs/store.md.
#include <cstdint>
#include <vector>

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

// A new object's place in its cell: its rank, and the cell's sums of height_mm and of its
// square over the objects up to and including it.
struct CellPlace {
    std::int64_t rank = 0;
    double height_sum_mm = 0;
    double height_sq_sum_mm = 0;
};

// The objects of one cell that a filter matches, summed.
struct CellSums {
    HeightClass height_class;
    Outcome outcome;
    std::int64_t height_bin;
    std::int64_t count;
    double height_sum_mm;
    double height_sq_sum_mm;
    std::int64_t first_us;  // the earliest and latest matching object's time
    std::int64_t last_us;
};

std::int64_t height_bin_of(double height_mm);

// Within the caller's write transaction, before the row is inserted: moves the cell's later
// objects up one rank (and their sums up by this height) and returns the new object's place.
// Objects normally arrive in time order, so nothing moves.
Result<CellPlace> take_place(Database& db, const Cell& cell, std::int64_t time_us, double height_mm);

// The number of objects a validated filter matches.
Result<std::int64_t> count_objects(Database& db, const ObjectFilter& filter);

// Every cell with objects that a validated filter without a job matches, with their sums: a
// few index seeks per cell, and row by row only in the one or two height bins that straddle a
// bound of the filter's height range.
Result<std::vector<CellSums>> sum_cells(Database& db, const ObjectFilter& filter);

}  // namespace armd::store
