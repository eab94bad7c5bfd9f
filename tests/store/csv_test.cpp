#include "store/csv.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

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

// Every chunk until the export gives "", with the sizes seen.
struct Read {
    std::string csv;
    std::size_t chunks = 0;
    std::size_t largest = 0;
};

Read read_all(CsvExport& rows, std::size_t chunk_bytes = default_csv_chunk_bytes) {
    Read read;
    for (;;) {
        auto chunk = rows.next(chunk_bytes);
        EXPECT_TRUE(chunk.ok()) << chunk.error().message;
        if (!chunk || chunk->empty()) return read;
        ++read.chunks;
        read.largest = std::max(read.largest, chunk->size());
        read.csv += *chunk;
    }
}

std::size_t lines(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

TEST_F(CsvExportTest, HeaderThenOneQuotedRecordPerObject) {
    Store store = open_store();
    const Job job = start_job(store);
    SortedObject odd = object_of(job, 1.5, 61.25, HeightClass::tall_object);
    odd.destination = "area \"tall\", #3";
    ASSERT_TRUE(store.record_object(odd).ok());
    ASSERT_TRUE(store.record_object(object_of(job, 0, 20)).ok());
    auto rows = store.csv_export({}, {OrderField::time, Direction::ascending});
    ASSERT_TRUE(rows.ok()) << rows.error().message;
    EXPECT_EQ(read_all(*rows).csv,
              "id,job_id,time_utc,mode,class,outcome,height_mm,distance_mm,confidence,"
              "destination,cycle_time_s,raw_samples\r\n"
              "2,1,1970-01-01T00:00:00.000000Z,2,short,placed,20.000,118.000,0.900,bucket_left,"
              "7.500,\"[301,305,299,302,300]\"\r\n"
              "1,1,1970-01-01T00:00:01.500000Z,2,tall,placed,61.250,76.750,0.900,"
              "\"area \"\"tall\"\", #3\",7.500,\"[301,305,299,302,300]\"\r\n");
}

TEST_F(CsvExportTest, ReadsInChunksAndFollowsTheFilter) {
    Store store = open_store();
    const Job job = start_job(store);
    std::vector<SortedObject> objects;
    for (int i = 0; i < 500; ++i) objects.push_back(object_of(job, i, i % 2 ? 20 : 60));
    ASSERT_TRUE(store.record_objects(objects).ok());
    ObjectFilter filter;
    filter.from = at_seconds(100);
    auto rows = store.csv_export(filter, {});
    ASSERT_TRUE(rows.ok());
    const Read read = read_all(*rows, 1024);
    EXPECT_EQ(lines(read.csv), 1 + 400u);
    EXPECT_GT(read.chunks, 10u);
    EXPECT_LT(read.largest, 1024u + 200u);  // a chunk ends at the first record past the size
    EXPECT_EQ(rows->next()->size(), 0u);    // and stays done
}

// The export reads one snapshot on its own connection: the job keeps recording (and committing)
// while it runs, and the rows recorded meanwhile are in the next export, not this one.
TEST_F(CsvExportTest, TheStoreKeepsWritingWhileAnExportIsOpen) {
    Store store = open_store();
    const Job job = start_job(store);
    ASSERT_TRUE(store.record_objects(std::vector<SortedObject>(300, object_of(job, 1, 20))).ok());
    auto rows = store.csv_export({}, {});
    ASSERT_TRUE(rows.ok());
    auto first = rows->next(512);
    ASSERT_TRUE(first.ok());
    ASSERT_TRUE(store.record_object(object_of(job, 2, 30)).ok());
    Store other = open_store();  // what another process sees: committed, not held back
    ObjectQuery count_only;
    count_only.limit = 0;
    EXPECT_EQ(other.query_objects(count_only)->total, 301);
    EXPECT_EQ(lines(*first + read_all(*rows, 512).csv), 1 + 300u);
    auto again = store.csv_export({}, {});
    ASSERT_TRUE(again.ok());
    EXPECT_EQ(lines(read_all(*again).csv), 1 + 301u);
}

TEST_F(CsvExportTest, ABadFilterIsRefusedBeforeAnythingIsRead) {
    Store store = open_store();
    ObjectFilter bad;
    bad.mode = 9;
    const auto rows = store.csv_export(bad, {});
    ASSERT_FALSE(rows.ok());
    EXPECT_EQ(rows.error().code, "invalid_filter");
}

}  // namespace
}  // namespace armd::store::testing
