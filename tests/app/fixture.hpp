#pragma once
// One server for a whole suite: starting the simulator and its link costs seconds.
#include <gtest/gtest.h>

#include <memory>

#include "serve_process.hpp"

namespace armd::app::test {

class ServeSuite : public ::testing::Test {
protected:
    static void SetUpTestSuite() { server_ = std::make_unique<ServeProcess>(); }
    static void TearDownTestSuite() { server_.reset(); }
    static ServeProcess& server() { return *server_; }

    // The lease, taken for the test and released after it.
    void SetUp() override { lease_ = server().take_lease(); }
    void TearDown() override { http(server().port(), "DELETE", "/api/lease", server().auth(lease_)); }

    Reply post(const std::string& target, const nlohmann::json& body = nullptr) {
        return server().post(target, body, lease_);
    }
    // Start pose reached: every servo commanded, so jogs have a position to start from.
    void home() {
        const auto reply = post("/api/move/joints", {{"angles_deg", {0, 90, -90, 0, 0}}, {"gripper_mm", 30}});
        ASSERT_EQ(reply.status, 200) << reply.body;
    }

    inline static std::unique_ptr<ServeProcess> server_;
    std::string lease_;
};

}  // namespace armd::app::test
