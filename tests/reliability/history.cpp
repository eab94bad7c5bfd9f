#include "history.hpp"

#include <sqlite3.h>

#include <functional>
#include <memory>
#include <stdexcept>

namespace armd::reliability {

namespace {

using Connection = std::unique_ptr<sqlite3, decltype(&sqlite3_close)>;
using Statement = std::unique_ptr<sqlite3_stmt, decltype(&sqlite3_finalize)>;

Connection open_read_only(const std::filesystem::path& db) {
    sqlite3* handle = nullptr;
    const int rc = sqlite3_open_v2(db.c_str(), &handle, SQLITE_OPEN_READONLY, nullptr);
    Connection connection(handle, &sqlite3_close);
    if (rc != SQLITE_OK) throw std::runtime_error("cannot open " + db.string() + ": " + sqlite3_errstr(rc));
    return connection;
}

std::string text(sqlite3_stmt* statement, int column) {
    const auto* value = sqlite3_column_text(statement, column);
    return value ? reinterpret_cast<const char*>(value) : "";
}

void each_row(sqlite3* db, const char* sql, const std::function<void(sqlite3_stmt*)>& row) {
    sqlite3_stmt* raw = nullptr;
    if (sqlite3_prepare_v2(db, sql, -1, &raw, nullptr) != SQLITE_OK)
        throw std::runtime_error(std::string(sql) + ": " + sqlite3_errmsg(db));
    const Statement statement(raw, &sqlite3_finalize);
    int rc = SQLITE_ROW;
    while ((rc = sqlite3_step(raw)) == SQLITE_ROW) row(raw);
    if (rc != SQLITE_DONE) throw std::runtime_error(std::string(sql) + ": " + sqlite3_errmsg(db));
}

std::string integrity(sqlite3* db) {
    std::string result;
    each_row(db, "PRAGMA integrity_check",
             [&](sqlite3_stmt* s) { result += (result.empty() ? "" : "\n") + text(s, 0); });
    return result;
}

std::vector<ObjectRow> objects(sqlite3* db) {
    std::vector<ObjectRow> rows;
    each_row(db, "SELECT id, job_id, time_us, height_mm, class, destination, outcome FROM objects ORDER BY id",
             [&](sqlite3_stmt* s) {
                 rows.push_back({sqlite3_column_int64(s, 0), sqlite3_column_int64(s, 1), sqlite3_column_int64(s, 2),
                                 sqlite3_column_double(s, 3), text(s, 4), text(s, 5), text(s, 6)});
             });
    return rows;
}

std::vector<JobRow> jobs(sqlite3* db) {
    std::vector<JobRow> rows;
    each_row(db,
             "SELECT id, status, short_count, tall_count, flagged_count, dropped_count FROM jobs ORDER BY id",
             [&](sqlite3_stmt* s) {
                 rows.push_back({sqlite3_column_int64(s, 0), text(s, 1), sqlite3_column_int64(s, 2),
                                 sqlite3_column_int64(s, 3), sqlite3_column_int64(s, 4), sqlite3_column_int64(s, 5)});
             });
    return rows;
}

std::optional<CarriedRow> carried(sqlite3* db) {
    std::optional<CarriedRow> row;
    each_row(db, "SELECT phase, height_mm, placed_id FROM carried_object", [&](sqlite3_stmt* s) {
        row = CarriedRow{text(s, 0), sqlite3_column_double(s, 1), std::nullopt};
        if (sqlite3_column_type(s, 2) != SQLITE_NULL) row->placed_id = sqlite3_column_int64(s, 2);
    });
    return row;
}

// The counts a job's rows imply (docs/store.md: a placed object of class unknown counts as flagged).
JobRow expected_counts(const History& history, std::int64_t job) {
    JobRow counts;
    for (const auto& row : history.objects) {
        if (row.job_id != job) continue;
        if (row.outcome == "dropped") ++counts.dropped_count;
        else if (row.outcome == "flagged" || row.height_class == "unknown") ++counts.flagged_count;
        else if (row.height_class == "short") ++counts.short_count;
        else ++counts.tall_count;
    }
    return counts;
}

}  // namespace

History read_history(const std::filesystem::path& db) {
    const Connection connection = open_read_only(db);
    // One read transaction, so the check and the rows see the same snapshot.
    each_row(connection.get(), "BEGIN", [](sqlite3_stmt*) {});
    History history{integrity(connection.get()), objects(connection.get()), jobs(connection.get()),
                    carried(connection.get())};
    each_row(connection.get(), "COMMIT", [](sqlite3_stmt*) {});
    return history;
}

std::string counts_mismatch(const History& history) {
    for (const auto& job : history.jobs) {
        const JobRow rows = expected_counts(history, job.id);
        if (job.short_count != rows.short_count || job.tall_count != rows.tall_count ||
            job.flagged_count != rows.flagged_count || job.dropped_count != rows.dropped_count)
            return "job " + std::to_string(job.id) + " counts short/tall/flagged/dropped " +
                   std::to_string(job.short_count) + "/" + std::to_string(job.tall_count) + "/" +
                   std::to_string(job.flagged_count) + "/" + std::to_string(job.dropped_count) + " but its rows give " +
                   std::to_string(rows.short_count) + "/" + std::to_string(rows.tall_count) + "/" +
                   std::to_string(rows.flagged_count) + "/" + std::to_string(rows.dropped_count);
    }
    return "";
}

}  // namespace armd::reliability
