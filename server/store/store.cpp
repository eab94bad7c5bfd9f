#include "store/store.hpp"

#include "store/history_reader.hpp"
#include "store/migrations.hpp"

namespace armd::store {

namespace {

// WAL lets the API read while a job writes. synchronous=NORMAL in WAL mode still never
// corrupts the file; a power cut can lose only the last transactions since a checkpoint,
// i.e. the last objects sorted, while commits skip an fsync each and stay well under the 2 ms
// an insert may take during sorting. The busy timeout covers a reader's brief checkpoint lock.
// The 64 MiB page cache (default 2 MiB) holds the hot parts of the indexes of a million objects;
// with less, inserts and wide queries go to the disk for every index page. Checkpoints run on
// the WalCheckpointer's thread, never inside a commit.
constexpr std::string_view connection_settings =
    "PRAGMA journal_mode = WAL;"
    "PRAGMA synchronous = NORMAL;"
    "PRAGMA foreign_keys = ON;"
    "PRAGMA busy_timeout = 5000;"
    "PRAGMA cache_size = -65536;";

constexpr auto checkpoint_period = std::chrono::milliseconds(500);

Result<bool> in_wal_mode(Database& db) {
    auto statement = db.prepare("PRAGMA journal_mode");
    if (!statement) return statement.error();
    auto row = statement->step();
    if (!row) return row.error();
    return *row && statement->column_text(0) == "wal";
}

}  // namespace

Result<Store> Store::open(const std::string& path) {
    auto db = Database::open(path);
    if (!db) return db.error();
    if (auto status = db->exec(connection_settings); !status) return status.error();
    if (auto status = migrate(*db, bundled_migrations()); !status) return status.error();
    auto wal = in_wal_mode(*db);
    if (!wal) return wal.error();
    if (!*wal) return Store(std::move(db).value(), nullptr, path);
    auto checkpointer = WalCheckpointer::start(path, checkpoint_period);
    if (!checkpointer) return checkpointer.error();
    if (auto status = db->exec("PRAGMA wal_autocheckpoint = 0;"); !status) return status.error();
    return Store(std::move(db).value(), std::move(checkpointer).value(), path);
}

Result<Job> Store::create_job(int mode, const std::string& parameters_json,
                              Timestamp started_at) {
    return store::create_job(db_, mode, parameters_json, started_at);
}

Status Store::finish_job(std::int64_t job_id, JobStatus status, std::string_view message,
                         Timestamp ended_at) {
    return store::finish_job(db_, job_id, status, message, ended_at);
}

Result<Job> Store::get_job(std::int64_t job_id) { return store::get_job(db_, job_id); }

Result<JobPage> Store::list_jobs(std::int64_t limit, std::int64_t offset) {
    return store::list_jobs(db_, limit, offset);
}

Result<std::int64_t> Store::mark_running_jobs_interrupted() {
    return store::mark_running_jobs_interrupted(db_);
}

Result<std::int64_t> Store::record_object(const SortedObject& object) {
    return store::record_object(db_, object);
}

Status Store::set_cycle_time(std::int64_t object_id, double cycle_time_s) {
    return store::set_cycle_time(db_, object_id, cycle_time_s);
}

Status Store::record_objects(std::span<const SortedObject> objects) {
    return store::record_objects(db_, objects);
}

Result<ObjectPage> Store::query_objects(const ObjectQuery& query) {
    return store::query_objects(db_, query);
}

Result<Statistics> Store::statistics(const ObjectFilter& filter, double bin_width_m) {
    return store::statistics(db_, filter, bin_width_m);
}

// A file database is exported on a connection of its own: its read snapshot is the export's for
// as long as the export lasts, while this connection's writes commit as usual beside it (on the
// writer's connection an open statement would hold their implicit transactions open), and
// SQLite's default 2 MB page cache bounds what the scan keeps, not the writer's 64 MiB.
Result<CsvExport> Store::csv_export(const ObjectFilter& filter, const Ordering& ordering) {
    if (!checkpointer_) return CsvExport::open(db_, filter, ordering);
    auto reader = open_reader(path_);
    if (!reader) return reader.error();
    return CsvExport::open(db_, filter, ordering, std::move(reader).value());
}

}  // namespace armd::store
