// `armd program` against a running `armd serve --sim`, as an operator would use it from a shell:
// a program file imported, checked, run to its end and exported again; a check into a keep-out
// zone failing at its step; the command line's own refusals.
#include <gtest/gtest.h>

#include <fstream>
#include <memory>

#include "command_output.hpp"
#include "serve_process.hpp"

namespace armd::app::test {
namespace {

using nlohmann::json;

const json kDemoSteps = json::parse(R"([
    {"move_joints": {"angles_deg": [0, 60, -60, -45, 0], "gripper_mm": 30}, "label": "over the area"},
    {"gripper": {"action": "close"}},
    {"wait": {"duration_s": 0.5}},
    {"move_joints": {"angles_deg": [10, 90, -90, 0, 0]}}
])");

const json kIntoTheShelf = json::parse(R"([
    {"move_pose": {"x_mm": 200, "y_mm": 0, "z_mm": 120, "pitch_deg": -90}},
    {"move_pose": {"x_mm": 200, "y_mm": 0, "z_mm": 70, "pitch_deg": -90}, "label": "down"}
])");

class ProgramCli : public ::testing::Test {
protected:
    static void SetUpTestSuite() { server_ = std::make_unique<ServeProcess>(); }
    static void TearDownTestSuite() { server_.reset(); }
    static ServeProcess& server() { return *server_; }

    static Output program(const std::string& args) {
        return armd("program " + args + " --url " + server().origin() + " --token-file '" +
                    (server().dir() / "armd.db.token").string() + "'");
    }
    static std::string write_file(const std::string& file, const json& document) {
        const auto path = server().dir() / file;
        std::ofstream(path) << document.dump(2);
        return "'" + path.string() + "'";
    }
    // Every servo commanded: a servo's first move is one jump to its target, timed as none.
    static void home() {
        const std::string lease = server().take_lease();
        const auto moved =
            server().post("/api/move/joints", {{"angles_deg", {0, 90, -90, 0, 0}}, {"gripper_mm", 30}}, lease);
        EXPECT_EQ(moved.status, 200) << moved.body;
        http(server().port(), "DELETE", "/api/lease", server().auth(lease));
    }
    // The arm above the shelf, then the shelf: a zone cannot be put where the arm stands.
    static void put_shelf() {
        const std::string lease = server().take_lease();
        const auto moved =
            server().post("/api/move/pose", {{"x_mm", 200}, {"y_mm", 0}, {"z_mm", 120}, {"pitch_deg", -90}}, lease);
        ASSERT_EQ(moved.status, 200) << moved.body;
        const auto put = http(server().port(), "PUT", "/api/keep-out/zones/shelf", server().auth(lease),
                              json{{"min_mm", {150, -60, 30}}, {"max_mm", {260, 60, 50}}}.dump());
        ASSERT_EQ(put.status, 200) << put.body;
        http(server().port(), "DELETE", "/api/lease", server().auth(lease));
    }
    static void remove_shelf() {
        const std::string lease = server().take_lease();
        http(server().port(), "DELETE", "/api/keep-out/zones/shelf", server().auth(lease));
        http(server().port(), "DELETE", "/api/lease", server().auth(lease));
    }

    inline static std::unique_ptr<ServeProcess> server_;
};

TEST_F(ProgramCli, AFileIsImportedCheckedRunToItsEndAndExportedAgain) {
    const json demo = {{"name", "cli-demo"}, {"description", "from a file"}, {"steps", kDemoSteps}};
    const std::string file = write_file("cli-demo.json", demo);
    const Output imported = program("import " + file);
    ASSERT_EQ(imported.status, 0) << imported.text;
    EXPECT_TRUE(has(imported, "imported cli-demo version 1")) << imported.text;

    home();
    const Output checked = program("check cli-demo");
    EXPECT_EQ(checked.status, 0) << checked.text;
    for (const char* kind : {"move_joints", "gripper", "wait", "over the area", "total "}) {
        EXPECT_TRUE(has(checked, kind)) << kind << " in\n" << checked.text;
    }
    const Output checked_json = program("check " + file + " --json");
    ASSERT_EQ(checked_json.status, 0) << checked_json.text;
    const json check = json::parse(checked_json.text);
    ASSERT_EQ(check["steps"].size(), 4u);
    for (const auto& step : check["steps"]) EXPECT_GT(step["duration_s"].get<double>(), 0) << step;

    const Output ran = program("run cli-demo --wait");
    EXPECT_EQ(ran.status, 0) << ran.text;
    EXPECT_TRUE(has(ran, "completed  4/4 steps")) << ran.text;

    const Output exported = program("export cli-demo '" + (server().dir() / "out.json").string() + "'");
    ASSERT_EQ(exported.status, 0) << exported.text;
    std::ifstream out(server().dir() / "out.json");
    const json back = json::parse(out, nullptr, false);
    EXPECT_EQ(back, demo);

    const Output runs = program("runs");
    EXPECT_EQ(runs.status, 0) << runs.text;
    EXPECT_TRUE(has(runs, "cli-demo") && has(runs, "completed")) << runs.text;
    const Output listed = program("list --json");
    ASSERT_EQ(listed.status, 0) << listed.text;
    EXPECT_EQ(json::parse(listed.text)["programs"][0]["name"], "cli-demo") << listed.text;
}

TEST_F(ProgramCli, ACheckIntoAKeepOutZoneFailsNamingItsStepAndTheRunIsRefused) {
    const std::string file = write_file("shelf.json", {{"name", "into-the-shelf"}, {"steps", kIntoTheShelf}});
    ASSERT_EQ(program("import " + file).status, 0);
    put_shelf();
    const Output checked = program("check " + file);
    const Output ran = program("run into-the-shelf --wait");
    remove_shelf();
    EXPECT_EQ(checked.status, 1) << checked.text;
    EXPECT_TRUE(has(checked, "fails at step 2: keep_out")) << checked.text;
    EXPECT_TRUE(has(checked, "zone shelf")) << checked.text;
    EXPECT_EQ(ran.status, 1) << ran.text;
    EXPECT_TRUE(has(ran, "step 2")) << ran.text;
}

// The test's input is empty: the end of input before the first step stops the run there.
TEST_F(ProgramCli, InStepModeTheEndOfInputStopsTheRunBeforeItsNextStep) {
    const json steps = {{{"wait", {{"duration_s", 0.2}}}}, {{"wait", {{"duration_s", 0.2}}}}};
    ASSERT_EQ(program("import " + write_file("stepwise.json", {{"name", "stepwise"}, {"steps", steps}})).status, 0);
    const Output ran = program("run stepwise --wait --step-mode");
    EXPECT_EQ(ran.status, 1) << ran.text;
    EXPECT_TRUE(has(ran, "before step 1: Enter runs it")) << ran.text;
    EXPECT_TRUE(has(ran, "stopped  0/2 steps")) << ran.text;
}

TEST_F(ProgramCli, TheCommandLineIsCheckedBeforeArmdIsAsked) {
    EXPECT_EQ(armd("program").status, 2);
    EXPECT_EQ(armd("program frobnicate").status, 2);
    EXPECT_EQ(program("check").status, 2);
    EXPECT_EQ(program("run cli-demo --loop").status, 2);
    const Output missing = armd("program list --token-file /nonexistent/armd.db.token");
    EXPECT_EQ(missing.status, 1) << missing.text;
    EXPECT_TRUE(has(missing, "/nonexistent/armd.db.token")) << missing.text;
    const Output unknown = program("export no-such-program");
    EXPECT_EQ(unknown.status, 1) << unknown.text;
    EXPECT_TRUE(has(unknown, "no-such-program") || has(unknown, "unknown")) << unknown.text;
}

}  // namespace
}  // namespace armd::app::test
