#include "store/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "store_fixture.hpp"

namespace armd::store::testing {
namespace {

using StatisticsTest = StoreTest;

// Short 20, 22, 24 mm; tall 60, 64 mm; one dropped tall 71 mm; one flagged 5 mm. One object
// every 6 s from t = 0.
void fill(Store& store, const Job& job) {
    const std::tuple<double, HeightClass, Outcome> rows[] = {
        {20, HeightClass::short_object, Outcome::placed},
        {22, HeightClass::short_object, Outcome::placed},
        {60, HeightClass::tall_object, Outcome::placed},
        {24, HeightClass::short_object, Outcome::placed},
        {64, HeightClass::tall_object, Outcome::placed},
        {71, HeightClass::tall_object, Outcome::dropped},
        {5, HeightClass::unknown, Outcome::flagged}};
    double time = 0;
    for (const auto& [height, height_class, outcome] : rows) {
        ASSERT_TRUE(store.record_object(
            StoreTest::object_of(job, time, height, height_class, outcome)).ok());
        time += 6;
    }
}

TEST_F(StatisticsTest, KnownData) {
    Store store = open_store();
    fill(store, start_job(store));
    auto stats = store.statistics({}, 0.010);
    ASSERT_TRUE(stats.ok()) << stats.error().message;
    EXPECT_EQ(stats->total, 7);

    ASSERT_EQ(stats->classes.size(), 3u);
    EXPECT_EQ(stats->classes[0].height_class, HeightClass::short_object);
    EXPECT_EQ(stats->classes[0].count, 3);
    EXPECT_NEAR(stats->classes[0].mean_height_m, 0.022, 1e-12);
    EXPECT_NEAR(stats->classes[0].stddev_height_m, 0.002, 1e-12);  // sample sd of 20, 22, 24
    EXPECT_EQ(stats->classes[1].count, 3);
    EXPECT_NEAR(stats->classes[1].mean_height_m, 0.065, 1e-12);
    EXPECT_NEAR(stats->classes[1].stddev_height_m, std::sqrt(31.0) / 1000, 1e-12);
    EXPECT_EQ(stats->classes[2].count, 1);
    EXPECT_EQ(stats->classes[2].stddev_height_m, 0);

    ASSERT_EQ(stats->outcomes.size(), 3u);
    EXPECT_EQ(stats->outcomes[0].outcome, Outcome::placed);
    EXPECT_EQ(stats->outcomes[0].count, 5);
    EXPECT_EQ(stats->outcomes[1].count, 1);
    EXPECT_EQ(stats->outcomes[2].count, 1);

    // Bins of 10 mm from [0, 10) to [70, 80).
    ASSERT_EQ(stats->histogram.size(), 8u);
    const std::int64_t counts[] = {1, 0, 3, 0, 0, 0, 2, 1};
    for (std::size_t i = 0; i < 8; ++i) {
        EXPECT_NEAR(stats->histogram[i].lower_m, 0.010 * static_cast<double>(i), 1e-12);
        EXPECT_NEAR(stats->histogram[i].upper_m, 0.010 * static_cast<double>(i + 1), 1e-12);
        EXPECT_EQ(stats->histogram[i].count, counts[i]) << "bin " << i;
    }

    EXPECT_EQ(stats->first, at_seconds(0));
    EXPECT_EQ(stats->last, at_seconds(36));
    ASSERT_TRUE(stats->objects_per_minute.has_value());
    EXPECT_NEAR(*stats->objects_per_minute, 10.0, 1e-9);  // one every 6 s
}

TEST_F(StatisticsTest, FollowsTheFilter) {
    Store store = open_store();
    fill(store, start_job(store));
    ObjectFilter filter;
    filter.height_class = HeightClass::tall_object;
    filter.outcome = Outcome::placed;
    auto stats = store.statistics(filter, 0.005);
    ASSERT_TRUE(stats.ok());
    EXPECT_EQ(stats->total, 2);
    EXPECT_EQ(stats->classes[0].count, 0);
    EXPECT_NEAR(stats->classes[1].mean_height_m, 0.062, 1e-12);
    EXPECT_EQ(stats->outcomes[1].count, 0);
    ASSERT_EQ(stats->histogram.size(), 1u);  // 60 and 64 mm share [60, 65)
    EXPECT_EQ(stats->histogram[0].count, 2);
    EXPECT_NEAR(*stats->objects_per_minute, 60.0 / 12, 1e-9);  // t = 12 s and 24 s
}

TEST_F(StatisticsTest, EmptyAndSingleObjectHaveNoThroughput) {
    Store store = open_store();
    const Job job = start_job(store);
    auto empty = store.statistics({}, 0.001);
    ASSERT_TRUE(empty.ok());
    EXPECT_EQ(empty->total, 0);
    EXPECT_TRUE(empty->histogram.empty());
    EXPECT_FALSE(empty->objects_per_minute.has_value());
    ASSERT_TRUE(store.record_object(object_of(job, 3, 30)).ok());
    auto single = store.statistics({}, 0.001);
    EXPECT_EQ(single->total, 1);
    EXPECT_FALSE(single->objects_per_minute.has_value());
}

TEST_F(StatisticsTest, RefusesBadBinWidths) {
    Store store = open_store();
    const Job job = start_job(store);
    ASSERT_TRUE(store.record_object(object_of(job, 1, 0)).ok());
    ASSERT_TRUE(store.record_object(object_of(job, 2, 120)).ok());
    for (double width : {0.0, -0.01, std::numeric_limits<double>::quiet_NaN(), 1e-8}) {
        auto stats = store.statistics({}, width);
        ASSERT_FALSE(stats.ok()) << width;
        EXPECT_EQ(stats.error().code, "invalid_filter");
        EXPECT_EQ(stats.error().message.rfind("bin_width", 0), 0u);
    }
    ObjectFilter inverted;
    inverted.height_min_m = 1;
    inverted.height_max_m = 0;
    EXPECT_EQ(store.statistics(inverted, 0.01).error().code, "invalid_filter");
}

}  // namespace
}  // namespace armd::store::testing
