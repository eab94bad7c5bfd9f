#include "store/cells.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "store/sql_filter.hpp"

namespace armd::store {

namespace {

constexpr std::int64_t unbounded_low = std::numeric_limits<std::int64_t>::min();
constexpr std::int64_t unbounded_high = std::numeric_limits<std::int64_t>::max();

constexpr std::string_view same_cell =
    "o.mode = c.mode AND o.class = c.class AND o.outcome = c.outcome "
    "AND o.height_bin = c.height_bin";

// Keeps floor/ceil of an absurd filter value inside int64 (casting beyond it is undefined).
std::int64_t to_bin(double value_mm) {
    constexpr double limit = 1e15;
    return static_cast<std::int64_t>(std::clamp(value_mm, -limit, limit));
}

// Conditions on object_cells c for the filter's mode, class and outcome.
void add_cell_conditions(const ObjectFilter& filter, std::string& sql,
                         std::vector<SqlValue>& values) {
    if (filter.mode) {
        sql += " AND c.mode = ?";
        values.emplace_back(std::int64_t{*filter.mode});
    }
    if (filter.height_class) {
        sql += " AND c.class = ?";
        values.emplace_back(std::string(to_string(*filter.height_class)));
    }
    if (filter.outcome) {
        sql += " AND c.outcome = ?";
        values.emplace_back(std::string(to_string(*filter.outcome)));
    }
}

struct HeightBins {
    std::int64_t first_full = unbounded_low;  // bins [first_full, last_full] lie wholly inside
    std::int64_t last_full = unbounded_high;
    std::vector<std::int64_t> partial;        // bins that straddle a bound
};

HeightBins height_bins(const ObjectFilter& filter) {
    HeightBins bins;
    std::vector<std::int64_t> edges;
    if (filter.height_min_m) {
        const double min_mm = *filter.height_min_m * mm_per_m;
        bins.first_full = to_bin(std::ceil(min_mm));
        edges.push_back(to_bin(std::floor(min_mm)));
    }
    if (filter.height_max_m) {
        // Bin b covers [b, b + 1), so it is wholly inside when b + 1 <= max.
        const double max_mm = *filter.height_max_m * mm_per_m;
        bins.last_full = to_bin(std::floor(max_mm)) - 1;
        edges.push_back(to_bin(std::floor(max_mm)));
    }
    for (std::int64_t edge : edges) {
        const bool full = edge >= bins.first_full && edge <= bins.last_full;
        if (!full && std::find(bins.partial.begin(), bins.partial.end(), edge) ==
                         bins.partial.end()) {
            bins.partial.push_back(edge);
        }
    }
    return bins;
}

Result<std::int64_t> single_value(Database& db, const std::string& sql,
                                  const std::vector<SqlValue>& values) {
    auto statement = db.cached(sql);
    if (!statement) return statement.error();
    if (auto status = (*statement)->bind_all(values); !status) return status.error();
    auto row = (*statement)->step();
    if (!row) return row.error();
    return (*statement)->column_int64(0);
}

std::string rank_before(std::string_view bound) {
    return "coalesce((SELECT o.cell_rank FROM objects o WHERE " + std::string(same_cell) +
           " AND o.time_us < " + std::string(bound) +
           " ORDER BY o.time_us DESC, o.cell_rank DESC LIMIT 1), 0)";
}

Result<std::int64_t> count_full_bins(Database& db, const ObjectFilter& filter,
                                     const HeightBins& bins) {
    std::string sql = "SELECT coalesce(sum(" + rank_before("?1") + " - " + rank_before("?2") +
                      "), 0) FROM object_cells c WHERE c.height_bin BETWEEN ?3 AND ?4";
    std::vector<SqlValue> values{filter.to ? to_us(*filter.to) : unbounded_high,
                                 filter.from ? to_us(*filter.from) : unbounded_low,
                                 bins.first_full, bins.last_full};
    add_cell_conditions(filter, sql, values);
    return single_value(db, sql, values);
}

// ?1..?5 of a partial bin's query: the filter's time and height bounds (open ends as the
// widest values) and the bin.
std::vector<SqlValue> partial_bin_values(const ObjectFilter& filter, std::int64_t bin) {
    return {filter.from ? to_us(*filter.from) : unbounded_low,
            filter.to ? to_us(*filter.to) : unbounded_high,
            filter.height_min_m ? *filter.height_min_m * mm_per_m : std::numeric_limits<double>::lowest(),
            filter.height_max_m ? *filter.height_max_m * mm_per_m : std::numeric_limits<double>::max(), bin};
}

Result<std::int64_t> count_partial_bin(Database& db, const ObjectFilter& filter,
                                       std::int64_t bin) {
    std::string sql = "SELECT coalesce(sum((SELECT count(*) FROM objects o WHERE " +
                      std::string(same_cell) +
                      " AND o.time_us >= ?1 AND o.time_us < ?2"
                      " AND o.height_mm >= ?3 AND o.height_mm <= ?4)), 0)"
                      " FROM object_cells c WHERE c.height_bin = ?5";
    std::vector<SqlValue> values = partial_bin_values(filter, bin);
    add_cell_conditions(filter, sql, values);
    return single_value(db, sql, values);
}

Result<std::int64_t> count_rows(Database& db, const ObjectFilter& filter) {
    const SqlWhere where = where_clause(filter);
    return single_value(db, "SELECT count(*) FROM objects" + where.clause, where.values);
}

}  // namespace

std::int64_t height_bin_of(double height_mm) { return to_bin(std::floor(height_mm)); }

Result<CellPlace> take_place(Database& db, const Cell& cell, std::int64_t time_us, double height_mm) {
    const std::vector<SqlValue> key{std::int64_t{cell.mode},
                                    std::string(to_string(cell.height_class)),
                                    std::string(to_string(cell.outcome)), cell.height_bin,
                                    time_us};
    constexpr std::string_view in_cell =
        " WHERE mode = ? AND class = ? AND outcome = ? AND height_bin = ?";
    CellPlace place;
    {
        // Reset (as the handle goes) before the update below writes the rows it read.
        auto before = db.cached("SELECT cell_rank, cell_height_sum, cell_height_sq_sum FROM objects" +
                                std::string(in_cell) +
                                " AND time_us <= ? ORDER BY time_us DESC, cell_rank DESC LIMIT 1");
        if (!before) return before.error();
        if (auto status = (*before)->bind_all(key); !status) return status.error();
        auto found = (*before)->step();
        if (!found) return found.error();
        if (*found) place = {(*before)->column_int64(0), (*before)->column_double(1), (*before)->column_double(2)};
    }
    const double square = height_mm * height_mm;
    place.rank += 1;
    place.height_sum_mm += height_mm;
    place.height_sq_sum_mm += square;
    auto later = db.cached(
        "UPDATE objects SET cell_rank = cell_rank + 1, cell_height_sum = cell_height_sum + ?6, "
        "cell_height_sq_sum = cell_height_sq_sum + ?7 WHERE mode = ?1 AND class = ?2 AND outcome = ?3 "
        "AND height_bin = ?4 AND time_us > ?5");
    if (!later) return later.error();
    std::vector<SqlValue> moved = key;
    moved.emplace_back(height_mm);
    moved.emplace_back(square);
    if (auto status = (*later)->bind_all(moved); !status) return status.error();
    if (auto status = (*later)->run(); !status) return status.error();
    auto cells = db.cached(
        "INSERT OR IGNORE INTO object_cells (mode, class, outcome, height_bin) VALUES (?, ?, ?, ?)");
    if (!cells) return cells.error();
    if (auto status = (*cells)->bind_all({key.begin(), key.end() - 1}); !status) {
        return status.error();
    }
    if (auto status = (*cells)->run(); !status) return status.error();
    return place;
}

Result<std::int64_t> count_objects(Database& db, const ObjectFilter& filter) {
    // A job's rows are few and adjacent in the job index; ranks do not know jobs.
    if (filter.job_id) return count_rows(db, filter);
    const HeightBins bins = height_bins(filter);
    std::int64_t total = 0;
    if (bins.first_full <= bins.last_full) {
        auto full = count_full_bins(db, filter, bins);
        if (!full) return full;
        total += *full;
    }
    for (std::int64_t bin : bins.partial) {
        auto partial = count_partial_bin(db, filter, bin);
        if (!partial) return partial;
        total += *partial;
    }
    return total;
}

namespace {

// The row of one cell's sums a statement gives: class, outcome, height_bin, count, sum, sum of
// squares, first and last time.
Status read_cell_sums(Statement& select, std::vector<CellSums>& out) {
    for (;;) {
        auto row = select.step();
        if (!row) return row.error();
        if (!*row) return Ok{};
        const auto height_class = parse_height_class(select.column_text(0));
        const auto outcome = parse_outcome(select.column_text(1));
        if (!height_class || !outcome) continue;  // the CHECK constraints make this unreachable
        out.push_back({*height_class, *outcome, select.column_int64(2), select.column_int64(3),
                       select.column_double(4), select.column_double(5), select.column_int64(6),
                       select.column_int64(7)});
    }
}

// A cell's objects in [from, to): the last one before `to` less the last one before `from`, in
// rank and in sums. The CTE is materialised so that each seek runs once per cell.
Status sum_full_bins(Database& db, const ObjectFilter& filter, const HeightBins& bins,
                     std::vector<CellSums>& out) {
    auto last_before = [](std::string_view bound) {
        return "(SELECT o.id FROM objects o WHERE " + std::string(same_cell) + " AND o.time_us < " +
               std::string(bound) + " ORDER BY o.time_us DESC, o.cell_rank DESC LIMIT 1)";
    };
    std::string sql =
        "WITH c AS MATERIALIZED (SELECT c.class, c.outcome, c.height_bin, " + last_before("?1") +
        " AS last_id, " + last_before("?2") + " AS before_id, (SELECT o.time_us FROM objects o WHERE " +
        std::string(same_cell) +
        " AND o.time_us >= ?2 ORDER BY o.time_us, o.cell_rank LIMIT 1) AS first_us"
        " FROM object_cells c WHERE c.height_bin BETWEEN ?3 AND ?4";
    std::vector<SqlValue> values{filter.to ? to_us(*filter.to) : unbounded_high,
                                 filter.from ? to_us(*filter.from) : unbounded_low,
                                 bins.first_full, bins.last_full};
    add_cell_conditions(filter, sql, values);
    sql += ") SELECT c.class, c.outcome, c.height_bin, l.cell_rank - coalesce(b.cell_rank, 0),"
           " l.cell_height_sum - coalesce(b.cell_height_sum, 0),"
           " l.cell_height_sq_sum - coalesce(b.cell_height_sq_sum, 0), c.first_us, l.time_us"
           " FROM c JOIN objects l ON l.id = c.last_id LEFT JOIN objects b ON b.id = c.before_id"
           " WHERE l.cell_rank > coalesce(b.cell_rank, 0)";
    auto select = db.cached(sql);
    if (!select) return select.error();
    if (auto status = (*select)->bind_all(values); !status) return status;
    return read_cell_sums(**select, out);
}

// A bin that straddles a height bound: its rows in the range, from the cell index alone.
Status sum_partial_bin(Database& db, const ObjectFilter& filter, std::int64_t bin,
                       std::vector<CellSums>& out) {
    std::string sql =
        "SELECT c.class, c.outcome, c.height_bin, count(*), sum(o.height_mm),"
        " sum(o.height_mm * o.height_mm), min(o.time_us), max(o.time_us)"
        " FROM object_cells c JOIN objects o ON " + std::string(same_cell) +
        " WHERE o.time_us >= ?1 AND o.time_us < ?2 AND o.height_mm >= ?3 AND o.height_mm <= ?4"
        " AND c.height_bin = ?5";
    std::vector<SqlValue> values = partial_bin_values(filter, bin);
    add_cell_conditions(filter, sql, values);
    sql += " GROUP BY c.mode, c.class, c.outcome";
    auto select = db.cached(sql);
    if (!select) return select.error();
    if (auto status = (*select)->bind_all(values); !status) return status;
    return read_cell_sums(**select, out);
}

}  // namespace

Result<std::vector<CellSums>> sum_cells(Database& db, const ObjectFilter& filter) {
    const HeightBins bins = height_bins(filter);
    std::vector<CellSums> cells;
    if (bins.first_full <= bins.last_full) {
        if (auto status = sum_full_bins(db, filter, bins, cells); !status) return status.error();
    }
    for (std::int64_t bin : bins.partial) {
        if (auto status = sum_partial_bin(db, filter, bin, cells); !status) return status.error();
    }
    return cells;
}

}  // namespace armd::store
