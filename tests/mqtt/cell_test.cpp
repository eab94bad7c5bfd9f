// One `armd serve --sim` publishing to a real mosquitto (tests/mqtt/broker.hpp): its retained
// topics and Home Assistant's discovery, every sorted object as stored, the API saying how the
// link is, requests over MQTT under the HTTP rules, the broker's ACL, the will.
#include <gtest/gtest.h>

#include <algorithm>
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

std::vector<std::string> cell_args(const Broker& broker, const std::string& cell) {
    return {"--mqtt", broker.url(), "--mqtt-user", "cell", "--mqtt-password-file", broker.password_file("cell").string(),
            "--cell", cell};
}

json parsed(const Message& m) { return json::parse(m.payload, nullptr, false); }

bool has_payload(const std::vector<Message>& messages, const std::string& topic, const std::string& payload) {
    return std::ranges::any_of(messages, [&](const Message& m) { return m.topic == topic && m.payload == payload; });
}

std::vector<json> on_topic(const std::vector<Message>& messages, const std::string& topic) {
    std::vector<json> out;
    for (const auto& m : messages) {
        if (m.topic == topic) out.push_back(parsed(m));
    }
    return out;
}

// The response to request `id` on the plant's response topic, waited for.
std::optional<json> response(Subscriber& plant, const std::string& cell, const json& id, std::chrono::seconds deadline = 20s) {
    const std::string topic = "armd/" + cell + "/api/response/plant";
    std::optional<json> found;
    plant.wait_for([&](const std::vector<Message>& messages) {
        for (const auto& m : messages) {
            if (m.topic != topic) continue;
            const json r = parsed(m);
            if (r.is_object() && r["id"] == id) {
                found = r;
                return true;
            }
        }
        return false;
    }, deadline);
    return found;
}

class MqttCell : public ::testing::Test {
protected:
    void SetUp() override {
        cell_ = std::make_unique<ServeProcess>(cell_args(broker_, "cell-a"));
        plant_ = std::make_unique<Subscriber>(broker_.port(), "plant", "consumer");
        ASSERT_EQ(plant_->wait_connected(), 0);
        plant_->subscribe("armd/#");
        plant_->subscribe("homeassistant/#");
    }
    void ask(const json& request) { ASSERT_TRUE(plant_->publish("armd/cell-a/api/request", request.dump())); }

    Broker broker_;
    std::unique_ptr<ServeProcess> cell_;
    std::unique_ptr<Subscriber> plant_;
};

TEST_F(MqttCell, RetainedTopicsAndDiscoveryDescribeTheCell) {
    ASSERT_TRUE(plant_->wait_for([](const std::vector<Message>& m) { return has_payload(m, "armd/cell-a/online", "online"); }));
    // The status follows the cell: the retained one may be older than the link's coming up.
    ASSERT_TRUE(plant_->wait_for([](const std::vector<Message>& m) {
        const auto statuses = on_topic(m, "armd/cell-a/status");
        return !statuses.empty() && statuses.back()["link"]["state"] == "ready";
    })) << "no status with the link ready";
    const json status = parsed(*plant_->latest("armd/cell-a/status"));
    EXPECT_EQ(status["mqtt"]["cell"], "cell-a");
    EXPECT_EQ(status["mqtt"]["connected"], true);
    Subscriber late(broker_.port(), "late", "viewer");
    ASSERT_EQ(late.wait_connected(), 0);
    late.subscribe("armd/cell-a/status");
    ASSERT_TRUE(late.wait_for([](const std::vector<Message>& m) { return !m.empty() && m.front().retained; }))
        << "a plant subscribing later must see the status at once, retained";

    const auto api = cell_->get("/api/status").json();
    EXPECT_EQ(api["mqtt"]["connected"], true);
    EXPECT_EQ(api["mqtt"]["broker"], broker_.url());
    EXPECT_TRUE(api["mqtt"]["last_error"].is_null());
    const auto metrics = cell_->get("/metrics").body;
    EXPECT_NE(metrics.find("\narmd_mqtt_connected 1\n"), std::string::npos) << metrics;
    EXPECT_NE(metrics.find("\narmd_mqtt_outbox_depth 0\n"), std::string::npos) << metrics;

    ASSERT_TRUE(plant_->wait_for([](const std::vector<Message>& messages) {
        return std::ranges::count_if(messages, [](const Message& m) { return m.topic.starts_with("homeassistant/sensor/armd_cell-a/"); }) >= 7;
    }));
    std::set<std::string> ids;
    for (const auto& m : plant_->messages()) {
        if (!m.topic.starts_with("homeassistant/sensor/armd_cell-a/")) continue;
        const json config = parsed(m);
        EXPECT_TRUE(m.retained) << m.topic;
        EXPECT_EQ(config["availability_topic"], "armd/cell-a/online") << m.topic;
        EXPECT_TRUE(config["state_topic"] == "armd/cell-a/status" || config["state_topic"] == "armd/cell-a/counts") << m.topic;
        ids.insert(config["unique_id"].get<std::string>());
    }
    EXPECT_TRUE(ids.contains("armd_cell-a_ir_distance"));
    EXPECT_TRUE(ids.contains("armd_cell-a_objects_tall"));
    EXPECT_TRUE(ids.contains("armd_cell-a_job_state"));
    EXPECT_TRUE(ids.contains("armd_cell-a_link_state"));
}

TEST_F(MqttCell, EverySortedObjectAndJobTransitionIsPublished) {
    const auto lease = cell_->take_lease();
    const auto started = cell_->post("/api/jobs", {{"mode", 2}, {"count", 3}}, lease);
    ASSERT_EQ(started.status, 201) << started.body;
    const auto job = started.json()["id"].get<std::int64_t>();
    ASSERT_TRUE(plant_->wait_for([&](const std::vector<Message>& m) {
        const auto jobs = on_topic(m, "armd/cell-a/job");
        return std::ranges::any_of(jobs, [&](const json& j) { return j["id"] == job && j["status"] == "completed"; });
    }, 120s)) << "the job's transitions were not all published";

    ASSERT_TRUE(plant_->wait_for([](const std::vector<Message>& m) { return on_topic(m, "armd/cell-a/objects").size() >= 3; }));
    const auto page = cell_->get("/api/objects?job=" + std::to_string(job) + "&order=asc").json();
    ASSERT_EQ(page["rows"].size(), 3u);
    const auto published = on_topic(plant_->messages(), "armd/cell-a/objects");
    for (const auto& row : page["rows"]) {
        const auto same = std::ranges::find_if(published, [&](const json& p) { return p["object"]["id"] == row["id"]; });
        ASSERT_NE(same, published.end()) << "object " << row["id"] << " never reached the broker";
        EXPECT_EQ((*same)["cell"], "cell-a");
        EXPECT_EQ((*same)["object"]["height_mm"], row["height_mm"]);
        EXPECT_EQ((*same)["object"]["class"], row["class"]);
    }
    ASSERT_TRUE(plant_->wait_for([](const std::vector<Message>& m) {
        const auto counts = on_topic(m, "armd/cell-a/counts");
        return !counts.empty() && counts.back()["sorted"].get<int>() + counts.back()["flagged"].get<int>() +
                                          counts.back()["dropped"].get<int>() == 3;
    }));
    EXPECT_TRUE(eventually([&] { return cell_->get("/api/status").json()["mqtt"]["outbox"]["depth"] == 0; }));
    EXPECT_GE(cell_->get("/api/status").json()["mqtt"]["outbox"]["delivered_total"].get<int>(), 3);
}

TEST_F(MqttCell, RequestsNeedTheTokenAndTheLeaseAsOverHttp) {
    ask({{"id", 1}, {"client", "plant"}, {"method", "GET"}, {"path", "/api/jobs"}});
    auto refused = response(*plant_, "cell-a", 1);
    ASSERT_TRUE(refused);
    EXPECT_EQ((*refused)["status"], 401);
    EXPECT_EQ((*refused)["error"]["code"], "unauthorized");

    ask({{"id", "with-token"}, {"client", "plant"}, {"method", "GET"}, {"path", "/api/jobs"}, {"token", cell_->token()}});
    auto listed = response(*plant_, "cell-a", "with-token");
    ASSERT_TRUE(listed);
    EXPECT_EQ((*listed)["status"], 200);
    EXPECT_TRUE((*listed)["result"].contains("rows"));

    const json start = {{"mode", 2}, {"count", 1}};
    ask({{"id", 2}, {"client", "plant"}, {"method", "POST"}, {"path", "/api/jobs"}, {"token", cell_->token()}, {"body", start}});
    auto no_lease = response(*plant_, "cell-a", 2);
    ASSERT_TRUE(no_lease);
    EXPECT_EQ((*no_lease)["error"]["code"], "lease_required");

    ask({{"id", 3}, {"client", "plant"}, {"method", "POST"}, {"path", "/api/lease"}, {"token", cell_->token()}});
    auto lease = response(*plant_, "cell-a", 3);
    ASSERT_TRUE(lease);
    ASSERT_EQ((*lease)["status"], 200) << lease->dump();
    const auto lease_id = (*lease)["result"]["lease_id"].get<std::string>();
    ask({{"id", 4}, {"client", "plant"}, {"method", "POST"}, {"path", "/api/jobs"}, {"token", cell_->token()},
         {"lease_id", lease_id}, {"body", start}});
    auto started = response(*plant_, "cell-a", 4);
    ASSERT_TRUE(started);
    EXPECT_EQ((*started)["status"], 201) << started->dump();
    const auto job = cell_->get("/api/jobs/" + std::to_string((*started)["result"]["id"].get<std::int64_t>())).json();
    EXPECT_EQ(job["mode"], 2) << "the job started over MQTT is not the cell's";

    ask({{"id", 5}, {"client", "plant"}, {"method", "POST"}, {"path", "/api/estop"}, {"token", cell_->token()}});
    auto stopped = response(*plant_, "cell-a", 5);
    ASSERT_TRUE(stopped);
    EXPECT_EQ((*stopped)["status"], 200) << stopped->dump();

    ask({{"id", 6}, {"client", "plant"}, {"method", "PATCH"}, {"path", "/api/jobs"}});
    auto bad = response(*plant_, "cell-a", 6);
    ASSERT_TRUE(bad);
    EXPECT_EQ((*bad)["status"], 400);
    EXPECT_EQ((*bad)["error"]["code"], "invalid_request");
    EXPECT_EQ((*bad)["error"]["field"], "method");
}

TEST_F(MqttCell, TheBrokerKeepsOthersOffTheRequestTopic) {
    Subscriber anonymous(broker_.port(), "anonymous", "");
    const auto refused = anonymous.wait_connected();
    ASSERT_TRUE(refused);
    EXPECT_NE(*refused, 0) << "the broker let an anonymous client in";

    // The viewer may read but not ask: the broker drops its request, so the consumer's, sent
    // after the viewer's was acknowledged, is the only one answered.
    Subscriber viewer(broker_.port(), "viewer", "viewer");
    ASSERT_EQ(viewer.wait_connected(), 0);
    const json asked = {{"id", "viewer"}, {"client", "plant"}, {"method", "GET"}, {"path", "/api/status"}, {"token", cell_->token()}};
    ASSERT_TRUE(viewer.publish("armd/cell-a/api/request", asked.dump()));
    ask({{"id", "consumer"}, {"client", "plant"}, {"method", "GET"}, {"path", "/api/status"}, {"token", cell_->token()}});
    ASSERT_TRUE(response(*plant_, "cell-a", "consumer"));
    for (const auto& m : on_topic(plant_->messages(), "armd/cell-a/api/response/plant")) EXPECT_NE(m["id"], "viewer");
}

TEST_F(MqttCell, TheWillSetsTheCellOfflineWhenArmdDies) {
    ASSERT_TRUE(plant_->wait_for([](const std::vector<Message>& m) { return has_payload(m, "armd/cell-a/online", "online"); }));
    cell_->kill_hard();
    ASSERT_TRUE(plant_->wait_for([](const std::vector<Message>& m) { return has_payload(m, "armd/cell-a/online", "offline"); }, 60s))
        << "the broker never published the will";
    Subscriber late(broker_.port(), "late", "consumer");
    ASSERT_EQ(late.wait_connected(), 0);
    late.subscribe("armd/cell-a/online");
    ASSERT_TRUE(late.wait_for([](const std::vector<Message>& m) { return has_payload(m, "armd/cell-a/online", "offline"); }))
        << "offline is not retained";
}

TEST_F(MqttCell, ACleanStopSaysOfflineToo) {
    ASSERT_TRUE(plant_->wait_for([](const std::vector<Message>& m) { return has_payload(m, "armd/cell-a/online", "online"); }));
    EXPECT_EQ(cell_->terminate(), 0);
    ASSERT_TRUE(plant_->wait_for([](const std::vector<Message>& m) { return has_payload(m, "armd/cell-a/online", "offline"); }));
}

TEST_F(MqttCell, ArmdSortsWhileTheBrokerIsAwayAndDeliversOnItsReturn) {
    Subscriber ledger(broker_.port(), "ledger", "consumer", true);
    ASSERT_EQ(ledger.wait_connected(), 0);
    ledger.subscribe("armd/+/objects");
    ASSERT_TRUE(ledger.publish("armd/cell-a/api/request", "{}"));  // the subscription is in place once this is acknowledged
    broker_.stop();
    ASSERT_TRUE(eventually([&] { return cell_->get("/api/status").json()["mqtt"]["connected"] == false; }));
    EXPECT_FALSE(cell_->get("/api/status").json()["mqtt"]["last_error"].is_null());

    const auto lease = cell_->take_lease();
    const auto started = cell_->post("/api/jobs", {{"mode", 2}, {"count", 2}}, lease);
    ASSERT_EQ(started.status, 201) << started.body;
    const auto job = started.json()["id"].get<std::int64_t>();
    ASSERT_TRUE(eventually([&] { return cell_->get("/api/jobs/" + std::to_string(job)).json()["status"] == "completed"; }, 120s));
    EXPECT_EQ(cell_->get("/api/status").json()["mqtt"]["outbox"]["depth"], 2);

    broker_.start();
    ASSERT_TRUE(ledger.wait_for([](const std::vector<Message>& m) { return on_topic(m, "armd/cell-a/objects").size() >= 2; }, 60s))
        << "the outbox did not drain after the broker came back";
    EXPECT_TRUE(eventually([&] { return cell_->get("/api/status").json()["mqtt"]["outbox"]["depth"] == 0; }));
}

TEST(MqttTls, ACellReachesAnMqttsBrokerThroughItsCaAndRefusesOneItCannotTrust) {
    Broker broker("armd", true);
    auto args = cell_args(broker, "tls-cell");
    args.insert(args.end(), {"--mqtt-ca", broker.ca_file().string()});
    ServeProcess trusting(args);
    EXPECT_TRUE(eventually([&] { return trusting.get("/api/status").json()["mqtt"]["connected"] == true; }))
        << trusting.get("/api/status").json()["mqtt"].dump();
    // The system's CAs do not know this broker's: the handshake fails, and the status says why.
    ServeProcess untrusting(cell_args(broker, "no-ca-cell"));
    EXPECT_TRUE(eventually([&] {
        const auto mqtt = untrusting.get("/api/status").json()["mqtt"];
        return mqtt["connected"] == false && mqtt["last_error"].is_string();
    }));
    EXPECT_EQ(untrusting.get("/api/status").json()["mqtt"]["connected"], false);
}

}  // namespace
}  // namespace armd::mqtt::test
