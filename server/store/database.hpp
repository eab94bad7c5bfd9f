#pragma once
// A thin RAII layer over the SQLite C API: one connection, prepared statements, transactions.
// Failures come back as armd::Error with code "db_error" and SQLite's own message.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "common/result.hpp"

struct sqlite3;
struct sqlite3_stmt;

namespace armd::store {

// A value bound to a '?' placeholder.
using SqlValue = std::variant<std::int64_t, double, std::string>;

class Statement {
public:
    explicit Statement(sqlite3_stmt* stmt);

    Status bind(int index, const SqlValue& value);  // 1-based, as in SQLite
    Status bind_all(const std::vector<SqlValue>& values);
    // True while a row is available; false once the statement is done.
    Result<bool> step();
    // Steps a statement that returns no rows, then readies it for reuse.
    Status run();
    void reset();

    std::int64_t column_int64(int column) const;
    double column_double(int column) const;
    std::string column_text(int column) const;
    bool column_is_null(int column) const;

private:
    struct Finalizer {
        void operator()(sqlite3_stmt* stmt) const;
    };
    Status check(int rc) const;
    std::unique_ptr<sqlite3_stmt, Finalizer> stmt_;
};

// A statement lent from the connection's cache, reset when the handle goes: a stepped statement
// left as it is holds its read snapshot open, and no WAL checkpoint can get past that snapshot.
class CachedStatement {
public:
    explicit CachedStatement(Statement& statement) : statement_(&statement) {}
    CachedStatement(CachedStatement&& other) noexcept : statement_(std::exchange(other.statement_, nullptr)) {}
    CachedStatement(const CachedStatement&) = delete;
    CachedStatement& operator=(const CachedStatement&) = delete;
    CachedStatement& operator=(CachedStatement&&) = delete;
    ~CachedStatement() {
        if (statement_) statement_->reset();
    }

    Statement* operator->() const { return statement_; }
    Statement& operator*() const { return *statement_; }

private:
    Statement* statement_;
};

class Database {
public:
    static Result<Database> open(const std::string& path);

    // Runs one or more statements that return no rows.
    Status exec(std::string_view sql);
    Result<Statement> prepare(std::string_view sql);
    // A statement prepared once per connection, for the fixed SQL of hot paths.
    Result<CachedStatement> cached(const std::string& sql);

    std::int64_t last_insert_rowid() const;
    std::int64_t changes() const;

private:
    struct Closer {
        void operator()(sqlite3* db) const;
    };
    explicit Database(sqlite3* db);
    std::unique_ptr<sqlite3, Closer> db_;
    std::map<std::string, Statement, std::less<>> cache_;
};

// BEGIN IMMEDIATE on construction, ROLLBACK on destruction unless committed. IMMEDIATE takes
// the write lock up front, so a writer never fails half-way through on a lock upgrade.
class Transaction {
public:
    static Result<Transaction> begin(Database& db);
    Transaction(Transaction&& other) noexcept;
    Transaction(const Transaction&) = delete;
    Transaction& operator=(const Transaction&) = delete;
    Transaction& operator=(Transaction&&) = delete;
    ~Transaction();

    Status commit();

private:
    explicit Transaction(Database& db) : db_(&db) {}
    Database* db_;
};

}  // namespace armd::store
