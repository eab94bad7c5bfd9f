#pragma once
// Versioned schema migrations. The SQL lives in db/migrations/NNNN_name.sql; the build compiles
// those files into the binary (bundled_migrations), so an installed armd needs no path to them.
// The applied version is PRAGMA user_version.
#include <cstdint>
#include <span>
#include <string_view>

#include "common/result.hpp"
#include "store/database.hpp"

namespace armd::store {

struct Migration {
    int version;  // NNNN from the file name; versions run 1, 2, 3, ... without gaps
    std::string_view name;
    std::string_view sql;
};

// The migrations of db/migrations, in version order.
std::span<const Migration> bundled_migrations();

// Applies every migration newer than the database's version, each in its own transaction.
// Refuses ("schema_too_new") a database written by a newer armd, and ("bad_migrations") a list
// whose versions do not run 1, 2, 3, ...
Status migrate(Database& db, std::span<const Migration> migrations);

Result<int> schema_version(Database& db);

}  // namespace armd::store
