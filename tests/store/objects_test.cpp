#include <gtest/gtest.h>

#include "store_fixture.hpp"

namespace armd::store::testing {
namespace {

using ObjectTest = StoreTest;

std::int64_t row_count(Store& store) {
    auto statement = store.database().prepare("SELECT count(*) FROM objects");
    EXPECT_TRUE(statement->step().ok());
    return statement->column_int64(0);
}

TEST_F(ObjectTest, RecordedObjectReadsBackWithItsUnits) {
    Store store = open_store();
    const Job job = start_job(store, 3);
    SortedObject object = object_of(job, 12.345678, 61.25, HeightClass::tall_object);
    object.raw_samples = {1023, 0, 512};
    object.destination = "area_tall#3";
    object.confidence = 0.75;
    object.cycle_time_s = 6.25;
    auto id = store.record_object(object);
    ASSERT_TRUE(id.ok()) << id.error().message;

    auto page = store.query_objects({});
    ASSERT_TRUE(page.ok());
    ASSERT_EQ(page->rows.size(), 1u);
    const SortedObject& read = page->rows[0];
    EXPECT_EQ(read.id, *id);
    EXPECT_EQ(read.job_id, job.id);
    EXPECT_EQ(read.time, object.time);
    EXPECT_EQ(read.mode, 3);
    EXPECT_EQ(read.raw_samples, object.raw_samples);
    EXPECT_NEAR(read.height_m, 0.06125, 1e-12);
    EXPECT_NEAR(read.distance_m, 0.138 - 0.06125, 1e-12);
    EXPECT_EQ(read.height_class, HeightClass::tall_object);
    EXPECT_EQ(read.confidence, 0.75);
    EXPECT_EQ(read.destination, "area_tall#3");
    EXPECT_EQ(read.cycle_time_s, 6.25);
    EXPECT_EQ(read.outcome, Outcome::placed);
}

TEST_F(ObjectTest, ACycleTimeIsCompletedAfterTheRowIsWritten) {
    Store store = open_store();
    const Job job = start_job(store);
    SortedObject object = object_of(job, 3, 40);
    object.cycle_time_s = 1.5;
    const auto id = store.record_object(object);
    ASSERT_TRUE(id.ok()) << id.error().message;
    ASSERT_TRUE(store.set_cycle_time(*id, 2.75).ok());
    EXPECT_EQ(store.query_objects({})->rows.at(0).cycle_time_s, 2.75);
    EXPECT_EQ(store.set_cycle_time(*id + 1, 2.0).error().code, "not_found");
    EXPECT_EQ(store.set_cycle_time(*id, -1.0).error().code, "invalid_object");
    EXPECT_EQ(store.query_objects({})->rows.at(0).cycle_time_s, 2.75);
}

TEST_F(ObjectTest, CountsFollowOutcomeAndClass) {
    Store store = open_store();
    const Job job = start_job(store);
    ASSERT_TRUE(store.record_object(object_of(job, 1, 20, HeightClass::short_object)).ok());
    ASSERT_TRUE(store.record_object(object_of(job, 2, 22, HeightClass::short_object)).ok());
    ASSERT_TRUE(store.record_object(object_of(job, 3, 60, HeightClass::tall_object)).ok());
    ASSERT_TRUE(store.record_object(
        object_of(job, 4, 61, HeightClass::tall_object, Outcome::dropped)).ok());
    ASSERT_TRUE(store.record_object(
        object_of(job, 5, 5, HeightClass::unknown, Outcome::flagged)).ok());
    EXPECT_EQ(store.get_job(job.id)->counts, (JobCounts{2, 1, 1, 1}));
}

TEST_F(ObjectTest, AFailedCountUpdateLeavesNoRow) {
    Store store = open_store();
    const Job job = start_job(store);
    ASSERT_TRUE(store.database().exec(
        "CREATE TRIGGER refuse_second_tall BEFORE UPDATE OF tall_count ON jobs "
        "WHEN NEW.tall_count > 1 BEGIN SELECT RAISE(ABORT, 'refused'); END").ok());
    ASSERT_TRUE(store.record_object(object_of(job, 1, 60, HeightClass::tall_object)).ok());
    auto second = store.record_object(object_of(job, 2, 61, HeightClass::tall_object));
    ASSERT_FALSE(second.ok());
    EXPECT_EQ(second.error().code, "db_error");
    EXPECT_EQ(row_count(store), 1);
    EXPECT_EQ(store.get_job(job.id)->counts.tall_placed, 1);
    // The store stays usable after the rollback.
    ASSERT_TRUE(store.record_object(object_of(job, 3, 20)).ok());
    EXPECT_EQ(row_count(store), 2);
}

TEST_F(ObjectTest, ABatchIsAllOrNothing) {
    Store store = open_store();
    const Job job = start_job(store);
    std::vector<SortedObject> batch{object_of(job, 1, 20), object_of(job, 2, 21),
                                    object_of(job, 3, 22)};
    batch[2].confidence = 1.5;
    const Status status = store.record_objects(batch);
    ASSERT_FALSE(status.ok());
    EXPECT_EQ(status.error().code, "invalid_object");
    EXPECT_EQ(row_count(store), 0);
    EXPECT_EQ(store.get_job(job.id)->counts, JobCounts{});
}

TEST_F(ObjectTest, RefusesObjectsThatDoNotFitTheirJob) {
    Store store = open_store();
    const Job job = start_job(store, 2);
    SortedObject wrong_mode = object_of(job, 1, 20);
    wrong_mode.mode = 1;
    EXPECT_EQ(store.record_object(wrong_mode).error().code, "invalid_object");
    SortedObject no_job = object_of(job, 1, 20);
    no_job.job_id = job.id + 7;
    EXPECT_EQ(store.record_object(no_job).error().code, "not_found");
    SortedObject not_finite = object_of(job, 1, 20);
    not_finite.height_m = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(store.record_object(not_finite).error().code, "invalid_object");
    ASSERT_TRUE(store.finish_job(job.id, JobStatus::aborted, "", at_seconds(2)).ok());
    EXPECT_EQ(store.record_object(object_of(job, 3, 20)).error().code, "job_not_running");
    EXPECT_EQ(row_count(store), 0);
}

TEST_F(ObjectTest, ReopeningKeepsEverythingAndTheFileIsSound) {
    std::int64_t job_id = 0;
    {
        Store store = open_store();
        const Job job = start_job(store);
        job_id = job.id;
        for (int i = 0; i < 20; ++i) {
            ASSERT_TRUE(store.record_object(object_of(job, i, 10 + i)).ok());
        }
    }
    Store store = open_store();
    EXPECT_EQ(row_count(store), 20);
    EXPECT_EQ(store.get_job(job_id)->counts.short_placed, 20);
    auto check = store.database().prepare("PRAGMA integrity_check");
    ASSERT_TRUE(check->step().ok());
    EXPECT_EQ(check->column_text(0), "ok");
    auto foreign = store.database().prepare("PRAGMA foreign_key_check");
    EXPECT_FALSE(*foreign->step());
}

}  // namespace
}  // namespace armd::store::testing
