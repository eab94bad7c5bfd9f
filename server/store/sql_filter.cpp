#include "store/sql_filter.hpp"

namespace armd::store {

namespace {

void add(SqlWhere& where, std::string_view condition, SqlValue value) {
    where.clause += where.clause.empty() ? " WHERE " : " AND ";
    where.clause += condition;
    where.values.push_back(std::move(value));
}

SqlWhere build(const ObjectFilter& filter, std::string_view time, std::string_view height) {
    SqlWhere where;
    const std::string time_column(time);
    const std::string height_column(height);
    if (filter.from) add(where, time_column + " >= ?", to_us(*filter.from));
    if (filter.to) add(where, time_column + " < ?", to_us(*filter.to));
    if (filter.height_class) {
        add(where, "class = ?", std::string(to_string(*filter.height_class)));
    }
    if (filter.mode) add(where, "mode = ?", std::int64_t{*filter.mode});
    if (filter.job_id) add(where, "job_id = ?", *filter.job_id);
    if (filter.height_min_m) {
        add(where, height_column + " >= ?", *filter.height_min_m * mm_per_m);
    }
    if (filter.height_max_m) {
        add(where, height_column + " <= ?", *filter.height_max_m * mm_per_m);
    }
    if (filter.outcome) add(where, "outcome = ?", std::string(to_string(*filter.outcome)));
    return where;
}

}  // namespace

SqlWhere where_clause(const ObjectFilter& filter) {
    return build(filter, "time_us", "height_mm");
}

SqlWhere where_clause(const ObjectFilter& filter, OrderField order_field) {
    if (order_field == OrderField::time) return build(filter, "time_us", "+height_mm");
    return build(filter, "+time_us", "height_mm");
}

std::string order_clause(const Ordering& ordering) {
    const char* direction = ordering.direction == Direction::ascending ? "ASC" : "DESC";
    const char* column = ordering.field == OrderField::time ? "time_us" : "height_mm";
    // id breaks ties so pages never overlap or skip rows.
    return std::string(" ORDER BY ") + column + " " + direction + ", id " + direction;
}

}  // namespace armd::store
