#pragma once
// The history database as armd left it, read straight from the file with a read-only SQLite
// connection: a read-only connection never checkpoints or removes the WAL, so the next armd
// start finds the file exactly as the kill left it.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace armd::reliability {

struct ObjectRow {
    std::int64_t id = 0;
    std::int64_t job_id = 0;
    std::int64_t time_us = 0;  // Unix time, taken just before the insert
    double height_mm = 0;
    std::string height_class;
    std::string destination;
    std::string outcome;
};

struct JobRow {
    std::int64_t id = 0;
    std::string status;
    std::int64_t short_count = 0;
    std::int64_t tall_count = 0;
    std::int64_t flagged_count = 0;
    std::int64_t dropped_count = 0;
};

// The carry record: the object armd had in its jaws (db/migrations/0002_carried_object.sql).
struct CarriedRow {
    std::string phase;  // picked, carrying, releasing
    double height_mm = 0;
    std::optional<std::int64_t> placed_id;
};

struct History {
    std::string integrity;  // PRAGMA integrity_check's rows, one a line: "ok" when sound
    std::vector<ObjectRow> objects;  // by id, which is the order they were written in
    std::vector<JobRow> jobs;        // by id
    std::optional<CarriedRow> carried;
};

// Throws std::runtime_error when the file cannot be opened or read.
History read_history(const std::filesystem::path& db);

// "" when every job's counts agree with its rows (docs/store.md: one transaction keeps them in
// step), else the first job that disagrees.
std::string counts_mismatch(const History& history);

}  // namespace armd::reliability
