#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "store_fixture.hpp"

namespace armd::store::testing {
namespace {

// A few hundred objects over two jobs, recorded in shuffled time order with repeated times
// and heights on and between millimetre bin edges, checked against a plain C++ filter.
class QueryTest : public StoreTest {
protected:
    void SetUp() override {
        store_.emplace(open_store());
        const Job jobs[] = {start_job(*store_, 2), start_job(*store_, 3)};
        std::mt19937 random(5);
        std::uniform_int_distribution<int> tenth_mm(0, 1200);
        std::uniform_int_distribution<int> second(0, 199);
        std::uniform_int_distribution<int> pick(0, 9);
        for (int i = 0; i < 400; ++i) {
            const double height_mm = tenth_mm(random) / 10.0;
            const int p = pick(random);
            const Outcome outcome = p == 0 ? Outcome::dropped
                                    : p == 1 ? Outcome::flagged
                                             : Outcome::placed;
            const HeightClass height_class = p == 1 ? HeightClass::unknown
                                             : height_mm < 38 ? HeightClass::short_object
                                                              : HeightClass::tall_object;
            SortedObject object =
                object_of(jobs[i % 2], second(random), height_mm, height_class, outcome);
            auto id = store_->record_object(object);
            ASSERT_TRUE(id.ok()) << id.error().message;
            object.id = *id;
            objects_.push_back(object);
        }
    }

    static bool matches(const ObjectFilter& f, const SortedObject& o) {
        const double mm = o.height_m * 1000;
        return (!f.from || o.time >= *f.from) && (!f.to || o.time < *f.to) &&
               (!f.height_class || o.height_class == *f.height_class) &&
               (!f.mode || o.mode == *f.mode) && (!f.job_id || o.job_id == *f.job_id) &&
               (!f.height_min_m || mm >= *f.height_min_m * 1000) &&
               (!f.height_max_m || mm <= *f.height_max_m * 1000) &&
               (!f.outcome || o.outcome == *f.outcome);
    }

    std::vector<std::int64_t> expected_ids(const ObjectFilter& filter, Ordering order) const {
        std::vector<SortedObject> rows;
        std::copy_if(objects_.begin(), objects_.end(), std::back_inserter(rows),
                     [&](const SortedObject& o) { return matches(filter, o); });
        auto key = [&](const SortedObject& o) {
            return std::pair{order.field == OrderField::time
                                 ? static_cast<double>(o.time.time_since_epoch().count())
                                 : o.height_m * 1000,
                             o.id};
        };
        std::sort(rows.begin(), rows.end(), [&](const SortedObject& a, const SortedObject& b) {
            return order.direction == Direction::ascending ? key(a) < key(b) : key(b) < key(a);
        });
        std::vector<std::int64_t> ids;
        for (const auto& row : rows) ids.push_back(row.id);
        return ids;
    }

    static std::vector<std::int64_t> ids_of(const ObjectPage& page) {
        std::vector<std::int64_t> ids;
        for (const auto& row : page.rows) ids.push_back(row.id);
        return ids;
    }

    // Every combination of the filter's fields, each either absent or set to a fixed value.
    static std::vector<ObjectFilter> filter_combinations() {
        std::vector<ObjectFilter> filters;
        for (int bits = 0; bits < (1 << 7); ++bits) {
            ObjectFilter f;
            if (bits & 1) f.from = at_seconds(37);
            if (bits & 2) f.to = at_seconds(151);
            if (bits & 4) f.height_class = HeightClass::tall_object;
            if (bits & 8) f.mode = 3;
            if (bits & 16) f.height_min_m = 0.0405;  // between bin edges
            if (bits & 32) f.height_max_m = 0.097;   // on a bin edge
            if (bits & 64) f.outcome = Outcome::placed;
            filters.push_back(f);
        }
        ObjectFilter job_only;
        job_only.job_id = 2;
        filters.push_back(job_only);
        ObjectFilter job_and_more = filters[127];
        job_and_more.job_id = 2;
        filters.push_back(job_and_more);
        return filters;
    }

    std::optional<Store> store_;
    std::vector<SortedObject> objects_;
};

TEST_F(QueryTest, EveryFilterCombinationMatchesAPlainFilter) {
    for (const ObjectFilter& filter : filter_combinations()) {
        ObjectQuery query{filter, {}, max_page_limit, 0};
        auto page = store_->query_objects(query);
        ASSERT_TRUE(page.ok()) << page.error().message;
        const auto expected = expected_ids(filter, query.order);
        EXPECT_EQ(ids_of(*page), expected);
        EXPECT_EQ(page->total, static_cast<std::int64_t>(expected.size()));
    }
}

TEST_F(QueryTest, HeightRangesOnAndAcrossBinEdges) {
    const std::pair<double, double> ranges_mm[] = {
        {40, 40}, {40, 41}, {40.05, 40.95}, {39.9, 40.1}, {0, 120}, {-5, 3}, {55.5, 55.5},
        {12, 13}, {12.3, 80.7}, {119.9, 500}};
    for (const auto& [min_mm, max_mm] : ranges_mm) {
        ObjectFilter filter;
        filter.height_min_m = min_mm / 1000;
        filter.height_max_m = max_mm / 1000;
        auto page = store_->query_objects({filter, {}, 0, 0});
        ASSERT_TRUE(page.ok());
        EXPECT_EQ(page->total, static_cast<std::int64_t>(expected_ids(filter, {}).size()))
            << min_mm << ".." << max_mm;
    }
}

TEST_F(QueryTest, TimeRangesIncludeFromAndExcludeTo) {
    for (double from : {0.0, 10.0, 99.0, 199.0}) {
        for (double width : {0.0, 1.0, 50.0, 500.0}) {
            ObjectFilter filter;
            filter.from = at_seconds(from);
            filter.to = at_seconds(from + width);
            auto page = store_->query_objects({filter, {}, 0, 0});
            ASSERT_TRUE(page.ok());
            EXPECT_EQ(page->total, static_cast<std::int64_t>(expected_ids(filter, {}).size()));
        }
    }
}

TEST_F(QueryTest, OrderingByEachFieldAndDirection) {
    ObjectFilter filter;
    filter.height_class = HeightClass::short_object;
    for (OrderField field : {OrderField::time, OrderField::height}) {
        for (Direction direction : {Direction::ascending, Direction::descending}) {
            const Ordering order{field, direction};
            auto page = store_->query_objects({filter, order, max_page_limit, 0});
            ASSERT_TRUE(page.ok());
            EXPECT_EQ(ids_of(*page), expected_ids(filter, order));
        }
    }
}

TEST_F(QueryTest, PagesTileTheResultWithTheSameTotal) {
    ObjectFilter filter;
    filter.outcome = Outcome::placed;
    const Ordering order{OrderField::height, Direction::ascending};
    const auto expected = expected_ids(filter, order);
    std::vector<std::int64_t> paged;
    for (std::int64_t offset = 0; offset < static_cast<std::int64_t>(expected.size()) + 7;
         offset += 7) {
        auto page = store_->query_objects({filter, order, 7, offset});
        ASSERT_TRUE(page.ok());
        EXPECT_EQ(page->total, static_cast<std::int64_t>(expected.size()));
        const auto ids = ids_of(*page);
        paged.insert(paged.end(), ids.begin(), ids.end());
    }
    EXPECT_EQ(paged, expected);
}

TEST_F(QueryTest, TotalStaysRightAsObjectsArrive) {
    ObjectFilter filter;
    filter.from = at_seconds(50);
    filter.to = at_seconds(60);
    filter.height_min_m = 0.010;
    const std::int64_t before = store_->query_objects({filter, {}, 0, 0})->total;
    const Job job = *store_->get_job(1);
    // Earlier than objects already in the same cell, so their ranks must move.
    ASSERT_TRUE(store_->record_object(object_of(job, 55, 20.2)).ok());
    ASSERT_TRUE(store_->record_object(object_of(job, 0.5, 20.2)).ok());
    EXPECT_EQ(store_->query_objects({filter, {}, 0, 0})->total, before + 1);
    auto all = store_->query_objects({});
    EXPECT_EQ(all->total, 402);
}

TEST_F(QueryTest, InvalidFiltersNameTheField) {
    auto error_of = [&](const ObjectQuery& query) {
        auto page = store_->query_objects(query);
        EXPECT_FALSE(page.ok());
        EXPECT_EQ(page.error().code, "invalid_filter");
        return page.error().message;
    };
    EXPECT_EQ(error_of({{}, {}, -1, 0}).rfind("limit", 0), 0u);
    EXPECT_EQ(error_of({{}, {}, max_page_limit + 1, 0}).rfind("limit", 0), 0u);
    EXPECT_EQ(error_of({{}, {}, 10, -5}).rfind("offset", 0), 0u);
    ObjectFilter inverted_time;
    inverted_time.from = at_seconds(10);
    inverted_time.to = at_seconds(9);
    EXPECT_EQ(error_of({inverted_time, {}, 50, 0}).rfind("time", 0), 0u);
    ObjectFilter inverted_height;
    inverted_height.height_min_m = 0.05;
    inverted_height.height_max_m = 0.04;
    EXPECT_EQ(error_of({inverted_height, {}, 50, 0}).rfind("height", 0), 0u);
    ObjectFilter bad_mode;
    bad_mode.mode = 0;
    EXPECT_EQ(error_of({bad_mode, {}, 50, 0}).rfind("mode", 0), 0u);
    ObjectFilter infinite;
    infinite.height_max_m = std::numeric_limits<double>::infinity();
    EXPECT_EQ(error_of({infinite, {}, 50, 0}).rfind("height_max", 0), 0u);

    auto bad_order = parse_ordering("weight", "asc");
    ASSERT_FALSE(bad_order.ok());
    EXPECT_EQ(bad_order.error().code, "invalid_filter");
    EXPECT_EQ(bad_order.error().message.rfind("order", 0), 0u);
    EXPECT_EQ(parse_ordering("time", "sideways").error().message.rfind("direction", 0), 0u);
    auto good = parse_ordering("height", "asc");
    ASSERT_TRUE(good.ok());
    EXPECT_EQ(good->field, OrderField::height);
    EXPECT_EQ(good->direction, Direction::ascending);
}

std::vector<std::string> plan_of(Database& db, const std::string& sql) {
    auto explain = db.prepare("EXPLAIN QUERY PLAN " + sql);
    EXPECT_TRUE(explain.ok()) << sql;
    std::vector<std::string> lines;
    while (*explain->step()) lines.push_back(explain->column_text(3));
    return lines;
}

// Every step of the plan reads through an index: no bare table scan, no sort of all matches.
// Sorting the rows of one time or height value by id ("RIGHT PART OF ORDER BY") is fine: it
// streams, a group at a time.
void expect_indexed(Database& db, const std::string& sql, const std::string& index) {
    const auto plan = plan_of(db, sql);
    bool uses_index = false;
    for (const auto& line : plan) {
        EXPECT_NE(line, "SCAN objects") << sql;
        EXPECT_NE(line, "USE TEMP B-TREE FOR ORDER BY") << sql;
        if (line.find("INDEX " + index) != std::string::npos) uses_index = true;
    }
    EXPECT_TRUE(uses_index) << sql << " does not use " << index;
}

TEST_F(QueryTest, FilteredQueriesUseIndexes) {
    Database& db = store_->database();
    const std::string select = "SELECT * FROM objects ";
    expect_indexed(db, select + "WHERE time_us >= 1 AND time_us < 9 ORDER BY time_us DESC, id DESC",
                   "objects_time");
    expect_indexed(db, select + "WHERE job_id = 2 ORDER BY time_us DESC, id DESC", "objects_job");
    expect_indexed(db,
                   select + "WHERE class = 'tall' AND time_us >= 1 AND time_us < 9 "
                            "AND +height_mm >= 50 ORDER BY time_us DESC, id DESC",
                   "objects_class_time");
    expect_indexed(db, select + "WHERE height_mm >= 40 AND height_mm <= 41 AND +time_us < 9 "
                                "ORDER BY height_mm ASC, id ASC",
                   "objects_height");
    expect_indexed(db, select + "WHERE class = 'short' ORDER BY height_mm DESC, id DESC",
                   "objects_class_height");
    expect_indexed(db,
                   "SELECT (SELECT o.cell_rank FROM objects o WHERE o.mode = c.mode "
                   "AND o.class = c.class AND o.outcome = c.outcome AND "
                   "o.height_bin = c.height_bin AND o.time_us < 5 "
                   "ORDER BY o.time_us DESC, o.cell_rank DESC LIMIT 1) FROM object_cells c",
                   "objects_cell");
}

}  // namespace
}  // namespace armd::store::testing
