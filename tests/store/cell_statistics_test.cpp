// Statistics from the cells against the same figures from a scan of the rows, on a seeded
// history with every mode, class and outcome, heights across many bins and objects recorded out
// of time order (a clock stepped back), for filters the cells answer whole and in part.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "store/statistics.hpp"
#include "store_fixture.hpp"

namespace armd::store::testing {
namespace {

class CellStatisticsTest : public StoreTest {
protected:
    void SetUp() override {
        store_.emplace(open_store());
        std::mt19937_64 random(15);
        std::uniform_real_distribution<double> height(-3.0, 140.0);
        std::uniform_real_distribution<double> time(0, 86'400);
        std::uniform_int_distribution<int> pick(0, 2);
        std::vector<Job> jobs;
        for (int mode = 1; mode <= 3; ++mode) jobs.push_back(start_job(*store_, mode));
        constexpr HeightClass classes[] = {HeightClass::short_object, HeightClass::tall_object, HeightClass::unknown};
        constexpr Outcome outcomes[] = {Outcome::placed, Outcome::dropped, Outcome::flagged};
        std::vector<SortedObject> objects;
        for (int i = 0; i < 3000; ++i) {
            // Mostly in time order, one in ten from earlier, as after a clock stepped back.
            const double t = i % 10 == 9 ? time(random) : i * 30.0;
            objects.push_back(object_of(jobs[static_cast<std::size_t>(pick(random))], t, height(random),
                                        classes[pick(random)], outcomes[pick(random)]));
        }
        // A few objects share a time, and a few a height, as a burst of the same part would.
        objects[100].time = objects[99].time;
        objects[200].height_m = objects[201].height_m;
        ASSERT_TRUE(store_->record_objects(objects).ok());
    }

    void expect_same(const ObjectFilter& filter, double bin_width_m) {
        SCOPED_TRACE(::testing::Message() << "bin " << bin_width_m * 1000 << " mm");
        auto cells = statistics(store_->database(), filter, bin_width_m);
        auto rows = statistics_from_rows(store_->database(), filter, bin_width_m);
        ASSERT_TRUE(cells.ok()) << cells.error().message;
        ASSERT_TRUE(rows.ok()) << rows.error().message;
        EXPECT_EQ(cells->total, rows->total);
        ASSERT_EQ(cells->classes.size(), rows->classes.size());
        for (std::size_t i = 0; i < rows->classes.size(); ++i) {
            EXPECT_EQ(cells->classes[i].count, rows->classes[i].count);
            EXPECT_NEAR(cells->classes[i].mean_height_m, rows->classes[i].mean_height_m, 1e-12);
            EXPECT_NEAR(cells->classes[i].stddev_height_m, rows->classes[i].stddev_height_m, 1e-9);
        }
        ASSERT_EQ(cells->outcomes.size(), rows->outcomes.size());
        for (std::size_t i = 0; i < rows->outcomes.size(); ++i) {
            EXPECT_EQ(cells->outcomes[i].count, rows->outcomes[i].count);
        }
        ASSERT_EQ(cells->histogram.size(), rows->histogram.size());
        for (std::size_t i = 0; i < rows->histogram.size(); ++i) {
            EXPECT_DOUBLE_EQ(cells->histogram[i].lower_m, rows->histogram[i].lower_m);
            EXPECT_EQ(cells->histogram[i].count, rows->histogram[i].count) << "bin " << i;
        }
        EXPECT_EQ(cells->first, rows->first);
        EXPECT_EQ(cells->last, rows->last);
        ASSERT_EQ(cells->objects_per_minute.has_value(), rows->objects_per_minute.has_value());
        if (rows->objects_per_minute) {
            EXPECT_NEAR(*cells->objects_per_minute, *rows->objects_per_minute, 1e-9);
        }
    }

    void expect_same(const ObjectFilter& filter) {
        for (double bin_mm : {1.0, 5.0, 7.0, 10.0}) expect_same(filter, bin_mm / 1000);
    }

    std::optional<Store> store_;
};

TEST_F(CellStatisticsTest, NoFilterMatchesTheRows) { expect_same({}); }

TEST_F(CellStatisticsTest, TimeWindowMatchesTheRows) {
    ObjectFilter filter;
    filter.from = at_seconds(20'000.5);
    filter.to = at_seconds(61'000);
    expect_same(filter);
}

TEST_F(CellStatisticsTest, HeightBoundsInsideBinsMatchTheRows) {
    ObjectFilter filter;
    filter.height_min_m = 0.0305;
    filter.height_max_m = 0.0907;
    expect_same(filter);
    filter.from = at_seconds(5'000);
    expect_same(filter);
}

TEST_F(CellStatisticsTest, WholeMillimetreBoundsMatchTheRows) {
    ObjectFilter filter;
    filter.height_min_m = 0.040;
    filter.height_max_m = 0.080;
    expect_same(filter);
}

TEST_F(CellStatisticsTest, ClassModeAndOutcomeMatchTheRows) {
    ObjectFilter filter;
    filter.height_class = HeightClass::tall_object;
    expect_same(filter);
    filter.outcome = Outcome::dropped;
    expect_same(filter);
    filter.mode = 3;
    filter.to = at_seconds(50'000);
    filter.height_max_m = 0.1002;
    expect_same(filter);
}

TEST_F(CellStatisticsTest, AnEmptyWindowHasNoFigures) {
    ObjectFilter filter;
    filter.from = at_seconds(1e7);
    auto stats = statistics(store_->database(), filter, 0.005);
    ASSERT_TRUE(stats.ok()) << stats.error().message;
    EXPECT_EQ(stats->total, 0);
    EXPECT_TRUE(stats->histogram.empty());
    EXPECT_FALSE(stats->first);
    expect_same(filter);
}

// The sums the inserts kept, out-of-order ones included, are those the migration computes.
TEST_F(CellStatisticsTest, StoredSumsAreTheMigrationsRunningSums) {
    auto select = store_->database().prepare(
        "SELECT count(*) FROM (SELECT cell_height_sum AS kept, sum(height_mm) OVER cell AS computed,"
        " cell_height_sq_sum AS kept_sq, sum(height_mm * height_mm) OVER cell AS computed_sq FROM objects"
        " WINDOW cell AS (PARTITION BY mode, class, outcome, height_bin ORDER BY cell_rank"
        " ROWS BETWEEN UNBOUNDED PRECEDING AND CURRENT ROW))"
        " WHERE abs(kept - computed) > 1e-6 OR abs(kept_sq - computed_sq) > 1e-3");
    ASSERT_TRUE(select.ok()) << select.error().message;
    ASSERT_TRUE(*select->step());
    EXPECT_EQ(select->column_int64(0), 0);
}

}  // namespace
}  // namespace armd::store::testing
