#pragma once
// A thin RAII layer over the SQLite C API: one connection, prepared statements, transactions.
// Failures come back as armd::Error with code "db_error" and SQLite's own message.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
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

class Database {
public:
    static Result<Database> open(const std::string& path);

    // Runs one or more statements that return no rows.
    Status exec(std::string_view sql);
    Result<Statement> prepare(std::string_view sql);
    // A statement prepared once per connection and reset before it is handed out again; for
    // the fixed SQL of hot paths.
    Result<Statement*> cached(const std::string& sql);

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
