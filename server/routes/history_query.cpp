#include "routes/history_query.hpp"

#include "routes/body.hpp"
#include "common/time_text.hpp"

namespace armd::routes {

namespace {

Result<std::optional<store::Timestamp>> time_param(const api::RequestContext& ctx, std::string_view name) {
    const auto text = query_value(ctx, name);
    if (!text) return std::optional<store::Timestamp>{};
    const auto t = parse_iso(*text);
    if (!t) return field_error(name, "must be an ISO 8601 UTC time such as 2024-05-01T12:00:00Z");
    return std::optional<store::Timestamp>{*t};
}

template <typename T>
Result<std::optional<T>> enum_param(const api::RequestContext& ctx, std::string_view name,
                                    std::optional<T> (*parse)(std::string_view), std::string_view allowed) {
    const auto text = query_value(ctx, name);
    if (!text) return std::optional<T>{};
    const auto value = parse(*text);
    if (!value) return field_error(name, "must be one of " + std::string(allowed));
    return std::optional<T>{*value};
}

// `class` also takes the store's own spelling of the record ("short_object").
std::optional<store::HeightClass> parse_class(std::string_view text) {
    if (text == "short_object") return store::HeightClass::short_object;
    if (text == "tall_object") return store::HeightClass::tall_object;
    return store::parse_height_class(text);
}

// The store names what it refuses by its own fields; the client sent query parameters.
std::string_view query_name(std::string_view store_field) {
    if (store_field == "time") return "from";
    if (store_field == "height_min" || store_field == "height") return "min_height_mm";
    if (store_field == "height_max") return "max_height_mm";
    return store_field;
}

}  // namespace

Result<store::ObjectFilter> object_filter(const api::RequestContext& ctx) {
    store::ObjectFilter filter;
    auto from = time_param(ctx, "from");
    if (!from) return from.error();
    auto to = time_param(ctx, "to");
    if (!to) return to.error();
    auto height_class = enum_param<store::HeightClass>(ctx, "class", parse_class, "short, tall, unknown");
    if (!height_class) return height_class.error();
    auto outcome = enum_param<store::Outcome>(ctx, "outcome", store::parse_outcome, "placed, dropped, flagged");
    if (!outcome) return outcome.error();
    auto mode = query_integer(ctx, "mode");
    if (!mode) return mode.error();
    auto job = query_integer(ctx, "job");
    if (!job) return job.error();
    auto min_height = query_number(ctx, "min_height_mm");
    if (!min_height) return min_height.error();
    auto max_height = query_number(ctx, "max_height_mm");
    if (!max_height) return max_height.error();
    filter.from = *from;
    filter.to = *to;
    filter.height_class = *height_class;
    filter.outcome = *outcome;
    if (*mode) filter.mode = static_cast<int>(**mode);
    filter.job_id = *job;
    if (*min_height) filter.height_min_m = **min_height / 1000;
    if (*max_height) filter.height_max_m = **max_height / 1000;
    if (auto valid = store::validate(filter); !valid) return make_field_error("invalid_request", std::string(query_name(valid.error().field)), valid.error().message);
    return filter;
}

Result<store::Ordering> object_ordering(const api::RequestContext& ctx) {
    const std::string text(query_value(ctx, "order").value_or("desc"));
    std::string field = "time";
    std::string direction = "desc";
    const auto cut = text.find('_');
    if (text == "asc" || text == "desc") {
        direction = text;
    } else if (cut == std::string::npos) {
        field = text;
    } else {
        field = text.substr(0, cut);
        direction = text.substr(cut + 1);
    }
    auto ordering = store::parse_ordering(field, direction);
    if (!ordering) return field_error("order", "must be asc, desc, time, height or <time|height>_<asc|desc>");
    return ordering;
}

Result<store::ObjectQuery> object_query(const api::RequestContext& ctx) {
    store::ObjectQuery query;
    auto filter = object_filter(ctx);
    if (!filter) return filter.error();
    auto ordering = object_ordering(ctx);
    if (!ordering) return ordering.error();
    auto limit = query_integer(ctx, "limit");
    if (!limit) return limit.error();
    auto offset = query_integer(ctx, "offset");
    if (!offset) return offset.error();
    query.filter = *filter;
    query.order = *ordering;
    query.limit = limit->value_or(50);
    query.offset = offset->value_or(0);
    if (auto page = store::validate_page(query.limit, query.offset); !page)
        return make_field_error("invalid_request", page.error().field, page.error().message);
    return query;
}

}  // namespace armd::routes
