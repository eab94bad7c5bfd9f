#include "store/programs.hpp"

#include <nlohmann/json.hpp>

#include "store/filter.hpp"
#include "store/sql_filter.hpp"

namespace armd::store {

namespace {

using Rows = std::vector<SqlValue>;

Error unknown_program(std::string_view name) {
    return make_error("unknown_program", "no program named '" + std::string(name) + "'");
}

Status run(Database& db, const std::string& sql, const Rows& values) {
    auto statement = db.cached(sql);
    if (!statement) return statement.error();
    if (auto bound = (*statement)->bind_all(values); !bound) return bound;
    return (*statement)->run();
}

// Every row of a query, each read by `read`.
template <typename Row, typename Read>
Result<std::vector<Row>> rows(Database& db, const std::string& sql, const Rows& values, Read read) {
    auto statement = db.cached(sql);
    if (!statement) return statement.error();
    if (auto bound = (*statement)->bind_all(values); !bound) return bound.error();
    std::vector<Row> out;
    for (;;) {
        auto row = (*statement)->step();
        if (!row) return row.error();
        if (!*row) return out;
        out.push_back(read(**statement));
    }
}

constexpr std::string_view kVersionColumns =
    "p.name, v.version, v.description, v.steps, v.saved_at_us FROM programs p "
    "JOIN program_versions v ON v.program_id = p.id ";

ProgramVersion read_version(const Statement& row) {
    return {row.column_text(0), row.column_int64(1), row.column_text(2), row.column_text(3),
            from_us(row.column_int64(4))};
}

std::optional<Timestamp> optional_time(const Statement& row, int column) {
    if (row.column_is_null(column)) return std::nullopt;
    return from_us(row.column_int64(column));
}

constexpr std::string_view kRunColumns =
    "id, program, version, step_mode, steps_total, started_at_us, ended_at_us, status, message FROM program_runs ";

ProgramRunRecord read_run(const Statement& row) {
    ProgramRunRecord run;
    run.id = row.column_int64(0);
    run.program = row.column_text(1);
    run.version = row.column_int64(2);
    run.step_mode = row.column_int64(3) != 0;
    run.steps_total = row.column_int64(4);
    run.started_at = from_us(row.column_int64(5));
    run.ended_at = optional_time(row, 6);
    // The CHECK constraint admits only known names.
    run.status = parse_job_status(row.column_text(7)).value_or(JobStatus::error);
    run.message = row.column_text(8);
    return run;
}

ProgramRunStep read_step(const Statement& row) {
    ProgramRunStep step;
    step.seq = row.column_int64(0);
    step.step = row.column_text(1);
    step.pass_json = row.column_text(2);
    step.kind = row.column_text(3);
    step.started_at = from_us(row.column_int64(4));
    step.ended_at = optional_time(row, 5);
    if (!row.column_is_null(6)) step.outcome = row.column_text(6);
    step.message = row.column_text(7);
    if (!row.column_is_null(8)) step.job_id = row.column_int64(8);
    return step;
}

Result<std::int64_t> program_id(Database& db, std::string_view name) {
    auto found = rows<std::int64_t>(db, "SELECT id FROM programs WHERE name = ?", {std::string(name)},
                                    [](const Statement& row) { return row.column_int64(0); });
    if (!found) return found.error();
    if (found->empty()) return unknown_program(name);
    return found->front();
}

}  // namespace

Result<ProgramVersion> save_program(Database& db, std::string_view name, std::string_view description,
                                    const std::string& steps_json, Timestamp saved_at) {
    const auto steps = nlohmann::json::parse(steps_json, nullptr, false);
    if (steps.is_discarded() || !steps.is_array()) return make_error("invalid_program", "steps: not a JSON array");
    auto transaction = Transaction::begin(db);
    if (!transaction) return transaction.error();
    if (auto made = run(db, "INSERT INTO programs (name) VALUES (?) ON CONFLICT (name) DO NOTHING", {std::string(name)});
        !made) {
        return made.error();
    }
    auto id = program_id(db, name);
    if (!id) return id.error();
    if (auto saved = run(db,
                         "INSERT INTO program_versions (program_id, version, description, steps, saved_at_us) "
                         "SELECT ?1, coalesce(max(version), 0) + 1, ?2, ?3, ?4 FROM program_versions WHERE program_id = ?1",
                         {*id, std::string(description), steps_json, to_us(saved_at)});
        !saved) {
        return saved.error();
    }
    if (auto committed = transaction->commit(); !committed) return committed.error();
    return get_program(db, name);
}

Result<ProgramVersion> get_program(Database& db, std::string_view name, std::optional<std::int64_t> version) {
    auto found = version ? rows<ProgramVersion>(db, "SELECT " + std::string(kVersionColumns) +
                                                        "WHERE p.name = ? AND v.version = ?",
                                                {std::string(name), *version}, read_version)
                         : rows<ProgramVersion>(db, "SELECT " + std::string(kVersionColumns) +
                                                        "WHERE p.name = ? ORDER BY v.version DESC LIMIT 1",
                                                {std::string(name)}, read_version);
    if (!found) return found.error();
    if (found->empty()) {
        if (!version) return unknown_program(name);
        return make_error("unknown_program",
                          "program '" + std::string(name) + "' has no version " + std::to_string(*version));
    }
    return found->front();
}

Result<std::vector<ProgramVersion>> list_programs(Database& db) {
    return rows<ProgramVersion>(db,
                                "SELECT " + std::string(kVersionColumns) +
                                    "WHERE v.version = (SELECT max(version) FROM program_versions "
                                    "WHERE program_id = p.id) ORDER BY p.name",
                                {}, read_version);
}

Result<std::vector<ProgramVersion>> program_versions(Database& db, std::string_view name) {
    auto found = rows<ProgramVersion>(db, "SELECT " + std::string(kVersionColumns) +
                                              "WHERE p.name = ? ORDER BY v.version DESC",
                                      {std::string(name)}, read_version);
    if (found && found->empty()) return unknown_program(name);
    return found;
}

Status delete_program(Database& db, std::string_view name) {
    if (auto gone = run(db, "DELETE FROM programs WHERE name = ?", {std::string(name)}); !gone) return gone;
    if (db.changes() == 0) return unknown_program(name);
    return Ok{};
}

Result<std::int64_t> create_program_run(Database& db, const ProgramRunRecord& r) {
    if (auto made = run(db,
                        "INSERT INTO program_runs (program, version, step_mode, steps_total, started_at_us, status) "
                        "VALUES (?, ?, ?, ?, ?, 'running')",
                        {r.program, r.version, std::int64_t{r.step_mode ? 1 : 0}, r.steps_total, to_us(r.started_at)});
        !made) {
        return made.error();
    }
    return db.last_insert_rowid();
}

Status finish_program_run(Database& db, std::int64_t run_id, JobStatus status, std::string_view message,
                          Timestamp ended_at) {
    if (status == JobStatus::running) return make_error("invalid_status", "a run cannot finish as running");
    return run(db, "UPDATE program_runs SET status = ?, message = ?, ended_at_us = ? WHERE id = ? AND status = 'running'",
               {std::string(to_string(status)), std::string(message), to_us(ended_at), run_id});
}

Status begin_run_step(Database& db, std::int64_t run_id, const ProgramRunStep& s) {
    return run(db,
               "INSERT INTO program_run_steps (run_id, seq, step, pass, kind, started_at_us) VALUES (?, ?, ?, ?, ?, ?)",
               {run_id, s.seq, s.step, s.pass_json, s.kind, to_us(s.started_at)});
}

Status end_run_step(Database& db, std::int64_t run_id, const ProgramRunStep& s) {
    const SqlValue job = s.job_id ? SqlValue{*s.job_id} : SqlValue{std::string{}};
    return run(db,
               "UPDATE program_run_steps SET ended_at_us = ?, outcome = ?, message = ?, job_id = nullif(?, '') "
               "WHERE run_id = ? AND seq = ?",
               {to_us(s.ended_at.value_or(timestamp_now())), s.outcome.value_or("done"), s.message, job, run_id, s.seq});
}

Result<ProgramRunRecord> get_program_run(Database& db, std::int64_t run_id) {
    auto found = rows<ProgramRunRecord>(db, "SELECT " + std::string(kRunColumns) + "WHERE id = ?", {run_id}, read_run);
    if (!found) return found.error();
    if (found->empty()) return make_error("unknown_run", "no program run with id " + std::to_string(run_id));
    auto steps = rows<ProgramRunStep>(db,
                                      "SELECT seq, step, pass, kind, started_at_us, ended_at_us, outcome, message, job_id "
                                      "FROM program_run_steps WHERE run_id = ? ORDER BY seq",
                                      {run_id}, read_step);
    if (!steps) return steps.error();
    found->front().steps = std::move(*steps);
    return found->front();
}

Result<ProgramRunPage> list_program_runs(Database& db, std::int64_t limit, std::int64_t offset) {
    if (auto valid = validate_page(limit, offset); !valid) return valid.error();
    auto page = rows<ProgramRunRecord>(
        db, "SELECT " + std::string(kRunColumns) + "ORDER BY started_at_us DESC, id DESC LIMIT ? OFFSET ?",
        {limit, offset}, read_run);
    if (!page) return page.error();
    auto total = rows<std::int64_t>(db, "SELECT count(*) FROM program_runs", {},
                                    [](const Statement& row) { return row.column_int64(0); });
    if (!total) return total.error();
    return ProgramRunPage{std::move(*page), total->front()};
}

Result<std::int64_t> mark_running_program_runs_interrupted(Database& db) {
    if (auto marked = run(db,
                          "UPDATE program_runs SET status = 'interrupted', "
                          "message = 'armd stopped while the program was running', "
                          "ended_at_us = coalesce((SELECT max(started_at_us) FROM program_run_steps "
                          "WHERE run_id = program_runs.id), started_at_us) WHERE status = 'running'",
                          {});
        !marked) {
        return marked.error();
    }
    return db.changes();
}

}  // namespace armd::store
