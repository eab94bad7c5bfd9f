// Every control route without a token, with a wrong one, from a foreign Origin, and without the
// lease; two clients contending for the lease; an estop from a client without it.
#include <algorithm>
#include <cctype>

#include "fixture.hpp"

namespace armd::app::test {
namespace {

using nlohmann::json;

struct ControlRoute {
    std::string method;
    std::string path;  // the pattern with every {parameter} as 1
    bool leased;       // control (needs the lease) rather than emergency
};

std::string upper(std::string text) {
    for (auto& c : text) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return text;
}

std::string concrete(const std::string& pattern) {
    std::string out;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] != '{') {
            out += pattern[i];
            continue;
        }
        out += '1';
        i = pattern.find('}', i);
    }
    return out;
}

// Every route the served document declares as control or emergency, so a new route is covered
// the moment it is registered.
std::vector<ControlRoute> control_routes(const ServeProcess& server) {
    const auto document = http(server.port(), "GET", "/api/openapi.json").json();
    std::vector<ControlRoute> routes;
    for (const auto& [pattern, operations] : document.at("paths").items()) {
        for (const auto& [method, operation] : operations.items()) {
            const std::string access = operation.value("x-armd-access", "");
            if (access == "control" || access == "emergency")
                routes.push_back({upper(method), concrete(pattern), access == "control"});
        }
    }
    return routes;
}

class Auth : public ServeSuite {
protected:
    // Each refused token from its own loopback address, so the auth throttle's slowdown for one
    // address does not turn the table into a test of the throttle.
    std::string next_source() { return "127.0.0." + std::to_string(10 + sources_++); }
    int sources_ = 0;
};

TEST_F(Auth, TheControlRoutesComeFromTheDocument) {
    const auto routes = control_routes(server());
    const auto has = [&](const std::string& method, const std::string& path) {
        return std::ranges::any_of(routes, [&](const ControlRoute& r) { return r.method == method && r.path == path; });
    };
    EXPECT_GE(routes.size(), 19u);
    EXPECT_TRUE(has("POST", "/api/jog"));
    EXPECT_TRUE(has("POST", "/api/estop"));
    EXPECT_TRUE(has("POST", "/api/jobs/1/abort"));
    EXPECT_FALSE(has("GET", "/api/status"));
}

TEST_F(Auth, EveryControlRouteRefusesAMissingOrWrongToken) {
    for (const auto& [method, path, leased] : control_routes(server())) {
        const auto none = http(server().port(), method, path, {{"Origin", server().origin()}}, "{}", next_source());
        EXPECT_EQ(none.status, 401) << method << ' ' << path;
        const auto wrong = http(server().port(), method, path,
                                {{"Origin", server().origin()}, {"X-Api-Key", std::string(64, '0')}}, "{}", next_source());
        EXPECT_EQ(wrong.status, 401) << method << ' ' << path;
    }
}

TEST_F(Auth, EveryControlRouteRefusesAForeignOrigin) {
    for (const auto& [method, path, leased] : control_routes(server())) {
        const auto reply = http(server().port(), method, path,
                                {{"Origin", "http://evil.example"}, {"X-Api-Key", server().token()}}, "{}");
        EXPECT_EQ(reply.status, 403) << method << ' ' << path;
    }
}

TEST_F(Auth, LeasedRoutesRefuseAClientWithoutTheLease) {
    for (const auto& [method, path, leased] : control_routes(server())) {
        if (!leased) continue;
        const auto reply = http(server().port(), method, path, server().auth(), "{}");
        EXPECT_EQ(reply.status, 409) << method << ' ' << path << ' ' << reply.body;
    }
}

TEST_F(Auth, ReadsNeedTheTokenUnlessConfiguredPublic) {
    EXPECT_EQ(http(server().port(), "GET", "/api/status", {}, {}, next_source()).status, 401);
    EXPECT_EQ(http(server().port(), "GET", "/api/openapi.json").status, 200);
}

TEST_F(Auth, TwoClientsContendForTheLease) {
    // This test's fixture holds the lease: a second client is refused it and cannot move the arm.
    const auto second = server().post("/api/lease");
    EXPECT_EQ(second.status, 409);
    const auto jog = server().post("/api/jog", {{"joint", "base"}, {"step_deg", 5}}, "not-the-lease");
    EXPECT_EQ(jog.status, 409);
    EXPECT_EQ(http(server().port(), "DELETE", "/api/lease", server().auth(lease_)).status, 204);
    const auto taken = server().take_lease();
    EXPECT_FALSE(taken.empty());
    EXPECT_EQ(post("/api/jog/stop").status, 409);  // the old id no longer holds it
    lease_ = taken;
}

TEST_F(Auth, EmergencyStopWorksWithoutTheLeaseAndTheHolderResets) {
    const auto stop = server().post("/api/estop");
    ASSERT_EQ(stop.status, 200) << stop.body;
    EXPECT_TRUE(eventually([&] { return server().get("/api/status").json()["device"]["estop"] == true; }));
    EXPECT_EQ(post("/api/move/joints", {{"angles_deg", {0, 90, -90, 0, 0}}}).status, 422);
    const auto reset = post("/api/estop/reset");
    ASSERT_EQ(reset.status, 200) << reset.body;
    EXPECT_TRUE(eventually([&] { return server().get("/api/status").json()["device"]["estop"] == false; }));
}

}  // namespace
}  // namespace armd::app::test
