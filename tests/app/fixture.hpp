#pragma once
// One server for a whole suite: starting the simulator and its link costs seconds.
#include <gtest/gtest.h>

#include <memory>

#include "serve_process.hpp"

namespace armd::app::test {

// The board a suite's server simulates, so that a suite can run on both (`armd serve
// --sim-board`). The SSC-32U runs at 10x: its polling keeps the host's clock, and at the suite's
// usual 20x a loaded host's stall costs the simulated arm twice as much.
struct FirmwareBoard {
    static std::vector<std::string> args() { return {}; }
};
struct Ssc32uBoard {
    static std::vector<std::string> args() { return {"--sim-board", "ssc32u", "--time-factor", "10"}; }
};

// The suite's server driven under the test's lease: what a test body needs of its fixture, with
// no type of the board in it, so that a typed test's body has no dependent names.
struct SuiteArm {
    ServeProcess& server;
    const std::string& lease;

    Reply post(const std::string& target, const nlohmann::json& body = nullptr) { return server.post(target, body, lease); }
    // Start pose reached: every servo commanded, so jogs have a position to start from.
    void home() {
        const auto reply = post("/api/move/joints", {{"angles_deg", {0, 90, -90, 0, 0}}, {"gripper_mm", 30}});
        ASSERT_EQ(reply.status, 200) << reply.body;
    }
    double angle(int joint) {
        return server.get("/api/status").json()["joints"][static_cast<std::size_t>(joint)]["angle_deg"].get<double>();
    }
};

template <typename Board>
class BoardSuite : public ::testing::Test {
protected:
    static void SetUpTestSuite() { server_ = std::make_unique<ServeProcess>(Board::args()); }
    static void TearDownTestSuite() { server_.reset(); }
    static ServeProcess& server() { return *server_; }

    // The lease, taken for the test and released after it.
    void SetUp() override { lease_ = server().take_lease(); }
    void TearDown() override { http(server().port(), "DELETE", "/api/lease", server().auth(lease_)); }

    Reply post(const std::string& target, const nlohmann::json& body = nullptr) { return arm().post(target, body); }
    void home() { arm().home(); }
    SuiteArm arm() { return SuiteArm{server(), lease_}; }

    inline static std::unique_ptr<ServeProcess> server_;
    std::string lease_;
};

using ServeSuite = BoardSuite<FirmwareBoard>;

}  // namespace armd::app::test
