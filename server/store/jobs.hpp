#pragma once
// The jobs table: one row per job, its life from running to a final status, and its counts.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "common/result.hpp"
#include "store/database.hpp"
#include "store/records.hpp"

namespace armd::store {

struct JobPage {
    std::vector<Job> rows;  // newest first
    std::int64_t total = 0;
};

Result<Job> create_job(Database& db, int mode, const std::string& parameters_json,
                       Timestamp started_at);
// Ends a running job; "not_found" for an unknown id, "job_not_running" if it already ended,
// "invalid_status" for JobStatus::running.
Status finish_job(Database& db, std::int64_t job_id, JobStatus status, std::string_view message,
                  Timestamp ended_at);
Result<Job> get_job(Database& db, std::int64_t job_id);
Result<JobPage> list_jobs(Database& db, std::int64_t limit, std::int64_t offset);
// Jobs left running by a previous process become interrupted, ended at their last object (the
// last moment they are known to have been alive). Returns how many.
Result<std::int64_t> mark_running_jobs_interrupted(Database& db);
// Every job's counts added up: the whole history's objects per class and outcome.
Result<JobCounts> history_counts(Database& db);
// Adds one object to its job's counts; the caller's transaction also inserts the object row.
Status count_object(Database& db, std::int64_t job_id, Outcome outcome, HeightClass height_class);

}  // namespace armd::store
