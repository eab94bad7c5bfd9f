// GET /api/objects, /api/objects/stats and /api/objects.csv: the store's history queries, run on
// the history reader's workers (store/history_reader.hpp) so that the io_context, which also runs
// the e-stop, the jog dead-man and the device link, never waits for a query over the history.
#include <boost/asio/async_result.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/this_coro.hpp>
#include <boost/asio/use_awaitable.hpp>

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

namespace net = boost::asio;
using api::Field;
using api::FieldType;

// submit: a new request, refused "busy" when the reader's queue is full; resume: the next step
// of one already admitted.
enum class Admission { submit, resume };

// Runs `query` on a history worker with the worker's connection and resumes the calling
// coroutine on its own executor with the answer, so the answer is written from the io_context
// as before. The awaitable is built here and awaited by the caller on its own line (GCC 12
// mis-destroys temporaries in a full-expression that contains co_await).
template <typename T, typename Query>
net::awaitable<Result<T>> off_thread(store::HistoryReader& reader, Query query, Admission admission) {
    const auto executor = co_await net::this_coro::executor;
    auto initiate = [&reader, &query, executor, admission](auto handler) {
        auto waiting = std::make_shared<decltype(handler)>(std::move(handler));
        auto answer = [executor, waiting](Result<T> result) {
            net::post(executor, [waiting, result = std::move(result)]() mutable { (*waiting)(std::move(result)); });
        };
        store::HistoryReader::Work work = [query = std::move(query), answer](store::Database& db) mutable {
            answer(query(db));
        };
        if (admission == Admission::resume) {
            reader.resume(std::move(work));
        } else if (auto admitted = reader.submit(std::move(work)); !admitted) {
            answer(admitted.error());
        }
    };
    auto answered = net::async_initiate<const net::use_awaitable_t<>, void(Result<T>)>(std::move(initiate),
                                                                                      net::use_awaitable);
    Result<T> result = co_await std::move(answered);
    co_return result;
}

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

const std::vector<api::ErrorSpec> kQueryErrors = {
    {400, {"invalid_request", "invalid_filter"}}, {500, {"db_error"}}, {503, {"busy"}}};

// The history's workers are all taken and its queue is full: the client may ask again shortly.
constexpr std::string_view kRetryAfterSeconds = "1";

api::Response refused(const Error& error) {
    if (error.code == "invalid_request" || error.code == "invalid_filter") return bad_request(error);
    api::Response response = domain_error(error);
    if (error.code == "busy") response.set_header("Retry-After", std::string(kRetryAfterSeconds));
    return response;
}

// The JSON body is built on the worker too: ten thousand rows take a while to serialise.
net::awaitable<api::Response> objects(Domain& d, api::RequestContext& ctx) {
    const auto query = object_query(ctx);
    if (!query) co_return refused(query.error());
    auto read = [query = *query](store::Database& db) -> Result<api::Response> {
        auto page = store::query_objects(db, query);
        if (!page) return page.error();
        json rows = json::array();
        for (const auto& object : page->rows) rows.push_back(object_json(object));
        return api::json_response({{"total", page->total}, {"rows", rows}});
    };
    auto answered = off_thread<api::Response>(*d.history, std::move(read), Admission::submit);
    Result<api::Response> response = co_await std::move(answered);
    if (!response) co_return refused(response.error());
    co_return std::move(response).value();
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

net::awaitable<api::Response> stats(Domain& d, api::RequestContext& ctx) {
    const auto filter = object_filter(ctx);
    if (!filter) co_return refused(filter.error());
    const auto bin = query_number(ctx, "bin_mm");
    if (!bin) co_return refused(bin.error());
    if (bin->value_or(5) <= 0) co_return bad_request(field_error("bin_mm", "must be positive"));
    auto read = [filter = *filter, bin_m = bin->value_or(5) / 1000](store::Database& db) -> Result<json> {
        auto result = store::statistics(db, filter, bin_m);
        if (!result) return result.error();
        return stats_json(*result);
    };
    auto answered = off_thread<json>(*d.history, std::move(read), Admission::submit);
    Result<json> result = co_await std::move(answered);
    if (!result) co_return refused(result.error());
    co_return api::json_response(*result);
}

// Sent chunked as a worker reads it: each chunk is made on a worker while the session waits
// for it, and the next is asked for only once this one is written, so a million rows never sit
// in memory and a slow client slows only its own export.
net::awaitable<api::Response> csv(Domain& d, api::RequestContext& ctx) {
    const auto filter = object_filter(ctx);
    if (!filter) co_return refused(filter.error());
    const auto ordering = object_ordering(ctx);
    if (!ordering) co_return refused(ordering.error());
    store::HistoryReader& reader = *d.history;
    using Rows = std::shared_ptr<store::AdmittedExport>;
    auto open = [&reader, filter = *filter, ordering = *ordering](store::Database&) -> Result<Rows> {
        auto opened = reader.open_export(filter, ordering);
        if (!opened) return opened.error();
        return Rows(std::move(opened).value());
    };
    auto answered = off_thread<Rows>(reader, std::move(open), Admission::submit);
    Result<Rows> rows = co_await std::move(answered);
    if (!rows) co_return refused(rows.error());
    api::Response response;
    response.content_type = "text/csv; charset=utf-8";
    response.set_header("Content-Disposition", "attachment; filename=\"objects.csv\"");
    response.chunks = [&reader, rows = *rows] {
        return off_thread<std::string>(reader, [rows](store::Database&) { return rows->next(); }, Admission::resume);
    };
    co_return response;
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
          api::Handler([&d](api::RequestContext& ctx) { return objects(d, ctx); }));
    r.add("GET", "/api/objects/stats",
          {.summary = "Counts, height histogram, mean and deviation, throughput",
           .access = api::Access::public_read, .response_schema = ref("ObjectStats"),
           .query = plus(filter_params(), {{.name = "bin_mm", .minimum = 0, .exclusive_minimum = true, .unit = "mm",
                                            .description = "5 if absent"}}),
           .errors = kQueryErrors},
          api::Handler([&d](api::RequestContext& ctx) { return stats(d, ctx); }));
    r.add("GET", "/api/objects.csv",
          {.summary = "The filtered history as CSV", .access = api::Access::public_read,
           .response_schema = string(), .content_type = "text/csv", .query = filter_params(),
           .errors = kQueryErrors},
          api::Handler([&d](api::RequestContext& ctx) { return csv(d, ctx); }));
}

}  // namespace armd::routes
