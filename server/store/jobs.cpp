#include "store/jobs.hpp"

#include <nlohmann/json.hpp>

#include "store/filter.hpp"
#include "store/sort_modes.hpp"
#include "store/sql_filter.hpp"

namespace armd::store {

namespace {

constexpr std::string_view job_columns =
    "id, mode, parameters, started_at_us, ended_at_us, status, message, "
    "short_count, tall_count, flagged_count, dropped_count";

Job read_job(const Statement& row) {
    Job job;
    job.id = row.column_int64(0);
    job.mode = static_cast<int>(row.column_int64(1));
    job.parameters_json = row.column_text(2);
    job.started_at = from_us(row.column_int64(3));
    if (!row.column_is_null(4)) job.ended_at = from_us(row.column_int64(4));
    // The CHECK constraint admits only known names.
    job.status = parse_job_status(row.column_text(5)).value_or(JobStatus::error);
    job.message = row.column_text(6);
    job.counts = {row.column_int64(7), row.column_int64(8), row.column_int64(9),
                  row.column_int64(10)};
    return job;
}

Error not_found(std::int64_t job_id) {
    return make_error("not_found", "no job with id " + std::to_string(job_id));
}

std::string_view count_column(Outcome outcome, HeightClass height_class) {
    if (outcome == Outcome::dropped) return "dropped_count";
    if (outcome == Outcome::flagged || height_class == HeightClass::unknown) {
        return "flagged_count";
    }
    return height_class == HeightClass::short_object ? "short_count" : "tall_count";
}

}  // namespace

Result<Job> create_job(Database& db, int mode, const std::string& parameters_json,
                       Timestamp started_at) {
    if (!find_sort_mode(mode)) return make_field_error("invalid_job", "mode", "mode: must be " + sort_mode_numbers());
    if (!nlohmann::json::accept(parameters_json)) {
        return make_error("invalid_job", "parameters: not a JSON document");
    }
    auto insert = db.cached(
        "INSERT INTO jobs (mode, parameters, started_at_us, status) VALUES (?, ?, ?, 'running')");
    if (!insert) return insert.error();
    if (auto status = (*insert)->bind_all({std::int64_t{mode}, parameters_json, to_us(started_at)});
        !status) {
        return status.error();
    }
    if (auto status = (*insert)->run(); !status) return status.error();
    return get_job(db, db.last_insert_rowid());
}

Status finish_job(Database& db, std::int64_t job_id, JobStatus status, std::string_view message,
                  Timestamp ended_at) {
    if (status == JobStatus::running) {
        return make_error("invalid_status", "a job cannot finish as running");
    }
    auto update = db.cached(
        "UPDATE jobs SET status = ?, message = ?, ended_at_us = ? "
        "WHERE id = ? AND status = 'running'");
    if (!update) return update.error();
    if (auto bound = (*update)->bind_all({std::string(to_string(status)), std::string(message),
                                          to_us(ended_at), job_id});
        !bound) {
        return bound;
    }
    if (auto ran = (*update)->run(); !ran) return ran;
    if (db.changes() == 1) return Ok{};
    auto job = get_job(db, job_id);
    if (!job) return job.error();
    return make_error("job_not_running", "job " + std::to_string(job_id) + " already ended as " +
                                             std::string(to_string(job->status)));
}

Result<Job> get_job(Database& db, std::int64_t job_id) {
    auto select = db.cached("SELECT " + std::string(job_columns) + " FROM jobs WHERE id = ?");
    if (!select) return select.error();
    if (auto status = (*select)->bind(1, job_id); !status) return status.error();
    auto row = (*select)->step();
    if (!row) return row.error();
    if (!*row) return not_found(job_id);
    return read_job(**select);
}

Result<JobPage> list_jobs(Database& db, std::int64_t limit, std::int64_t offset) {
    if (auto status = validate_page(limit, offset); !status) return status.error();
    JobPage page;
    auto select = db.cached("SELECT " + std::string(job_columns) +
                            " FROM jobs ORDER BY started_at_us DESC, id DESC LIMIT ? OFFSET ?");
    if (!select) return select.error();
    if (auto status = (*select)->bind_all({limit, offset}); !status) return status.error();
    for (;;) {
        auto row = (*select)->step();
        if (!row) return row.error();
        if (!*row) break;
        page.rows.push_back(read_job(**select));
    }
    auto count = db.cached("SELECT count(*) FROM jobs");
    if (!count) return count.error();
    if (auto row = (*count)->step(); !row) return row.error();
    page.total = (*count)->column_int64(0);
    return page;
}

Result<std::int64_t> mark_running_jobs_interrupted(Database& db) {
    auto update = db.cached(
        "UPDATE jobs SET status = 'interrupted', "
        "message = 'armd stopped while the job was running', "
        "ended_at_us = coalesce((SELECT max(time_us) FROM objects WHERE job_id = jobs.id), "
        "started_at_us) "
        "WHERE status = 'running'");
    if (!update) return update.error();
    if (auto status = (*update)->run(); !status) return status.error();
    return db.changes();
}

Status count_object(Database& db, std::int64_t job_id, Outcome outcome, HeightClass height_class) {
    const std::string column(count_column(outcome, height_class));
    auto update =
        db.cached("UPDATE jobs SET " + column + " = " + column + " + 1 WHERE id = ?");
    if (!update) return update.error();
    if (auto status = (*update)->bind(1, job_id); !status) return status;
    return (*update)->run();
}

Result<JobCounts> history_counts(Database& db) {
    auto query = db.cached("SELECT total(short_count), total(tall_count), total(flagged_count), total(dropped_count) FROM jobs");
    if (!query) return query.error();
    auto row = (*query)->step();
    if (!row) return row.error();
    const auto column = [&](int i) { return static_cast<std::int64_t>((*query)->column_double(i)); };
    return JobCounts{column(0), column(1), column(2), column(3)};
}

}  // namespace armd::store
