// Three cells sorting into one broker while the broker is stopped (SIGTERM: it saves its
// sessions, docs/fleet.md "Limits") and started twice and one armd is killed with SIGKILL and
// started again: a plant's consumer that drops repeats by
// (cell, id) ends with exactly the rows of the three databases, none missing, and the retained
// `online` and `status` of every cell are right at the end.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <set>

#include "broker.hpp"
#include "serve_process.hpp"
#include "subscriber.hpp"

namespace armd::mqtt::test {
namespace {

using app::test::eventually;
using app::test::ServeProcess;
using nlohmann::json;
using namespace std::chrono_literals;

using Ledger = std::set<std::pair<std::string, std::int64_t>>;  // (cell, object id)

struct Cell {
    std::string name;
    std::unique_ptr<ServeProcess> process;
    std::string lease;
    std::int64_t job = 0;

    // The default scenario feeds 8 objects, fewer than the test sorts: this one feeds on.
    static std::filesystem::path scenario(const Broker& broker) {
        auto document = json::parse(std::ifstream(ARMD_CONFIG_DIR "/scenarios/default.json"));
        document["feed"]["count"] = 500;
        document["feed"]["delay_ms"] = 1000;
        const auto file = broker.dir() / "endless-feed.json";
        std::ofstream(file) << document.dump();
        return file;
    }
    std::vector<std::string> args(const Broker& broker) const {
        return {"--mqtt", broker.url(), "--mqtt-user", "cell", "--mqtt-password-file",
                broker.password_file("cell").string(), "--cell", name, "--scenario", scenario(broker).string(),
                // Three simulators at the suite's 20x fall behind on two cores and the board stops answering in time.
                "--time-factor", "5"};
    }
    void start(const Broker& broker, std::optional<std::filesystem::path> dir = {}) {
        process = std::make_unique<ServeProcess>(args(broker), dir);
        lease = process->take_lease();
    }
    void sort(int count) {
        const auto started = process->post("/api/jobs", {{"mode", 2}, {"count", count}}, lease);
        ASSERT_EQ(started.status, 201) << name << ": " << started.body;
        job = started.json()["id"].get<std::int64_t>();
    }
    std::string job_status() const { return process->get("/api/jobs/" + std::to_string(job)).json().value("status", ""); }
    void stop_sorting() const { (void)process->post("/api/jobs/" + std::to_string(job) + "/stop", nullptr, lease); }
    std::int64_t recorded() const { return process->get("/api/objects?limit=0").json().value("total", std::int64_t{0}); }
    // Every row of its database, through its API.
    std::set<std::int64_t> rows() const {
        std::set<std::int64_t> ids;
        const auto page = process->get("/api/objects?limit=500");
        EXPECT_EQ(page.status, 200) << name << ": " << page.body;
        const auto body = page.json();  // named: a range-for over a member of a temporary would dangle
        for (const auto& row : body["rows"]) ids.insert(row["id"].get<std::int64_t>());
        return ids;
    }
};

Ledger ledger_of(const std::vector<Message>& messages, std::size_t& duplicates) {
    Ledger ledger;
    duplicates = 0;
    for (const auto& m : messages) {
        const json message = json::parse(m.payload, nullptr, false);
        if (!message.is_object() || !message.contains("object")) continue;
        if (!ledger.emplace(message["cell"].get<std::string>(), message["object"]["id"].get<std::int64_t>()).second) ++duplicates;
    }
    return ledger;
}

TEST(MqttFleet, EveryObjectOfThreeCellsArrivesOnceThroughOutagesAndACrash) {
    Broker broker;
    Subscriber plant(broker.port(), "plant-ledger", "consumer", true);
    ASSERT_EQ(plant.wait_connected(), 0);
    plant.subscribe("armd/+/objects");
    std::vector<Cell> cells(3);
    for (std::size_t i = 0; i < cells.size(); ++i) {
        cells[i].name = "cell-" + std::string(1, static_cast<char>('a' + i));
        cells[i].start(broker);
        cells[i].sort(200);  // more than the test waits for: the jobs are stopped at its end
    }
    const auto sorted_at_least = [&](std::int64_t n) {
        return eventually([&] { return cells[0].recorded() + cells[1].recorded() + cells[2].recorded() >= n; }, 180s);
    };

    const auto total = [&] { return cells[0].recorded() + cells[1].recorded() + cells[2].recorded(); };
    for (int outage = 0; outage < 2; ++outage) {
        ASSERT_TRUE(sorted_at_least(total() + 3)) << "the cells do not sort";
        broker.stop();
        ASSERT_TRUE(sorted_at_least(total() + 3)) << "the cells stopped sorting without the broker";
        broker.start();
    }

    // cell-b dies mid-job; started again on its own database, it sorts on.
    Cell& crashed = cells[1];
    crashed.process->keep_dir();
    const auto dir = crashed.process->dir();
    crashed.process->kill_hard();
    crashed.start(broker, dir);
    crashed.sort(200);
    ASSERT_TRUE(sorted_at_least(total() + 3)) << "the cells do not sort after the crash";

    for (auto& cell : cells) cell.stop_sorting();
    for (auto& cell : cells) {
        ASSERT_TRUE(eventually([&] {
            const auto status = cell.job_status();
            return status != "running" && status != "stopping" && status != "pausing" && status != "paused";
        }, 120s)) << cell.name << "'s job did not end";
    }
    Ledger expected;
    for (const auto& cell : cells) {
        for (const auto id : cell.rows()) expected.emplace(cell.name, id);
    }
    ASSERT_GE(expected.size(), 12u);
    std::size_t duplicates = 0;
    const bool complete = plant.wait_for([&](const std::vector<Message>& messages) {
        return ledger_of(messages, duplicates) == expected;
    }, 60s);
    const Ledger got = ledger_of(plant.messages(), duplicates);
    std::vector<std::pair<std::string, std::int64_t>> missing, extra;
    std::ranges::set_difference(expected, got, std::back_inserter(missing));
    std::ranges::set_difference(got, expected, std::back_inserter(extra));
    EXPECT_TRUE(complete) << missing.size() << " objects never arrived, " << extra.size() << " arrived that no database holds";
    std::cout << "[ fleet ] " << expected.size() << " objects, " << duplicates << " repeats dropped by the consumer\n";

    Subscriber late(broker.port(), "late", "consumer");
    ASSERT_EQ(late.wait_connected(), 0);
    late.subscribe("armd/+/online");
    late.subscribe("armd/+/status");
    for (const auto& cell : cells) {
        EXPECT_TRUE(late.wait_for([&](const std::vector<Message>& m) {
            return std::ranges::any_of(m, [&](const Message& x) { return x.topic == "armd/" + cell.name + "/online" && x.payload == "online"; });
        })) << cell.name << " is not retained online";
        EXPECT_TRUE(late.wait_for([&](const std::vector<Message>& m) {
            return std::ranges::any_of(m, [&](const Message& x) {
                if (x.topic != "armd/" + cell.name + "/status") return false;
                const json status = json::parse(x.payload, nullptr, false);
                return status.is_object() && status["mqtt"]["connected"] == true;
            });
        })) << cell.name << "'s retained status is wrong";
    }
}

}  // namespace
}  // namespace armd::mqtt::test
