// The WAL is checkpointed off the writer's path: commits never run a checkpoint themselves, and the
// background one brings the database file up to date once writing pauses.
#include <sys/stat.h>

#include <thread>

#include "store_fixture.hpp"

namespace armd::store::testing {
namespace {

using namespace std::chrono_literals;

class WalTest : public StoreTest {};

std::int64_t pragma_int(Store& store, const char* sql) {
    auto statement = store.database().prepare(sql);
    EXPECT_TRUE(statement.ok());
    EXPECT_TRUE(statement->step().value());
    return statement->column_int64(0);
}

TEST_F(WalTest, CommitsNeverCheckpointAndTheBackgroundOneCatchesUp) {
    constexpr int objects = 1500;
    {
        Store store = open_store();
        EXPECT_EQ(pragma_int(store, "PRAGMA wal_autocheckpoint"), 0);
        const Job job = start_job(store);
        for (int i = 0; i < objects; ++i) ASSERT_TRUE(store.record_object(object_of(job, i, 40 + i % 60)).ok());
        // Far more frames than SQLite's default threshold of 1000 pages have been written; with
        // autocheckpoint off, only the checkpointer can have moved them into the database.
        const auto deadline = std::chrono::steady_clock::now() + 20s;
        CheckpointProgress progress;
        while (std::chrono::steady_clock::now() < deadline) {
            progress = store.checkpoints();
            if (progress.runs > 0 && progress.wal_frames > 0 && progress.checkpointed_frames == progress.wal_frames) break;
            std::this_thread::sleep_for(50ms);  // a poll interval: the checkpointer signals nothing
        }
        EXPECT_GT(progress.wal_frames, 0);
        EXPECT_EQ(progress.checkpointed_frames, progress.wal_frames);
    }
    Store reopened = open_store();
    EXPECT_EQ(pragma_int(reopened, "SELECT count(*) FROM objects"), objects);
    auto check = reopened.database().prepare("PRAGMA integrity_check");
    ASSERT_TRUE(check.ok());
    ASSERT_TRUE(check->step().value());
    EXPECT_EQ(check->column_text(0), "ok");
}

mode_t mode_of(const std::string& path) {
    struct stat st {};
    EXPECT_EQ(::stat(path.c_str(), &st), 0) << path;
    return st.st_mode & 07777;
}

// Whatever the umask says, the history and its WAL and shared-memory files are the owner's alone;
// a database an older armd left readable by others is narrowed at the next open.
TEST_F(WalTest, TheDatabaseAndItsCompanionsAreReadableByTheirOwnerOnly) {
    const mode_t umask_before = ::umask(022);
    {
        Store store = open_store();
        const Job job = start_job(store);
        ASSERT_TRUE(store.record_object(object_of(job, 1, 50)).ok());
        for (const char* suffix : {"", "-wal", "-shm"}) EXPECT_EQ(mode_of(path_ + suffix), 0600u) << suffix;
    }
    ASSERT_EQ(::chmod(path_.c_str(), 0644), 0);
    {
        Store store = open_store();
        EXPECT_EQ(mode_of(path_), 0600u);
        EXPECT_EQ(pragma_int(store, "SELECT count(*) FROM objects"), 1);
    }
    ::umask(umask_before);
}

TEST_F(WalTest, AnInMemoryStoreHasNoCheckpointer) {
    auto store = Store::open(":memory:");
    ASSERT_TRUE(store.ok()) << store.error().message;
    EXPECT_EQ(store->checkpoints().runs, 0u);
    const Job job = start_job(*store);
    EXPECT_TRUE(store->record_object(object_of(job, 1, 50)).ok());
}

}  // namespace
}  // namespace armd::store::testing
