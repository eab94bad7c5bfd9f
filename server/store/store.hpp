#pragma once
// The history store: jobs and sorted objects in one SQLite file. One Store is one connection
// and the one writer; it is not thread-safe, so keep it on one thread (the io_context).
// Another Store on the same file may read concurrently (WAL).
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "common/result.hpp"
#include "store/carried.hpp"
#include "store/csv_export.hpp"
#include "store/database.hpp"
#include "store/filter.hpp"
#include "store/jobs.hpp"
#include "store/objects.hpp"
#include "store/outbox.hpp"
#include "store/programs.hpp"
#include "store/records.hpp"
#include "store/statistics.hpp"
#include "store/wal_checkpointer.hpp"

namespace armd::store {

class Store {
public:
    // Opens (creating if needed) and migrates the file. Refuses a database from a newer armd
    // ("schema_too_new").
    static Result<Store> open(const std::string& path);

    Result<Job> create_job(int mode, const std::string& parameters_json, Timestamp started_at);
    Status finish_job(std::int64_t job_id, JobStatus status, std::string_view message,
                      Timestamp ended_at);
    Result<Job> get_job(std::int64_t job_id);
    Result<JobPage> list_jobs(std::int64_t limit, std::int64_t offset);
    // Call once at start, before any job begins.
    Result<std::int64_t> mark_running_jobs_interrupted();

    Result<std::int64_t> record_object(const SortedObject& object);
    Status record_objects(std::span<const SortedObject> objects);
    Status set_cycle_time(std::int64_t object_id, double cycle_time_s);
    Result<ObjectPage> query_objects(const ObjectQuery& query);

    // The object in the gripper (store/carried.hpp).
    Status begin_carry(const SortedObject& measured) { return store::begin_carry(db_, measured); }
    Status mark_carrying() { return store::mark_carrying(db_); }
    Result<std::int64_t> record_release(const SortedObject& placed, const std::array<double, 5>& release_joints_rad) {
        return store::record_release(db_, placed, release_joints_rad);
    }
    Result<std::int64_t> end_carry_with(const SortedObject& row) { return store::end_carry_with(db_, row); }
    Status end_carry() { return store::end_carry(db_); }
    Result<std::optional<CarriedObject>> carried_object() { return store::carried_object(db_); }
    Result<Statistics> statistics(const ObjectFilter& filter, double bin_width_m);
    // Read it with next() until it gives "" (store/csv_export.hpp); writes go on meanwhile.
    Result<CsvExport> csv_export(const ObjectFilter& filter, const Ordering& ordering);

    // For the tables kept by their own module (programs.hpp, outbox.hpp), maintenance and checks
    // (integrity_check, EXPLAIN QUERY PLAN).
    Database& database() { return db_; }
    // The background WAL checkpoints so far (none for an in-memory database, which has no WAL).
    CheckpointProgress checkpoints() const { return checkpointer_ ? checkpointer_->progress() : CheckpointProgress{}; }

private:
    Store(Database db, std::unique_ptr<WalCheckpointer> checkpointer, std::string path)
        : db_(std::move(db)), checkpointer_(std::move(checkpointer)), path_(std::move(path)) {}
    Database db_;
    std::unique_ptr<WalCheckpointer> checkpointer_;  // after db_: stops before the store's connection closes
    std::string path_;
};

}  // namespace armd::store
