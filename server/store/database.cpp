#include "store/database.hpp"

#include <fcntl.h>
#include <sqlite3.h>
#include <sys/stat.h>
#include <unistd.h>

namespace armd::store {

namespace {

Error sqlite_error(sqlite3* db, std::string_view context) {
    return make_error("db_error", std::string(context) + ": " + sqlite3_errmsg(db));
}

// The history says what the cell sorted and when: its owner's business. SQLite would create the
// file 0644 (less the umask) and gives its -wal and -shm files the database's own mode, so the
// file is made 0600 before SQLite opens it; one left readable to others by an older armd, and
// its companions, are narrowed to the owner. A file this process cannot open is left for SQLite
// to report.
void owner_only(const std::string& path) {
    if (path.empty() || path == ":memory:" || path.starts_with("file:")) return;
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
    if (fd < 0) return;
    struct stat st {};
    if (::fstat(fd, &st) == 0 && (st.st_mode & 077) != 0) ::fchmod(fd, st.st_mode & 0700);
    ::close(fd);
    for (const char* suffix : {"-wal", "-shm"}) {
        const std::string companion = path + suffix;
        if (::stat(companion.c_str(), &st) == 0 && (st.st_mode & 077) != 0) ::chmod(companion.c_str(), st.st_mode & 0700);
    }
}

}  // namespace

void Statement::Finalizer::operator()(sqlite3_stmt* stmt) const { sqlite3_finalize(stmt); }

Statement::Statement(sqlite3_stmt* stmt) : stmt_(stmt) {}

Status Statement::check(int rc) const {
    if (rc == SQLITE_OK) return Ok{};
    return sqlite_error(sqlite3_db_handle(stmt_.get()), "bind");
}

Status Statement::bind(int index, const SqlValue& value) {
    sqlite3_stmt* stmt = stmt_.get();
    if (const auto* i = std::get_if<std::int64_t>(&value)) {
        return check(sqlite3_bind_int64(stmt, index, *i));
    }
    if (const auto* d = std::get_if<double>(&value)) {
        return check(sqlite3_bind_double(stmt, index, *d));
    }
    const auto& text = std::get<std::string>(value);
    return check(sqlite3_bind_text(stmt, index, text.data(), static_cast<int>(text.size()),
                                   SQLITE_TRANSIENT));
}

Status Statement::bind_all(const std::vector<SqlValue>& values) {
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (auto status = bind(static_cast<int>(i) + 1, values[i]); !status) return status;
    }
    return Ok{};
}

Result<bool> Statement::step() {
    const int rc = sqlite3_step(stmt_.get());
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    return sqlite_error(sqlite3_db_handle(stmt_.get()), "step");
}

Status Statement::run() {
    auto stepped = step();
    reset();
    if (!stepped) return stepped.error();
    return Ok{};
}

void Statement::reset() {
    sqlite3_reset(stmt_.get());
    sqlite3_clear_bindings(stmt_.get());
}

std::int64_t Statement::column_int64(int column) const {
    return sqlite3_column_int64(stmt_.get(), column);
}

double Statement::column_double(int column) const {
    return sqlite3_column_double(stmt_.get(), column);
}

std::string Statement::column_text(int column) const {
    const auto* text = sqlite3_column_text(stmt_.get(), column);
    if (text == nullptr) return {};
    return std::string(reinterpret_cast<const char*>(text),
                       static_cast<std::size_t>(sqlite3_column_bytes(stmt_.get(), column)));
}

bool Statement::column_is_null(int column) const {
    return sqlite3_column_type(stmt_.get(), column) == SQLITE_NULL;
}

void Database::Closer::operator()(sqlite3* db) const { sqlite3_close_v2(db); }

Database::Database(sqlite3* db) : db_(db) {}

Result<Database> Database::open(const std::string& path) {
    owner_only(path);
    sqlite3* raw = nullptr;
    const int rc = sqlite3_open_v2(path.c_str(), &raw,
                                   SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
    Database db(raw);
    if (rc != SQLITE_OK) {
        if (raw == nullptr) return make_error("db_error", "open " + path + ": out of memory");
        return sqlite_error(raw, "open " + path);
    }
    sqlite3_extended_result_codes(raw, 1);
    return db;
}

Status Database::exec(std::string_view sql) {
    const std::string text(sql);
    if (sqlite3_exec(db_.get(), text.c_str(), nullptr, nullptr, nullptr) != SQLITE_OK) {
        return sqlite_error(db_.get(), "exec");
    }
    return Ok{};
}

Result<Statement> Database::prepare(std::string_view sql) {
    sqlite3_stmt* stmt = nullptr;
    if (sqlite3_prepare_v3(db_.get(), sql.data(), static_cast<int>(sql.size()),
                           SQLITE_PREPARE_PERSISTENT, &stmt, nullptr) != SQLITE_OK) {
        return sqlite_error(db_.get(), "prepare");
    }
    return Statement(stmt);
}

Result<CachedStatement> Database::cached(const std::string& sql) {
    if (auto found = cache_.find(sql); found != cache_.end()) return CachedStatement(found->second);
    auto prepared = prepare(sql);
    if (!prepared) return prepared.error();
    return CachedStatement(cache_.emplace(sql, std::move(prepared).value()).first->second);
}

std::int64_t Database::last_insert_rowid() const { return sqlite3_last_insert_rowid(db_.get()); }

std::int64_t Database::changes() const { return sqlite3_changes64(db_.get()); }

Result<Transaction> Transaction::begin(Database& db) {
    if (auto status = db.exec("BEGIN IMMEDIATE"); !status) return status.error();
    return Transaction(db);
}

Transaction::Transaction(Transaction&& other) noexcept : db_(other.db_) { other.db_ = nullptr; }

Transaction::~Transaction() {
    if (db_ != nullptr) (void)db_->exec("ROLLBACK");
}

Status Transaction::commit() {
    auto status = db_->exec("COMMIT");
    if (status) db_ = nullptr;
    return status;
}

}  // namespace armd::store
