#pragma once
// The programs tables (db/migrations/0004_programs.sql): every save of a program a new version,
// and each run with the steps it executed. The steps are kept as the JSON the program's file
// holds; what they mean is the programs library's business, not the store's.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/result.hpp"
#include "store/database.hpp"
#include "store/records.hpp"

namespace armd::store {

struct ProgramVersion {
    std::string name;
    std::int64_t version = 0;
    std::string description;
    std::string steps_json;   // a JSON array
    Timestamp saved_at;
};

struct ProgramRunStep {
    std::int64_t seq = 0;           // in the order the run executed them
    std::string step;               // its address in the program, "3.2"
    std::string pass_json;          // the passes of the repeats around it, a JSON array
    std::string kind;
    Timestamp started_at;
    std::optional<Timestamp> ended_at;
    std::optional<std::string> outcome;  // done, failed, cancelled; none while it runs
    std::string message;
    std::optional<std::int64_t> job_id;  // a sort cycle's job
};

struct ProgramRunRecord {
    std::int64_t id = 0;
    std::string program;
    std::int64_t version = 0;
    bool step_mode = false;
    std::int64_t steps_total = 0;
    Timestamp started_at;
    std::optional<Timestamp> ended_at;
    JobStatus status = JobStatus::running;
    std::string message;
    std::vector<ProgramRunStep> steps;   // filled by get_program_run only
};

struct ProgramRunPage {
    std::vector<ProgramRunRecord> rows;   // newest first
    std::int64_t total = 0;
};

// A new version of the named program (created at version 1). Error "invalid_program" for steps
// that are not a JSON array.
Result<ProgramVersion> save_program(Database& db, std::string_view name, std::string_view description,
                                    const std::string& steps_json, Timestamp saved_at);
// The latest version, or the one asked for. Error "unknown_program" (also for an unknown version).
Result<ProgramVersion> get_program(Database& db, std::string_view name, std::optional<std::int64_t> version = {});
// The latest version of every program, by name.
Result<std::vector<ProgramVersion>> list_programs(Database& db);
// Every version of one program, newest first. Error "unknown_program".
Result<std::vector<ProgramVersion>> program_versions(Database& db, std::string_view name);
// The program and all its versions; its runs keep their records. Error "unknown_program".
Status delete_program(Database& db, std::string_view name);

Result<std::int64_t> create_program_run(Database& db, const ProgramRunRecord& run);
Status finish_program_run(Database& db, std::int64_t run_id, JobStatus status, std::string_view message,
                          Timestamp ended_at);
Status begin_run_step(Database& db, std::int64_t run_id, const ProgramRunStep& step);
Status end_run_step(Database& db, std::int64_t run_id, const ProgramRunStep& step);
// Error "unknown_run".
Result<ProgramRunRecord> get_program_run(Database& db, std::int64_t run_id);
Result<ProgramRunPage> list_program_runs(Database& db, std::int64_t limit, std::int64_t offset);
// Runs left running by a previous process become interrupted; how many.
Result<std::int64_t> mark_running_program_runs_interrupted(Database& db);

}  // namespace armd::store
