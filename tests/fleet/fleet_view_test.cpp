// The plant view's model from messages alone: which message wins, repeats dropped by
// (cell, object id), the rate's 60 s window, what it refuses and what it ignores.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "fleet/fleet_view.hpp"

namespace armd::fleet {
namespace {

using nlohmann::json;
using namespace std::chrono_literals;

// A clock the test moves: the view has none of its own.
struct Clock {
    Instant at{std::chrono::steady_clock::time_point{} + 1000s, std::chrono::system_clock::time_point{} + 1000s};
    void advance(std::chrono::seconds by) {
        at.steady += by;
        at.wall += by;
    }
};

json job(std::int64_t id, const std::string& status) {
    return {{"id", id}, {"mode", 2}, {"status", status}, {"message", ""}, {"count", 5}, {"until_empty_s", nullptr},
            {"counts", {{"short", 0}, {"tall", 0}, {"flagged", 0}, {"dropped", 0}, {"sorted", 0}}},
            {"started_at", "2024-05-01T12:00:00.000Z"}, {"ended_at", nullptr}};
}

json status(const std::string& link, const json& current_job, const std::string& page_url) {
    return {{"link", {{"state", link}, {"url", "sim://"}, {"message", ""}}},
            {"job", current_job},
            {"mqtt", {{"cell", "cell-a"}, {"page_url", page_url}, {"connected", true}}}};
}

json object_message(const std::string& cell, std::int64_t id) {
    return {{"cell", cell}, {"object", {{"id", id}, {"class", "tall"}, {"outcome", "placed"}}}};
}

class FleetModel : public ::testing::Test {
protected:
    void give(const std::string& topic, const std::string& payload) {
        const auto applied = view.apply(topic, payload, clock.at);
        ASSERT_TRUE(applied) << topic << ": " << applied.error().message;
    }
    void give(const std::string& topic, const char* payload) { give(topic, std::string(payload)); }
    void give(const std::string& topic, const json& payload) { give(topic, payload.dump()); }
    void object(const std::string& cell, std::int64_t id) { give("armd/" + cell + "/objects", object_message(cell, id)); }
    std::vector<CellRow> rows() const { return view.rows(clock.at.steady); }
    CellRow row(const std::string& cell) const {
        for (const auto& r : rows())
            if (r.cell == cell) return r;
        ADD_FAILURE() << "no row for " << cell;
        return {};
    }

    FleetView view{"armd"};
    Clock clock;
};

TEST_F(FleetModel, SubscribesToEveryCellsTopicsItReads) {
    EXPECT_EQ(view.subscriptions(), (std::vector<std::string>{"armd/+/online", "armd/+/status", "armd/+/job",
                                                              "armd/+/counts", "armd/+/objects"}));
}

TEST_F(FleetModel, ACellIsMadeFromItsRetainedTopics) {
    give("armd/cell-a/online", "online");
    give("armd/cell-a/status", status("ready", job(7, "running"), "http://cell-a:8080/"));
    give("armd/cell-a/counts", json{{"short", 3}, {"tall", 4}, {"flagged", 1}, {"dropped", 2}, {"sorted", 7}});

    const CellRow a = row("cell-a");
    EXPECT_EQ(a.presence, Presence::online);
    EXPECT_EQ(a.link, "ready");
    ASSERT_TRUE(a.job);
    EXPECT_EQ(a.job->id, 7);
    EXPECT_EQ(a.job->mode, 2);
    EXPECT_EQ(a.job->status, "running");
    EXPECT_EQ(a.page_url, "http://cell-a:8080/");
    EXPECT_EQ(a.counts, (Counts{3, 4, 1, 2, 7}));
    EXPECT_EQ(a.objects_per_minute, 0);
    EXPECT_EQ(a.last_seen, clock.at.wall);
}

TEST_F(FleetModel, WhatHasNotArrivedIsUnknownNotZero) {
    give("armd/cell-a/online", "offline");
    const CellRow a = row("cell-a");
    EXPECT_EQ(a.presence, Presence::offline);
    EXPECT_FALSE(a.link);
    EXPECT_FALSE(a.job);
    EXPECT_FALSE(a.counts);
    EXPECT_FALSE(a.page_url);

    give("armd/cell-b/counts", json{{"short", 0}, {"tall", 0}, {"flagged", 0}, {"dropped", 0}, {"sorted", 0}});
    EXPECT_EQ(row("cell-b").presence, Presence::unknown);
}

TEST_F(FleetModel, TheLatestOfStatusAndJobWins) {
    give("armd/cell-a/status", status("ready", job(7, "running"), "http://a/"));
    give("armd/cell-a/job", job(7, "completed"));
    EXPECT_EQ(row("cell-a").job->status, "completed");

    json with_step = job(8, "running");
    with_step["step"] = "picking";
    give("armd/cell-a/status", status("ready", with_step, "http://a/"));
    EXPECT_EQ(row("cell-a").job->id, 8);
    EXPECT_EQ(row("cell-a").job->step, "picking");

    give("armd/cell-a/status", status("fault", nullptr, "http://a/"));
    EXPECT_EQ(row("cell-a").link, "fault");
    EXPECT_FALSE(row("cell-a").job) << "a status without a job means the cell has none";
}

TEST_F(FleetModel, RepeatsAreDroppedByCellAndObjectId) {
    object("cell-a", 1);
    object("cell-a", 2);
    object("cell-a", 1);  // sent again after a reconnection
    object("cell-a", 2);
    object("cell-b", 1);  // another cell's row 1 is another object
    EXPECT_EQ(row("cell-a").objects_per_minute, 2);
    EXPECT_EQ(row("cell-b").objects_per_minute, 1);
}

TEST_F(FleetModel, TheRateCountsTheLastSixtySecondsByArrival) {
    object("cell-a", 1);
    clock.advance(30s);
    object("cell-a", 2);
    object("cell-a", 3);
    clock.advance(29s);
    EXPECT_EQ(row("cell-a").objects_per_minute, 3);
    clock.advance(2s);
    EXPECT_EQ(row("cell-a").objects_per_minute, 2) << "the first object left the window";
    clock.advance(30s);
    EXPECT_EQ(row("cell-a").objects_per_minute, 0);
    object("cell-a", 2);
    EXPECT_EQ(row("cell-a").objects_per_minute, 0) << "a repeat long after is still a repeat";
}

TEST_F(FleetModel, RemembersTheLatestObjectsOfACellOnly) {
    for (std::int64_t id = 1; id <= static_cast<std::int64_t>(FleetView::kRememberedObjects) + 1; ++id) object("cell-a", id);
    clock.advance(61s);
    object("cell-a", static_cast<std::int64_t>(FleetView::kRememberedObjects) + 1);
    EXPECT_EQ(row("cell-a").objects_per_minute, 0) << "the latest is remembered";
    object("cell-a", 1);
    EXPECT_EQ(row("cell-a").objects_per_minute, 1) << "the oldest was forgotten";
}

TEST_F(FleetModel, ABadMessageIsRefusedNamingItsTopicAndChangesNothing) {
    const std::vector<std::pair<std::string, std::string>> bad = {
        {"armd/cell-a/online", "maybe"},
        {"armd/cell-a/status", "{not json"},
        {"armd/cell-a/status", json{{"link", "ready"}}.dump()},
        {"armd/cell-a/job", json{{"id", "7"}, {"mode", 2}, {"status", "running"}}.dump()},
        {"armd/cell-a/counts", json{{"short", 1}}.dump()},
        {"armd/cell-a/objects", json{{"cell", "cell-a"}, {"object", {{"id", 1.5}}}}.dump()},
        {"armd/cell-a/objects", object_message("cell-b", 1).dump()},
    };
    for (const auto& [topic, payload] : bad) {
        const auto applied = view.apply(topic, payload, clock.at);
        ASSERT_FALSE(applied) << topic << " " << payload;
        EXPECT_EQ(applied.error().code, "bad_message");
        EXPECT_NE(applied.error().message.find(topic), std::string::npos) << applied.error().message;
    }
    EXPECT_TRUE(rows().empty());
}

TEST_F(FleetModel, TopicsItDoesNotReadAndEmptyPayloadsChangeNothing) {
    give("armd/cell-a/api/response/plant", json{{"id", 1}});
    give("armd/cell-a/ir", json{{"raw", 300}});
    give("other/cell-a/online", "online");
    give("armdx/cell-a/online", "online");
    give("armd/online", "online");
    give("armd/fleet/armd-fleet-host-1/online", "");
    give("armd/cell-a/status", "");  // a retained message being cleared
    EXPECT_TRUE(rows().empty());
}

TEST_F(FleetModel, APrefixMaySpanLevels) {
    FleetView line{"plant/line3"};
    ASSERT_TRUE(line.apply("plant/line3/cell-a/online", "online", clock.at));
    ASSERT_TRUE(line.apply("plant/cell-a/online", "online", clock.at));
    const auto rows = line.rows(clock.at.steady);
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0].cell, "cell-a");
    EXPECT_EQ(line.subscriptions().front(), "plant/line3/+/online");
}

TEST_F(FleetModel, RowsAreInCellOrderAndRememberWhenLastSeen) {
    give("armd/cell-c/online", "online");
    give("armd/cell-a/online", "online");
    clock.advance(5s);
    give("armd/cell-b/online", "offline");
    const auto all = rows();
    ASSERT_EQ(all.size(), 3u);
    EXPECT_EQ(all[0].cell, "cell-a");
    EXPECT_EQ(all[1].cell, "cell-b");
    EXPECT_EQ(all[2].cell, "cell-c");
    EXPECT_EQ(all[1].last_seen - all[0].last_seen, 5s);
}

}  // namespace
}  // namespace armd::fleet
