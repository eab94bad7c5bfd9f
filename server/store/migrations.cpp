#include "store/migrations.hpp"

#include <string>

namespace armd::store {

namespace {

Status check_sequence(std::span<const Migration> migrations) {
    for (std::size_t i = 0; i < migrations.size(); ++i) {
        if (migrations[i].version != static_cast<int>(i) + 1) {
            return make_error("bad_migrations", "migration " + std::string(migrations[i].name) +
                                                    " has version " +
                                                    std::to_string(migrations[i].version) +
                                                    ", expected " + std::to_string(i + 1));
        }
    }
    return Ok{};
}

Status apply(Database& db, const Migration& migration) {
    auto transaction = Transaction::begin(db);
    if (!transaction) return transaction.error();
    // Read again under the write lock: another process may have migrated since we looked.
    auto version = schema_version(db);
    if (!version) return version.error();
    if (*version >= migration.version) return Ok{};
    if (auto status = db.exec(migration.sql); !status) {
        return make_error("migration_failed",
                          "migration " + std::string(migration.name) + ": " + status.error().message);
    }
    // PRAGMA takes no bound parameters; the version is our own integer.
    if (auto status = db.exec("PRAGMA user_version = " + std::to_string(migration.version));
        !status) {
        return status;
    }
    return transaction->commit();
}

}  // namespace

Result<int> schema_version(Database& db) {
    auto statement = db.prepare("PRAGMA user_version");
    if (!statement) return statement.error();
    auto row = statement->step();
    if (!row) return row.error();
    return static_cast<int>(statement->column_int64(0));
}

Status migrate(Database& db, std::span<const Migration> migrations) {
    if (auto status = check_sequence(migrations); !status) return status;
    auto version = schema_version(db);
    if (!version) return version.error();
    const int known = static_cast<int>(migrations.size());
    if (*version > known) {
        return make_error("schema_too_new",
                          "the database has schema version " + std::to_string(*version) +
                              " but this armd knows only up to " + std::to_string(known) +
                              "; use a newer armd or another database file");
    }
    for (const auto& migration : migrations.subspan(static_cast<std::size_t>(*version))) {
        if (auto status = apply(db, migration); !status) return status;
    }
    return Ok{};
}

}  // namespace armd::store
