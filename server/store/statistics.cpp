#include "store/statistics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>

#include "store/cells.hpp"
#include "store/sql_filter.hpp"

namespace armd::store {

namespace {

constexpr std::array classes{HeightClass::short_object, HeightClass::tall_object, HeightClass::unknown};
constexpr std::array outcomes{Outcome::placed, Outcome::dropped, Outcome::flagged};

// Running sums of one class, in mm.
struct Sums {
    std::int64_t count = 0;
    double sum = 0;
    double sum_of_squares = 0;
};

ClassStatistics summarise(HeightClass height_class, const Sums& sums) {
    ClassStatistics result{height_class, sums.count, 0, 0};
    if (sums.count == 0) return result;
    const auto n = static_cast<double>(sums.count);
    const double mean = sums.sum / n;
    result.mean_height_m = mean / mm_per_m;
    if (sums.count > 1) {
        // Rounding can take the difference a hair below zero for identical heights.
        const double variance = std::max(0.0, (sums.sum_of_squares - n * mean * mean) / (n - 1));
        result.stddev_height_m = std::sqrt(variance) / mm_per_m;
    }
    return result;
}

Status add_counts(Database& db, const ObjectFilter& filter, Statistics& stats) {
    const SqlWhere where = where_clause(filter);
    auto select = db.prepare(
        "SELECT class, outcome, count(*), sum(height_mm), sum(height_mm * height_mm), "
        "min(time_us), max(time_us) FROM objects" +
        where.clause + " GROUP BY class, outcome");
    if (!select) return select.error();
    if (auto status = select->bind_all(where.values); !status) return status;
    std::array<Sums, classes.size()> sums{};
    std::array<std::int64_t, outcomes.size()> outcome_counts{};
    for (;;) {
        auto row = select->step();
        if (!row) return row.error();
        if (!*row) break;
        const auto height_class = parse_height_class(select->column_text(0));
        const auto outcome = parse_outcome(select->column_text(1));
        if (!height_class || !outcome) continue;  // the CHECK constraints make this unreachable
        const std::int64_t count = select->column_int64(2);
        auto& class_sums = sums[static_cast<std::size_t>(*height_class)];
        class_sums.count += count;
        class_sums.sum += select->column_double(3);
        class_sums.sum_of_squares += select->column_double(4);
        outcome_counts[static_cast<std::size_t>(*outcome)] += count;
        stats.total += count;
        const Timestamp first = from_us(select->column_int64(5));
        const Timestamp last = from_us(select->column_int64(6));
        stats.first = stats.first ? std::min(*stats.first, first) : first;
        stats.last = stats.last ? std::max(*stats.last, last) : last;
    }
    for (std::size_t i = 0; i < classes.size(); ++i) {
        stats.classes.push_back(summarise(classes[i], sums[i]));
    }
    for (std::size_t i = 0; i < outcomes.size(); ++i) {
        stats.outcomes.push_back({outcomes[i], outcome_counts[i]});
    }
    return Ok{};
}

Result<std::pair<std::int64_t, std::int64_t>> bin_range(Database& db, const SqlWhere& where,
                                                        double width_mm) {
    auto select = db.prepare("SELECT CAST(floor(min(height_mm) / ?) AS INTEGER), "
                             "CAST(floor(max(height_mm) / ?) AS INTEGER) FROM objects" +
                             where.clause);
    if (!select) return select.error();
    std::vector<SqlValue> values{width_mm, width_mm};
    values.insert(values.end(), where.values.begin(), where.values.end());
    if (auto status = select->bind_all(values); !status) return status.error();
    if (auto row = select->step(); !row) return row.error();
    return std::pair{select->column_int64(0), select->column_int64(1)};
}

Status add_histogram(Database& db, const ObjectFilter& filter, Statistics& stats) {
    const SqlWhere where = where_clause(filter);
    const double width_mm = stats.bin_width_m * mm_per_m;
    auto range = bin_range(db, where, width_mm);
    if (!range) return range.error();
    const auto [low, high] = *range;
    if (high - low + 1 > max_histogram_bins) {
        return make_error("invalid_filter", "bin_width: the histogram would need " +
                                                std::to_string(high - low + 1) +
                                                " bins, more than " +
                                                std::to_string(max_histogram_bins));
    }
    for (std::int64_t bin = low; bin <= high; ++bin) {
        const auto lower = static_cast<double>(bin) * stats.bin_width_m;
        stats.histogram.push_back({lower, lower + stats.bin_width_m, 0});
    }
    auto select = db.prepare("SELECT CAST(floor(height_mm / ?) AS INTEGER) AS bin, count(*) "
                             "FROM objects" + where.clause + " GROUP BY bin");
    if (!select) return select.error();
    std::vector<SqlValue> values{width_mm};
    values.insert(values.end(), where.values.begin(), where.values.end());
    if (auto status = select->bind_all(values); !status) return status;
    for (;;) {
        auto row = select->step();
        if (!row) return row.error();
        if (!*row) return Ok{};
        stats.histogram[static_cast<std::size_t>(select->column_int64(0) - low)].count =
            select->column_int64(1);
    }
}

// A bin width of a whole number of millimetres: each 1 mm cell then lies in one histogram bin.
// The width arrives in metres, so 7 mm comes as 7.000000000000001.
std::optional<std::int64_t> whole_mm(double width_mm) {
    const double rounded = std::round(width_mm);
    if (rounded < 1 || rounded > 1e9 || std::abs(width_mm - rounded) > 1e-9 * rounded) return std::nullopt;
    return static_cast<std::int64_t>(rounded);
}

std::int64_t floor_div(std::int64_t a, std::int64_t b) {
    const std::int64_t q = a / b;
    return (a % b != 0 && (a < 0) != (b < 0)) ? q - 1 : q;
}

Status histogram_from(const std::map<std::int64_t, std::int64_t>& counts, Statistics& stats) {
    if (counts.empty()) return Ok{};
    const std::int64_t low = counts.begin()->first;
    const std::int64_t high = counts.rbegin()->first;
    if (high - low + 1 > max_histogram_bins) {
        return make_error("invalid_filter", "bin_width: the histogram would need " +
                                                std::to_string(high - low + 1) + " bins, more than " +
                                                std::to_string(max_histogram_bins));
    }
    for (std::int64_t bin = low; bin <= high; ++bin) {
        const auto lower = static_cast<double>(bin) * stats.bin_width_m;
        const auto found = counts.find(bin);
        stats.histogram.push_back({lower, lower + stats.bin_width_m, found == counts.end() ? 0 : found->second});
    }
    return Ok{};
}

Status cell_statistics(Database& db, const ObjectFilter& filter, std::int64_t width_mm, Statistics& stats) {
    auto cells = sum_cells(db, filter);
    if (!cells) return cells.error();
    std::array<Sums, classes.size()> sums{};
    std::array<std::int64_t, outcomes.size()> outcome_counts{};
    std::map<std::int64_t, std::int64_t> bins;
    std::optional<std::int64_t> first_us;
    std::optional<std::int64_t> last_us;
    for (const CellSums& cell : *cells) {
        auto& class_sums = sums[static_cast<std::size_t>(cell.height_class)];
        class_sums.count += cell.count;
        class_sums.sum += cell.height_sum_mm;
        class_sums.sum_of_squares += cell.height_sq_sum_mm;
        outcome_counts[static_cast<std::size_t>(cell.outcome)] += cell.count;
        stats.total += cell.count;
        bins[floor_div(cell.height_bin, width_mm)] += cell.count;
        first_us = first_us ? std::min(*first_us, cell.first_us) : cell.first_us;
        last_us = last_us ? std::max(*last_us, cell.last_us) : cell.last_us;
    }
    for (std::size_t i = 0; i < classes.size(); ++i) stats.classes.push_back(summarise(classes[i], sums[i]));
    for (std::size_t i = 0; i < outcomes.size(); ++i) stats.outcomes.push_back({outcomes[i], outcome_counts[i]});
    if (first_us) stats.first = from_us(*first_us);
    if (last_us) stats.last = from_us(*last_us);
    return histogram_from(bins, stats);
}

void add_throughput(Statistics& stats) {
    if (stats.total < 2 || !stats.first || !stats.last) return;
    const std::chrono::duration<double, std::ratio<60>> span = *stats.last - *stats.first;
    if (span.count() <= 0) return;
    stats.objects_per_minute = static_cast<double>(stats.total - 1) / span.count();
}

Status check_statistics(const ObjectFilter& filter, double bin_width_m) {
    if (auto status = validate(filter); !status) return status.error();
    if (!std::isfinite(bin_width_m) || bin_width_m <= 0) {
        return make_error("invalid_filter", "bin_width: must be a positive number");
    }
    return Ok{};
}

}  // namespace

Result<Statistics> statistics(Database& db, const ObjectFilter& filter, double bin_width_m) {
    if (auto status = check_statistics(filter, bin_width_m); !status) return status.error();
    // Cells know no jobs (a job's rows are few and read directly) and have 1 mm bins.
    const auto width_mm = whole_mm(bin_width_m * mm_per_m);
    if (filter.job_id || !width_mm) return statistics_from_rows(db, filter, bin_width_m);
    Statistics stats;
    stats.bin_width_m = bin_width_m;
    if (auto status = cell_statistics(db, filter, *width_mm, stats); !status) return status.error();
    add_throughput(stats);
    return stats;
}

Result<Statistics> statistics_from_rows(Database& db, const ObjectFilter& filter, double bin_width_m) {
    if (auto status = check_statistics(filter, bin_width_m); !status) return status.error();
    Statistics stats;
    stats.bin_width_m = bin_width_m;
    if (auto status = add_counts(db, filter, stats); !status) return status.error();
    if (stats.total > 0) {
        if (auto status = add_histogram(db, filter, stats); !status) return status.error();
    }
    add_throughput(stats);
    return stats;
}

}  // namespace armd::store
