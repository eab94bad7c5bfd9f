#include "store/csv.hpp"

#include <gtest/gtest.h>

#include "store_fixture.hpp"

namespace armd::store::testing {
namespace {

std::string field(std::string_view text) {
    std::string out;
    append_csv_field(out, text);
    return out;
}

TEST(CsvField, QuotesOnlyWhatNeedsIt) {
    EXPECT_EQ(field("bucket_left"), "bucket_left");
    EXPECT_EQ(field(""), "");
    EXPECT_EQ(field("a,b"), "\"a,b\"");
    EXPECT_EQ(field("say \"hi\""), "\"say \"\"hi\"\"\"");
    EXPECT_EQ(field("two\r\nlines"), "\"two\r\nlines\"");
    EXPECT_EQ(field("line\nfeed"), "\"line\nfeed\"");
}

using CsvExportTest = StoreTest;

TEST_F(CsvExportTest, HeaderThenOneQuotedRecordPerObject) {
    Store store = open_store();
    const Job job = start_job(store);
    SortedObject odd = object_of(job, 1.5, 61.25, HeightClass::tall_object);
    odd.destination = "area \"tall\", #3";
    ASSERT_TRUE(store.record_object(odd).ok());
    ASSERT_TRUE(store.record_object(object_of(job, 0, 20)).ok());
    std::string csv;
    const Status status =
        store.export_csv({}, {OrderField::time, Direction::ascending}, [&](std::string_view chunk) {
            csv += chunk;
            return true;
        });
    ASSERT_TRUE(status.ok()) << status.error().message;
    EXPECT_EQ(csv,
              "id,job_id,time_utc,mode,class,outcome,height_mm,distance_mm,confidence,"
              "destination,cycle_time_s,raw_samples\r\n"
              "2,1,1970-01-01T00:00:00.000000Z,2,short,placed,20.000,118.000,0.900,bucket_left,"
              "7.500,\"[301,305,299,302,300]\"\r\n"
              "1,1,1970-01-01T00:00:01.500000Z,2,tall,placed,61.250,76.750,0.900,"
              "\"area \"\"tall\"\", #3\",7.500,\"[301,305,299,302,300]\"\r\n");
}

TEST_F(CsvExportTest, StreamsInChunksAndFollowsTheFilter) {
    Store store = open_store();
    const Job job = start_job(store);
    std::vector<SortedObject> objects;
    for (int i = 0; i < 500; ++i) objects.push_back(object_of(job, i, i % 2 ? 20 : 60));
    ASSERT_TRUE(store.record_objects(objects).ok());
    ObjectFilter filter;
    filter.from = at_seconds(100);
    std::size_t chunks = 0;
    std::size_t records = 0;
    std::size_t largest = 0;
    const Status status = store.export_csv(
        filter, {},
        [&](std::string_view chunk) {
            ++chunks;
            largest = std::max(largest, chunk.size());
            records += static_cast<std::size_t>(std::count(chunk.begin(), chunk.end(), '\n'));
            return true;
        },
        1024);
    ASSERT_TRUE(status.ok());
    EXPECT_EQ(records, 1 + 400u);
    EXPECT_GT(chunks, 10u);
    EXPECT_LT(largest, 1024u + 200u);  // a chunk ends at the first record past the size
}

TEST_F(CsvExportTest, ASinkCanStopTheExport) {
    Store store = open_store();
    const Job job = start_job(store);
    std::vector<SortedObject> objects(300, object_of(job, 1, 20));
    ASSERT_TRUE(store.record_objects(objects).ok());
    int calls = 0;
    const Status status = store.export_csv({}, {}, [&](std::string_view) { return ++calls < 2; },
                                           512);
    ASSERT_FALSE(status.ok());
    EXPECT_EQ(status.error().code, "export_cancelled");
    EXPECT_EQ(calls, 2);
    ObjectFilter bad;
    bad.mode = 9;
    EXPECT_EQ(store.export_csv(bad, {}, [](std::string_view) { return true; }).error().code,
              "invalid_filter");
}

}  // namespace
}  // namespace armd::store::testing
