// The plant view's two renderings: the Fleet document (`--json`, GET /api/fleet, the `fleet`
// topic) and the terminal table.
#include <gtest/gtest.h>

#include "fleet/fleet_json.hpp"
#include "fleet/fleet_table.hpp"

namespace armd::fleet {
namespace {

using nlohmann::json;
using namespace std::chrono_literals;

Snapshot two_cells() {
    CellRow a;
    a.cell = "cell-a";
    a.presence = Presence::online;
    a.link = "ready";
    a.job = JobSummary{7, 2, "running", "picking"};
    a.objects_per_minute = 12;
    a.counts = Counts{3, 4, 1, 0, 7};
    a.page_url = "http://cell-a:8080/";
    a.last_seen = std::chrono::system_clock::time_point{} + 86400s + 3723s;
    CellRow b;
    b.cell = "cell-b";
    b.last_seen = a.last_seen;
    return {{"mqtt://broker:1883", true, std::nullopt}, {a, b}};
}

TEST(FleetDocument, SaysEveryFigureAndNullForWhatHasNotArrived) {
    const json document = snapshot_json(two_cells());
    EXPECT_EQ(document["broker"], (json{{"url", "mqtt://broker:1883"}, {"connected", true}, {"last_error", nullptr}}));
    ASSERT_EQ(document["cells"].size(), 2u);
    const json& a = document["cells"][0];
    EXPECT_EQ(a, (json{{"cell", "cell-a"},
                       {"online", true},
                       {"link", "ready"},
                       {"job", {{"id", 7}, {"mode", 2}, {"status", "running"}, {"step", "picking"}}},
                       {"objects_per_minute", 12},
                       {"counts", {{"short", 3}, {"tall", 4}, {"flagged", 1}, {"dropped", 0}, {"sorted", 7}}},
                       {"page_url", "http://cell-a:8080/"},
                       {"last_seen", "1970-01-02T01:02:03.000Z"}}));
    const json& b = document["cells"][1];
    for (const char* unknown : {"online", "link", "job", "counts", "page_url"}) EXPECT_TRUE(b[unknown].is_null()) << unknown;
    EXPECT_EQ(b["objects_per_minute"], 0);
}

TEST(FleetDocument, TheSchemaDeclaresEveryMemberTheWriterWrites) {
    api::Router router;
    add_fleet_schemas(router);
    const json document = snapshot_json(two_cells());
    const auto& schemas = router.schemas();
    for (const auto& [name, value] : document["cells"][0].items())
        EXPECT_TRUE(schemas.at("FleetCell")["properties"].contains(name)) << name;
    EXPECT_EQ(schemas.at("FleetCell")["required"].size(), document["cells"][0].size());
    for (const auto& [name, value] : document["cells"][0]["counts"].items())
        EXPECT_TRUE(schemas.at("Counts")["properties"].contains(name)) << name;
    for (const auto& [name, value] : document.items()) EXPECT_TRUE(schemas.at("Fleet")["properties"].contains(name)) << name;
}

TEST(FleetTable, OneLinePerCellUnderAHeader) {
    const std::string table = render_table(two_cells());
    std::vector<std::string> lines;
    for (std::size_t start = 0, end; (end = table.find('\n', start)) != std::string::npos; start = end + 1)
        lines.push_back(table.substr(start, end - start));
    ASSERT_EQ(lines.size(), 4u) << table;
    EXPECT_EQ(lines[0], "broker mqtt://broker:1883: connected");
    EXPECT_TRUE(lines[1].starts_with("cell    online  link   job")) << lines[1];
    for (const char* figure : {"cell-a", "online", "ready", "#7 running picking (mode 2)", "12", "01:02:03Z", "http://cell-a:8080/"})
        EXPECT_NE(lines[2].find(figure), std::string::npos) << figure << " in " << lines[2];
    EXPECT_TRUE(lines[3].starts_with("cell-b  ?       -      -")) << lines[3];
    EXPECT_EQ(lines[1].find("obj/min"), lines[2].find("12")) << "columns line up";
}

TEST(FleetTable, SaysWhyTheBrokerIsNotThereAndWhenNoCellIs) {
    const Snapshot nothing{{"mqtt://broker:1883", false, "Connection refused"}, {}};
    EXPECT_EQ(render_table(nothing), "broker mqtt://broker:1883: not connected (Connection refused)\nno cell has published yet\n");
}

}  // namespace
}  // namespace armd::fleet
