#pragma once
// Summaries over the same filter as the history query.
#include <cstdint>
#include <optional>
#include <vector>

#include "common/result.hpp"
#include "store/database.hpp"
#include "store/filter.hpp"
#include "store/records.hpp"

namespace armd::store {

struct ClassStatistics {
    HeightClass height_class;
    std::int64_t count = 0;
    double mean_height_m = 0;    // 0 when count is 0
    double stddev_height_m = 0;  // sample standard deviation (n - 1); 0 below two objects
};

struct OutcomeCount {
    Outcome outcome;
    std::int64_t count = 0;
};

struct HistogramBin {
    double lower_m = 0;  // the bin is [lower_m, upper_m)
    double upper_m = 0;
    std::int64_t count = 0;
};

inline constexpr std::int64_t max_histogram_bins = 10'000;

struct Statistics {
    std::int64_t total = 0;
    std::vector<ClassStatistics> classes;  // short, tall, unknown: always all three
    std::vector<OutcomeCount> outcomes;    // placed, dropped, flagged: always all three
    double bin_width_m = 0;
    // Bins are multiples of the width (0 is an edge); contiguous from the lowest to the highest
    // non-empty bin, empty ones included, so a chart can draw them as they come.
    std::vector<HistogramBin> histogram;
    std::optional<Timestamp> first;  // the earliest and latest matching object
    std::optional<Timestamp> last;
    // (objects - 1) / (last - first): n objects span n - 1 intervals, so a steady cycle gives
    // exactly its rate. Absent below two objects or over a zero span.
    std::optional<double> objects_per_minute;
};

// "invalid_filter" for a bad filter, a bin width that is not positive, or one so narrow that
// the histogram would need more than max_histogram_bins bins. Answered from the cells
// (store/cells.hpp) without reading the matching rows, in milliseconds over a million objects;
// a filter on a job, or a bin width that is not a whole number of millimetres, reads the rows
// (statistics_from_rows).
Result<Statistics> statistics(Database& db, const ObjectFilter& filter, double bin_width_m);

// The same figures from a scan of the matching rows, which costs in proportion to them.
Result<Statistics> statistics_from_rows(Database& db, const ObjectFilter& filter, double bin_width_m);

}  // namespace armd::store
