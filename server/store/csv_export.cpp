#include "store/csv_export.hpp"

#include <cstdio>
#include <ctime>
#include <string>

#include "store/csv.hpp"
#include "store/sql_filter.hpp"

namespace armd::store {

namespace {

constexpr std::string_view header =
    "id,job_id,time_utc,mode,class,outcome,height_mm,distance_mm,confidence,destination,"
    "cycle_time_s,raw_samples\r\n";

std::string iso8601(std::int64_t time_us) {
    std::int64_t seconds = time_us / 1'000'000;
    std::int64_t micros = time_us % 1'000'000;
    if (micros < 0) {
        micros += 1'000'000;
        seconds -= 1;
    }
    const auto time = static_cast<std::time_t>(seconds);
    std::tm utc{};
    gmtime_r(&time, &utc);
    char text[96];  // room for any int the compiler can imagine in each field
    std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%06lldZ", utc.tm_year + 1900,
                  utc.tm_mon + 1, utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec,
                  static_cast<long long>(micros));
    return text;
}

// Three decimals: µm for lengths, ms for durations; finer digits are sensor noise.
std::string fixed3(double value) {
    char text[48];
    std::snprintf(text, sizeof text, "%.3f", value);
    return text;
}

void append_record(std::string& out, const Statement& row) {
    const std::string fields[] = {
        std::to_string(row.column_int64(0)), std::to_string(row.column_int64(1)),
        iso8601(row.column_int64(2)),        std::to_string(row.column_int64(3)),
        row.column_text(4),                  row.column_text(5),
        fixed3(row.column_double(6)),        fixed3(row.column_double(7)),
        fixed3(row.column_double(8)),        row.column_text(9),
        fixed3(row.column_double(10)),       row.column_text(11)};
    bool first = true;
    for (const auto& field : fields) {
        if (!first) out += ',';
        first = false;
        append_csv_field(out, field);
    }
    out += "\r\n";
}

Status send(const CsvSink& sink, std::string& chunk) {
    const bool more = sink(chunk);
    chunk.clear();
    if (!more) return make_error("export_cancelled", "the CSV receiver stopped the export");
    return Ok{};
}

}  // namespace

Status export_csv(Database& db, const ObjectFilter& filter, const Ordering& ordering,
                  const CsvSink& sink, std::size_t chunk_bytes) {
    if (auto status = validate(filter); !status) return status;
    const SqlWhere where = where_clause(filter);
    auto select = db.prepare(
        "SELECT id, job_id, time_us, mode, class, outcome, height_mm, distance_mm, confidence, "
        "destination, cycle_time_s, raw_samples FROM objects" +
        where.clause + order_clause(ordering));
    if (!select) return select.error();
    if (auto status = select->bind_all(where.values); !status) return status;
    std::string chunk(header);
    for (;;) {
        auto row = select->step();
        if (!row) return row.error();
        if (!*row) break;
        append_record(chunk, *select);
        if (chunk.size() >= chunk_bytes) {
            if (auto status = send(sink, chunk); !status) return status;
        }
    }
    return chunk.empty() ? Status(Ok{}) : send(sink, chunk);
}

}  // namespace armd::store
