// GET /api/objects, /api/objects/stats and /api/objects.csv: the store's history queries.
#include <cmath>
#include <memory>

#include "api/schema.hpp"
#include "routes/body.hpp"
#include "routes/domain_json.hpp"
#include "routes/history_query.hpp"
#include "routes/http_errors.hpp"
#include "routes/route_groups.hpp"

namespace armd::routes {

using nlohmann::json;

namespace {

using api::Field;
using api::FieldType;

std::vector<Field> filter_params() {
    return {{.name = "from", .type = FieldType::string, .description = "ISO 8601 UTC, e.g. 2024-05-01T12:00:00Z"},
            {.name = "to", .type = FieldType::string, .description = "ISO 8601 UTC"},
            {.name = "class", .type = FieldType::string, .one_of = {"short", "tall", "unknown", "short_object", "tall_object", ""}},
            {.name = "mode", .type = FieldType::integer},
            {.name = "job", .type = FieldType::integer, .minimum = 1},
            {.name = "min_height_mm", .unit = "mm"},
            {.name = "max_height_mm", .unit = "mm"},
            {.name = "outcome", .type = FieldType::string, .one_of = {"placed", "dropped", "flagged", ""}},
            {.name = "order", .type = FieldType::string,
             .description = "asc, desc, time, height or <time|height>_<asc|desc>; desc (newest first) if absent"}};
}

std::vector<Field> plus(std::vector<Field> params, std::initializer_list<Field> more) {
    params.insert(params.end(), more);
    return params;
}

const std::vector<api::ErrorSpec> kQueryErrors = {{400, {"invalid_request", "invalid_filter"}}, {500, {"db_error"}}};

api::Response refused(const Error& error) {
    return error.code == "invalid_request" || error.code == "invalid_filter" ? bad_request(error)
                                                                            : domain_error(error);
}

api::Response objects(Domain& d, api::RequestContext& ctx) {
    const auto query = object_query(ctx);
    if (!query) return refused(query.error());
    auto page = d.store->query_objects(*query);
    if (!page) return refused(page.error());
    json rows = json::array();
    for (const auto& object : page->rows) rows.push_back(object_json(object));
    return api::json_response({{"total", page->total}, {"rows", rows}});
}

// The store summarises per class; the page shows all classes together as well, so the overall
// mean and the pooled sample deviation are put together from the per-class figures.
void overall(const store::Statistics& stats, json& out) {
    std::int64_t n = 0;
    double sum = 0;
    for (const auto& c : stats.classes) {
        n += c.count;
        sum += c.mean_height_m * static_cast<double>(c.count);
    }
    out["mean_mm"] = nullptr;
    out["stddev_mm"] = nullptr;
    if (n == 0) return;
    const double mean = sum / static_cast<double>(n);
    double squares = 0;
    for (const auto& c : stats.classes) {
        if (c.count == 0) continue;
        squares += static_cast<double>(c.count - 1) * c.stddev_height_m * c.stddev_height_m +
                   static_cast<double>(c.count) * (c.mean_height_m - mean) * (c.mean_height_m - mean);
    }
    out["mean_mm"] = mean * 1000;
    out["stddev_mm"] = n > 1 ? json(std::sqrt(squares / static_cast<double>(n - 1)) * 1000) : json(0.0);
}

json stats_json(const store::Statistics& stats) {
    json counts = {{"total", stats.total}};
    json classes = json::array();
    for (const auto& c : stats.classes) {
        counts[std::string(store::to_string(c.height_class))] = c.count;
        classes.push_back({{"class", store::to_string(c.height_class)},
                           {"count", c.count},
                           {"mean_mm", c.mean_height_m * 1000},
                           {"stddev_mm", c.stddev_height_m * 1000}});
    }
    for (const auto& o : stats.outcomes) counts[std::string(store::to_string(o.outcome))] = o.count;
    json histogram = json::array();
    for (const auto& bin : stats.histogram)
        histogram.push_back({{"from_mm", bin.lower_m * 1000}, {"to_mm", bin.upper_m * 1000}, {"count", bin.count}});
    json out = {{"counts", counts},
                {"classes", classes},
                {"histogram", histogram},
                {"bin_mm", stats.bin_width_m * 1000},
                {"throughput_per_min", stats.objects_per_minute ? json(*stats.objects_per_minute) : json(nullptr)}};
    overall(stats, out);
    return out;
}

api::Response stats(Domain& d, api::RequestContext& ctx) {
    const auto filter = object_filter(ctx);
    if (!filter) return refused(filter.error());
    const auto bin = query_number(ctx, "bin_mm");
    if (!bin) return refused(bin.error());
    if (bin->value_or(5) <= 0) return bad_request(field_error("bin_mm", "must be positive"));
    auto result = d.store->statistics(*filter, bin->value_or(5) / 1000);
    if (!result) return refused(result.error());
    return api::json_response(stats_json(*result));
}

// Sent chunked as the store reads it: a million rows never sit in memory, and other requests
// are answered between the chunks.
api::Response csv(Domain& d, api::RequestContext& ctx) {
    const auto filter = object_filter(ctx);
    if (!filter) return refused(filter.error());
    const auto ordering = object_ordering(ctx);
    if (!ordering) return refused(ordering.error());
    auto opened = d.store->csv_export(*filter, *ordering);
    if (!opened) return refused(opened.error());
    api::Response response;
    response.content_type = "text/csv; charset=utf-8";
    response.set_header("Content-Disposition", "attachment; filename=\"objects.csv\"");
    response.chunks = [rows = std::make_shared<store::CsvExport>(std::move(opened).value())] { return rows->next(); };
    return response;
}

}  // namespace

void add_history_routes(api::Server& server, Domain& d) {
    using namespace api::schema;
    auto& r = server.router();
    const Field limit{.name = "limit", .type = FieldType::integer, .minimum = 0, .description = "50 if absent"};
    const Field offset{.name = "offset", .type = FieldType::integer, .minimum = 0};
    r.add("GET", "/api/objects",
          {.summary = "Sorted objects with the store's filters, paged, with the total",
           .access = api::Access::public_read, .response_schema = ref("ObjectPage"),
           .query = plus(filter_params(), {limit, offset}), .errors = kQueryErrors},
          api::SyncHandler([&d](api::RequestContext& ctx) { return objects(d, ctx); }));
    r.add("GET", "/api/objects/stats",
          {.summary = "Counts, height histogram, mean and deviation, throughput",
           .access = api::Access::public_read, .response_schema = ref("ObjectStats"),
           .query = plus(filter_params(), {{.name = "bin_mm", .minimum = 0, .exclusive_minimum = true, .unit = "mm",
                                            .description = "5 if absent"}}),
           .errors = kQueryErrors},
          api::SyncHandler([&d](api::RequestContext& ctx) { return stats(d, ctx); }));
    r.add("GET", "/api/objects.csv",
          {.summary = "The filtered history as CSV", .access = api::Access::public_read,
           .response_schema = string(), .content_type = "text/csv", .query = filter_params(),
           .errors = {{400, {"invalid_request", "invalid_filter"}}, {500, {"db_error"}}}},
          api::SyncHandler([&d](api::RequestContext& ctx) { return csv(d, ctx); }));
}

}  // namespace armd::routes
