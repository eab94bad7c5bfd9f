#include "store/statistics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "store/sql_filter.hpp"

namespace armd::store {

namespace {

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
    constexpr std::array classes{HeightClass::short_object, HeightClass::tall_object,
                                 HeightClass::unknown};
    constexpr std::array outcomes{Outcome::placed, Outcome::dropped, Outcome::flagged};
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

void add_throughput(Statistics& stats) {
    if (stats.total < 2 || !stats.first || !stats.last) return;
    const std::chrono::duration<double, std::ratio<60>> span = *stats.last - *stats.first;
    if (span.count() <= 0) return;
    stats.objects_per_minute = static_cast<double>(stats.total - 1) / span.count();
}

}  // namespace

Result<Statistics> statistics(Database& db, const ObjectFilter& filter, double bin_width_m) {
    if (auto status = validate(filter); !status) return status.error();
    if (!std::isfinite(bin_width_m) || bin_width_m <= 0) {
        return make_error("invalid_filter", "bin_width: must be a positive number");
    }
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
