// The carry record: one object at most, its phases in order, and the rows that end it written in
// the same transaction as the phase change, so a crash can never separate the two.
#include "store_fixture.hpp"

namespace armd::store::testing {
namespace {

class CarriedTest : public StoreTest {};

constexpr std::array<double, 5> kRelease{1.5, 0.2, -0.3, -1.4, 0.0};

TEST_F(CarriedTest, APickGoesThroughItsPhasesAndTheReleaseWritesTheRowWithThePhase) {
    Store store = open_store();
    const Job job = start_job(store);
    ASSERT_FALSE(store.carried_object()->has_value());
    ASSERT_TRUE(store.begin_carry(object_of(job, 1, 42.5)).ok());
    EXPECT_EQ(store.carried_object()->value().phase, CarryPhase::picked);
    ASSERT_TRUE(store.mark_carrying().ok());
    auto placed = object_of(job, 2, 42.5);
    placed.destination = "bucket_left";
    const auto id = store.record_release(placed, kRelease);
    ASSERT_TRUE(id.ok()) << id.error().message;
    const auto carried = store.carried_object()->value();
    EXPECT_EQ(carried.phase, CarryPhase::releasing);
    EXPECT_EQ(carried.placed_id, *id);
    EXPECT_EQ(carried.placed_destination, "bucket_left");
    EXPECT_EQ(carried.release_joints_rad, kRelease);
    EXPECT_NEAR(carried.measured.height_m, 0.0425, 1e-9);
    EXPECT_EQ(carried.measured.job_id, job.id);
    EXPECT_EQ(store.get_job(job.id)->counts.short_placed, 1);
    ASSERT_TRUE(store.end_carry().ok());
    EXPECT_FALSE(store.carried_object()->has_value());
}

TEST_F(CarriedTest, TheRecordOutlivesTheConnection) {
    std::int64_t job_id = 0;
    {
        Store store = open_store();
        const Job job = start_job(store);
        job_id = job.id;
        ASSERT_TRUE(store.begin_carry(object_of(job, 1, 61.0, HeightClass::tall_object)).ok());
        ASSERT_TRUE(store.mark_carrying().ok());
    }
    Store reopened = open_store();
    const auto carried = reopened.carried_object();
    ASSERT_TRUE(carried.ok() && carried->has_value());
    EXPECT_EQ((*carried)->phase, CarryPhase::carrying);
    EXPECT_EQ((*carried)->measured.height_class, HeightClass::tall_object);
    EXPECT_EQ((*carried)->measured.job_id, job_id);
    EXPECT_FALSE((*carried)->placed_id.has_value());
}

TEST_F(CarriedTest, PhasesCannotBeSkipped) {
    Store store = open_store();
    const Job job = start_job(store);
    EXPECT_EQ(store.mark_carrying().error().code, "not_carrying");
    ASSERT_TRUE(store.begin_carry(object_of(job, 1, 42.5)).ok());
    const auto early = store.record_release(object_of(job, 2, 42.5), kRelease);
    ASSERT_FALSE(early.ok());
    EXPECT_EQ(early.error().code, "not_carrying");
    // The refused release wrote no row either.
    EXPECT_EQ(store.get_job(job.id)->counts.short_placed, 0);
}

TEST_F(CarriedTest, EndingWithARowIsOneTransaction) {
    Store store = open_store();
    const Job job = start_job(store);
    ASSERT_TRUE(store.begin_carry(object_of(job, 1, 42.5)).ok());
    auto dropped = object_of(job, 2, 42.5, HeightClass::short_object, Outcome::dropped);
    dropped.destination = "unknown";
    ASSERT_TRUE(store.end_carry_with(dropped).ok());
    EXPECT_FALSE(store.carried_object()->has_value());
    EXPECT_EQ(store.get_job(job.id)->counts.dropped, 1);
    // A row the store refuses leaves the carry in place.
    ASSERT_TRUE(store.begin_carry(object_of(job, 3, 42.5)).ok());
    auto bad = dropped;
    bad.confidence = 2.0;
    EXPECT_FALSE(store.end_carry_with(bad).ok());
    EXPECT_TRUE(store.carried_object()->has_value());
}

TEST_F(CarriedTest, OnlyARunningJobsObjectOfAKnownClassIsCarried) {
    Store store = open_store();
    const Job job = start_job(store);
    EXPECT_EQ(store.begin_carry(object_of(job, 1, 42.5, HeightClass::unknown)).error().code, "invalid_object");
    ASSERT_TRUE(store.finish_job(job.id, JobStatus::stopped, "", at_seconds(5)).ok());
    EXPECT_EQ(store.begin_carry(object_of(job, 6, 42.5)).error().code, "job_not_running");
    EXPECT_FALSE(store.carried_object()->has_value());
}

}  // namespace
}  // namespace armd::store::testing
