// The MQTT outbox: an entry with every object row while enabled, in the row's own transaction
// and never without it, in commit order across reconnections; trimmed by age and by count.
#include "store_fixture.hpp"

namespace armd::store::testing {
namespace {

class OutboxTest : public StoreTest {};

std::vector<std::int64_t> objects_in_outbox(Store& store) {
    auto entries = outbox_after(store.database(), 0, 1000);
    EXPECT_TRUE(entries.ok());
    std::vector<std::int64_t> ids;
    for (const auto& entry : *entries) ids.push_back(entry.object_id);
    return ids;
}

TEST_F(OutboxTest, EntriesAreWrittenOnlyWhileEnabled) {
    Store store = open_store();
    const Job job = start_job(store);
    ASSERT_TRUE(store.record_object(object_of(job, 1, 30)).ok());
    EXPECT_EQ(*outbox_depth(store.database()), 0) << "an armd without a broker must keep no outbox";
    ASSERT_TRUE(set_outbox_enabled(store.database(), true).ok());
    const auto first = store.record_object(object_of(job, 2, 31));
    const auto second = store.record_object(object_of(job, 3, 62, HeightClass::tall_object));
    ASSERT_TRUE(first.ok() && second.ok());
    EXPECT_EQ(objects_in_outbox(store), (std::vector<std::int64_t>{*first, *second}));
    ASSERT_TRUE(set_outbox_enabled(store.database(), false).ok());
    ASSERT_TRUE(store.record_object(object_of(job, 4, 32)).ok());
    EXPECT_EQ(*outbox_depth(store.database()), 2);
}

TEST_F(OutboxTest, EveryWayOfRecordingARowWritesItsEntry) {
    Store store = open_store();
    ASSERT_TRUE(set_outbox_enabled(store.database(), true).ok());
    const Job job = start_job(store);
    ASSERT_TRUE(store.begin_carry(object_of(job, 1, 40)).ok());
    ASSERT_TRUE(store.mark_carrying().ok());
    const auto released = store.record_release(object_of(job, 2, 40), {0, 0, 0, 0, 0});
    ASSERT_TRUE(released.ok()) << released.error().message;
    ASSERT_TRUE(store.end_carry().ok());
    const SortedObject batch[] = {object_of(job, 3, 41), object_of(job, 4, 42, HeightClass::unknown, Outcome::flagged)};
    ASSERT_TRUE(store.record_objects(batch).ok());
    EXPECT_EQ(objects_in_outbox(store).size(), 3u);
    EXPECT_EQ(objects_in_outbox(store).front(), *released);
}

TEST_F(OutboxTest, ARowRefusedLeavesNoEntry) {
    Store store = open_store();
    ASSERT_TRUE(set_outbox_enabled(store.database(), true).ok());
    const Job job = start_job(store);
    ASSERT_TRUE(store.finish_job(job.id, JobStatus::completed, "", at_seconds(5)).ok());
    EXPECT_FALSE(store.record_object(object_of(job, 6, 30)).ok()) << "the job is over";
    EXPECT_EQ(*outbox_depth(store.database()), 0);
}

TEST_F(OutboxTest, TheEntriesAndTheFlagOutliveTheConnection) {
    std::int64_t id = 0;
    {
        Store store = open_store();
        ASSERT_TRUE(set_outbox_enabled(store.database(), true).ok());
        id = *store.record_object(object_of(start_job(store), 1, 30));
    }
    Store reopened = open_store();
    EXPECT_EQ(objects_in_outbox(reopened), std::vector<std::int64_t>{id});
    const auto object = outbox_object(reopened.database(), id);
    ASSERT_TRUE(object.ok());
    EXPECT_NEAR(object->height_m, 0.030, 1e-9);
    EXPECT_EQ(outbox_object(reopened.database(), id + 100).error().code, "not_found");
}

TEST_F(OutboxTest, RemovingAnEntryTwiceSaysSo) {
    Store store = open_store();
    ASSERT_TRUE(set_outbox_enabled(store.database(), true).ok());
    ASSERT_TRUE(store.record_object(object_of(start_job(store), 1, 30)).ok());
    const auto entries = *outbox_after(store.database(), 0, 10);
    ASSERT_EQ(entries.size(), 1u);
    ASSERT_TRUE(remove_outbox_entry(store.database(), entries[0].seq).ok());
    EXPECT_EQ(remove_outbox_entry(store.database(), entries[0].seq).error().code, "not_found");
    EXPECT_FALSE(oldest_outbox_entry(store.database())->has_value());
}

TEST_F(OutboxTest, TheBoundsDropTheOldestFirst) {
    Store store = open_store();
    ASSERT_TRUE(set_outbox_enabled(store.database(), true).ok());
    const Job job = start_job(store);
    std::vector<std::int64_t> ids;
    for (int i = 0; i < 10; ++i) ids.push_back(*store.record_object(object_of(job, i + 1, 30 + i)));
    auto dropped = trim_outbox(store.database(), {.max_entries = 4, .max_age = std::chrono::seconds(0)}, timestamp_now());
    ASSERT_TRUE(dropped.ok());
    EXPECT_EQ(*dropped, 6);
    EXPECT_EQ(objects_in_outbox(store), (std::vector<std::int64_t>(ids.end() - 4, ids.end())));
    const auto oldest = **oldest_outbox_entry(store.database());
    const auto an_hour_later = oldest + std::chrono::hours(1);
    dropped = trim_outbox(store.database(), {.max_entries = 0, .max_age = std::chrono::minutes(59)}, an_hour_later);
    EXPECT_EQ(*dropped, 4) << "every entry is older than 59 minutes an hour later";
    EXPECT_EQ(*outbox_depth(store.database()), 0);
}

}  // namespace
}  // namespace armd::store::testing
