#include "store/migrations.hpp"

#include <gtest/gtest.h>

#include "store_fixture.hpp"

namespace armd::store::testing {
namespace {

using MigrationTest = StoreTest;

std::int64_t scalar(Database& db, const std::string& sql) {
    auto statement = db.prepare(sql);
    EXPECT_TRUE(statement.ok()) << sql;
    auto row = statement->step();
    EXPECT_TRUE(row.ok() && *row) << sql;
    return statement->column_int64(0);
}

std::string text(Database& db, const std::string& sql) {
    auto statement = db.prepare(sql);
    EXPECT_TRUE(statement.ok()) << sql;
    EXPECT_TRUE(statement->step().ok());
    return statement->column_text(0);
}

TEST_F(MigrationTest, FreshFileGetsEveryBundledMigration) {
    Store store = open_store();
    ASSERT_FALSE(bundled_migrations().empty());
    EXPECT_EQ(*schema_version(store.database()),
              static_cast<int>(bundled_migrations().size()));
    EXPECT_EQ(scalar(store.database(),
                     "SELECT count(*) FROM sqlite_schema WHERE type = 'table' AND "
                     "name IN ('jobs', 'objects', 'object_cells')"),
              3);
}

TEST_F(MigrationTest, BundledVersionsMatchTheFileNames) {
    const auto migrations = bundled_migrations();
    EXPECT_EQ(migrations.front().name, "0001_initial.sql");
    for (std::size_t i = 0; i < migrations.size(); ++i) {
        EXPECT_EQ(migrations[i].version, static_cast<int>(i) + 1);
        EXPECT_FALSE(migrations[i].sql.empty());
    }
}

TEST_F(MigrationTest, MigratingAgainChangesNothing) {
    Store store = open_store();
    const auto before = scalar(store.database(), "SELECT count(*) FROM sqlite_schema");
    ASSERT_TRUE(migrate(store.database(), bundled_migrations()).ok());
    EXPECT_EQ(scalar(store.database(), "SELECT count(*) FROM sqlite_schema"), before);
    EXPECT_EQ(*schema_version(store.database()),
              static_cast<int>(bundled_migrations().size()));
}

TEST_F(MigrationTest, ConnectionSettings) {
    Store store = open_store();
    EXPECT_EQ(text(store.database(), "PRAGMA journal_mode"), "wal");
    EXPECT_EQ(scalar(store.database(), "PRAGMA foreign_keys"), 1);
    EXPECT_EQ(scalar(store.database(), "PRAGMA synchronous"), 1);  // NORMAL
    EXPECT_EQ(scalar(store.database(), "PRAGMA busy_timeout"), 5000);
}

TEST_F(MigrationTest, RefusesADatabaseFromANewerArmd) {
    {
        auto db = Database::open(path_);
        ASSERT_TRUE(db.ok());
        ASSERT_TRUE(db->exec("PRAGMA user_version = 99").ok());
    }
    auto store = Store::open(path_);
    ASSERT_FALSE(store.ok());
    EXPECT_EQ(store.error().code, "schema_too_new");
    EXPECT_NE(store.error().message.find("99"), std::string::npos);
}

TEST_F(MigrationTest, AppliesInOrderEachInItsOwnTransaction) {
    auto db = Database::open(path_);
    ASSERT_TRUE(db.ok());
    const Migration first[] = {{1, "0001_a.sql", "CREATE TABLE a (x INTEGER);"}};
    ASSERT_TRUE(migrate(*db, first).ok());
    const Migration all[] = {
        first[0],
        {2, "0002_b.sql", "ALTER TABLE a ADD COLUMN y INTEGER; INSERT INTO a VALUES (1, 2);"},
        {3, "0003_bad.sql", "CREATE TABLE c (x INTEGER); INSERT INTO missing VALUES (1);"}};
    const Status status = migrate(*db, all);
    ASSERT_FALSE(status.ok());
    EXPECT_EQ(status.error().code, "migration_failed");
    EXPECT_NE(status.error().message.find("0003_bad.sql"), std::string::npos);
    // 0002 stayed applied; 0003 left nothing behind.
    EXPECT_EQ(*schema_version(*db), 2);
    EXPECT_EQ(scalar(*db, "SELECT y FROM a"), 2);
    EXPECT_EQ(scalar(*db, "SELECT count(*) FROM sqlite_schema WHERE name = 'c'"), 0);
}

TEST_F(MigrationTest, RefusesAGapInVersions) {
    auto db = Database::open(path_);
    ASSERT_TRUE(db.ok());
    const Migration gap[] = {{1, "0001_a.sql", "CREATE TABLE a (x);"},
                             {3, "0003_c.sql", "CREATE TABLE c (x);"}};
    const Status status = migrate(*db, gap);
    ASSERT_FALSE(status.ok());
    EXPECT_EQ(status.error().code, "bad_migrations");
    EXPECT_EQ(*schema_version(*db), 0);
}

}  // namespace
}  // namespace armd::store::testing
