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

}  // namespace

Result<CsvExport> CsvExport::open(Database& db, const ObjectFilter& filter, const Ordering& ordering,
                                  std::optional<Database> own) {
    if (auto status = validate(filter); !status) return status.error();
    const SqlWhere where = where_clause(filter);
    auto select = (own ? *own : db).prepare(
        "SELECT id, job_id, time_us, mode, class, outcome, height_mm, distance_mm, confidence, "
        "destination, cycle_time_s, raw_samples FROM objects" +
        where.clause + order_clause(ordering));
    if (!select) return select.error();
    if (auto status = select->bind_all(where.values); !status) return status.error();
    return CsvExport(std::move(own), std::move(select).value());
}

Result<std::string> CsvExport::next(std::size_t chunk_bytes) {
    std::string chunk;
    if (!header_sent_) {
        chunk = header;
        header_sent_ = true;
    }
    while (!done_ && chunk.size() < chunk_bytes) {
        auto row = select_.step();
        if (!row) return row.error();
        done_ = !*row;
        if (!done_) append_record(chunk, select_);
    }
    return chunk;
}

}  // namespace armd::store
