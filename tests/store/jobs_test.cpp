#include <gtest/gtest.h>

#include "store_fixture.hpp"

namespace armd::store::testing {
namespace {

using JobTest = StoreTest;

TEST_F(JobTest, CreateAndGet) {
    Store store = open_store();
    auto created = store.create_job(3, R"({"until_empty_s": 10})", at_seconds(12.5));
    ASSERT_TRUE(created.ok()) << created.error().message;
    auto job = store.get_job(created->id);
    ASSERT_TRUE(job.ok());
    EXPECT_EQ(job->mode, 3);
    EXPECT_EQ(job->parameters_json, R"({"until_empty_s": 10})");
    EXPECT_EQ(job->started_at, at_seconds(12.5));
    EXPECT_FALSE(job->ended_at.has_value());
    EXPECT_EQ(job->status, JobStatus::running);
    EXPECT_EQ(job->counts, JobCounts{});
}

TEST_F(JobTest, RefusesBadModeAndParameters) {
    Store store = open_store();
    auto bad_mode = store.create_job(4, "{}", at_seconds(0));
    ASSERT_FALSE(bad_mode.ok());
    EXPECT_EQ(bad_mode.error().code, "invalid_job");
    auto bad_json = store.create_job(1, "{count: 3", at_seconds(0));
    ASSERT_FALSE(bad_json.ok());
    EXPECT_EQ(bad_json.error().code, "invalid_job");
}

TEST_F(JobTest, FinishOnceWithStatusAndMessage) {
    Store store = open_store();
    const Job job = start_job(store);
    ASSERT_TRUE(store.finish_job(job.id, JobStatus::stopped, "area 'short' is full",
                                 at_seconds(60)).ok());
    auto finished = store.get_job(job.id);
    EXPECT_EQ(finished->status, JobStatus::stopped);
    EXPECT_EQ(finished->message, "area 'short' is full");
    EXPECT_EQ(finished->ended_at, at_seconds(60));

    const Status again = store.finish_job(job.id, JobStatus::completed, "", at_seconds(61));
    ASSERT_FALSE(again.ok());
    EXPECT_EQ(again.error().code, "job_not_running");
    EXPECT_EQ(store.get_job(job.id)->status, JobStatus::stopped);
}

TEST_F(JobTest, FinishErrors) {
    Store store = open_store();
    const Job job = start_job(store);
    EXPECT_EQ(store.finish_job(job.id, JobStatus::running, "", at_seconds(1)).error().code,
              "invalid_status");
    EXPECT_EQ(store.finish_job(job.id + 1, JobStatus::completed, "", at_seconds(1)).error().code,
              "not_found");
    EXPECT_EQ(store.get_job(job.id + 1).error().code, "not_found");
}

TEST_F(JobTest, ListNewestFirstWithPagingAndTotal) {
    Store store = open_store();
    for (int i = 0; i < 5; ++i) {
        ASSERT_TRUE(store.create_job(1 + i % 3, "{}", at_seconds(100.0 * i)).ok());
    }
    auto page = store.list_jobs(2, 1);
    ASSERT_TRUE(page.ok());
    EXPECT_EQ(page->total, 5);
    ASSERT_EQ(page->rows.size(), 2u);
    EXPECT_EQ(page->rows[0].started_at, at_seconds(300));
    EXPECT_EQ(page->rows[1].started_at, at_seconds(200));
    EXPECT_EQ(store.list_jobs(-1, 0).error().code, "invalid_filter");
    EXPECT_EQ(store.list_jobs(10, -1).error().code, "invalid_filter");
}

TEST_F(JobTest, RunningJobsBecomeInterruptedAtStart) {
    std::int64_t running_id = 0;
    std::int64_t idle_id = 0;
    std::int64_t done_id = 0;
    {
        Store store = open_store();
        const Job running = start_job(store);
        ASSERT_TRUE(store.record_object(object_of(running, 40, 20)).ok());
        ASSERT_TRUE(store.record_object(object_of(running, 47, 21)).ok());
        running_id = running.id;
        idle_id = start_job(store).id;
        done_id = start_job(store).id;
        ASSERT_TRUE(store.finish_job(done_id, JobStatus::completed, "", at_seconds(9)).ok());
    }
    Store store = open_store();
    auto marked = store.mark_running_jobs_interrupted();
    ASSERT_TRUE(marked.ok());
    EXPECT_EQ(*marked, 2);
    auto running = store.get_job(running_id);
    EXPECT_EQ(running->status, JobStatus::interrupted);
    EXPECT_EQ(running->ended_at, at_seconds(47));  // its last object
    EXPECT_FALSE(running->message.empty());
    EXPECT_EQ(store.get_job(idle_id)->ended_at, at_seconds(0));  // no object: its start
    EXPECT_EQ(store.get_job(done_id)->status, JobStatus::completed);
    EXPECT_EQ(*store.mark_running_jobs_interrupted(), 0);
}

}  // namespace
}  // namespace armd::store::testing
