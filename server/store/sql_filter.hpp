#pragma once
// Turns a validated ObjectFilter into SQL over the objects table: a WHERE clause with '?'
// placeholders and the values to bind, in order.
#include <string>
#include <vector>

#include "store/database.hpp"
#include "store/filter.hpp"

namespace armd::store {

inline constexpr double mm_per_m = 1000.0;

inline std::int64_t to_us(Timestamp time) { return time.time_since_epoch().count(); }
inline Timestamp from_us(std::int64_t us) { return Timestamp(std::chrono::microseconds(us)); }

struct SqlWhere {
    std::string clause;  // "" or " WHERE ..."
    std::vector<SqlValue> values;
};

SqlWhere where_clause(const ObjectFilter& filter);
// For a page: the range that is not the order field is written as +column, which keeps
// SQLite from driving the query by that range's index and sorting every match (seconds on a
// million rows) instead of walking the order field's index until the page is full.
SqlWhere where_clause(const ObjectFilter& filter, OrderField order_field);
std::string order_clause(const Ordering& ordering);  // " ORDER BY ..."

}  // namespace armd::store
