#pragma once
// What a caller may ask of the sorted-objects history: a filter, an order, a page. The same
// filter drives the page query, its total, the statistics and the CSV export.
#include <cstdint>
#include <optional>
#include <string_view>

#include "common/result.hpp"
#include "store/records.hpp"

namespace armd::store {

enum class OrderField { time, height };
enum class Direction { ascending, descending };

struct Ordering {
    OrderField field = OrderField::time;
    Direction direction = Direction::descending;  // newest first
};

// Every field is optional; absent means "any". Ranges: time [from, to), so adjacent windows
// never count an object twice; height [min, max], both ends included.
struct ObjectFilter {
    std::optional<Timestamp> from;
    std::optional<Timestamp> to;
    std::optional<HeightClass> height_class;
    std::optional<int> mode;
    std::optional<std::int64_t> job_id;
    std::optional<double> height_min_m;
    std::optional<double> height_max_m;
    std::optional<Outcome> outcome;
};

inline constexpr std::int64_t max_page_limit = 10'000;

struct ObjectQuery {
    ObjectFilter filter;
    Ordering order;
    std::int64_t limit = 50;  // 0..max_page_limit; 0 asks for the total alone
    std::int64_t offset = 0;
};

// Errors have code "invalid_filter" and a message that starts with the offending field.
Status validate(const ObjectFilter& filter);
Status validate(const ObjectQuery& query);
Status validate_page(std::int64_t limit, std::int64_t offset);

// The API's spellings: field "time" or "height", direction "asc" or "desc".
Result<Ordering> parse_ordering(std::string_view field, std::string_view direction);

}  // namespace armd::store
