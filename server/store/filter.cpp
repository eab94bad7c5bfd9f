#include "store/filter.hpp"

#include <cmath>
#include <string>

#include "store/sort_modes.hpp"

namespace armd::store {

namespace {

Error invalid(std::string_view field, std::string_view why) {
    return make_field_error("invalid_filter", std::string(field), std::string(field) + ": " + std::string(why));
}

}  // namespace

Status validate(const ObjectFilter& filter) {
    if (filter.from && filter.to && *filter.from > *filter.to) {
        return invalid("time", "from is after to");
    }
    if (filter.mode && !find_sort_mode(*filter.mode)) return invalid("mode", "must be " + sort_mode_numbers());
    if (filter.job_id && *filter.job_id < 1) return invalid("job", "must be a job id (>= 1)");
    if (filter.height_min_m && !std::isfinite(*filter.height_min_m)) {
        return invalid("height_min", "must be a finite number");
    }
    if (filter.height_max_m && !std::isfinite(*filter.height_max_m)) {
        return invalid("height_max", "must be a finite number");
    }
    if (filter.height_min_m && filter.height_max_m && *filter.height_min_m > *filter.height_max_m) {
        return invalid("height", "min is above max");
    }
    return Ok{};
}

Status validate_page(std::int64_t limit, std::int64_t offset) {
    if (limit < 0 || limit > max_page_limit) {
        return invalid("limit", "must be 0.." + std::to_string(max_page_limit));
    }
    if (offset < 0) return invalid("offset", "must not be negative");
    return Ok{};
}

Status validate(const ObjectQuery& query) {
    if (auto status = validate_page(query.limit, query.offset); !status) return status;
    return validate(query.filter);
}

Result<Ordering> parse_ordering(std::string_view field, std::string_view direction) {
    Ordering ordering;
    if (field == "height") {
        ordering.field = OrderField::height;
    } else if (field != "time") {
        return invalid("order", "must be time or height");
    }
    if (direction == "asc") {
        ordering.direction = Direction::ascending;
    } else if (direction != "desc") {
        return invalid("direction", "must be asc or desc");
    }
    return ordering;
}

}  // namespace armd::store
