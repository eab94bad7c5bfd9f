// The plant view against a real broker (docs/fleet.md "Plant view"): `armd fleet --json` as the
// read-only `viewer` follows two `armd serve --sim` cells, their retained state, a job's objects
// (a repeat counted once) and its end; `--once-after` prints one snapshot and exits; `armd fleet
// serve` answers GET /api/fleet; a bad URL, an unreachable broker and a refused login are said
// clearly. Every wait reads the output until what is awaited shows, with a deadline.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

#include "broker.hpp"
#include "client.hpp"
#include "serve_process.hpp"
#include "subscriber.hpp"

namespace armd::mqtt::test {
namespace {

using app::test::eventually;
using app::test::ServeProcess;
using nlohmann::json;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

// `armd <args>` as a child: stdout read line by line, stderr kept in a file for after it ended.
class Armd {
public:
    explicit Armd(std::vector<std::string> args) {
        std::random_device seed;
        stderr_file_ = std::filesystem::temp_directory_path() / ("armd-fleet-" + std::to_string(seed()) + ".stderr");
        args.insert(args.begin(), ARMD_BINARY);
        int out[2];
        if (::pipe(out) != 0) throw std::runtime_error("pipe");
        pid_ = ::fork();
        if (pid_ == 0) {
            ::dup2(out[1], STDOUT_FILENO);
            ::dup2(::open(stderr_file_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600), STDERR_FILENO);
            std::vector<char*> argv;
            for (auto& a : args) argv.push_back(a.data());
            argv.push_back(nullptr);
            ::execv(argv[0], argv.data());
            ::_exit(127);
        }
        ::close(out[1]);
        stdout_ = out[0];
    }
    ~Armd() {
        terminate();
        ::close(stdout_);
        std::error_code ec;
        std::filesystem::remove(stderr_file_, ec);
    }

    // The next line it prints, or nullopt at the deadline or when its output ends.
    std::optional<std::string> line(Clock::time_point deadline) {
        while (buffer_.find('\n') == std::string::npos) {
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
            pollfd p{stdout_, POLLIN, 0};
            if (left <= 0 || ::poll(&p, 1, static_cast<int>(left)) <= 0) return std::nullopt;
            char chunk[4096];
            const auto n = ::read(stdout_, chunk, sizeof chunk);
            if (n <= 0) return std::nullopt;
            buffer_.append(chunk, static_cast<std::size_t>(n));
        }
        const auto end = buffer_.find('\n');
        std::string text = buffer_.substr(0, end);
        buffer_.erase(0, end + 1);
        return text;
    }

    // Its exit status once it ended by itself, or -1 past the deadline.
    int wait(std::chrono::seconds deadline) {
        int status = 0;
        const bool ended = eventually([&] { return ::waitpid(pid_, &status, WNOHANG) == pid_; }, deadline);
        if (!ended) return -1;
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    int terminate() {
        if (pid_ <= 0) return -1;
        ::kill(pid_, SIGTERM);
        return wait(20s);
    }
    std::string error_output() const {
        std::ifstream in(stderr_file_);
        std::stringstream text;
        text << in.rdbuf();
        return text.str();
    }

private:
    pid_t pid_ = -1;
    int stdout_ = -1;
    std::string buffer_;
    std::filesystem::path stderr_file_;
};

std::vector<std::string> viewer_args(const Broker& broker, std::vector<std::string> more) {
    std::vector<std::string> args = {"fleet", "--mqtt", broker.url(), "--mqtt-user", "viewer",
                                     "--mqtt-password-file", broker.password_file("viewer").string()};
    args.insert(args.end(), more.begin(), more.end());
    return args;
}

std::int64_t class_total(const json& counts) {
    return counts["short"].get<std::int64_t>() + counts["tall"].get<std::int64_t>() +
           counts["flagged"].get<std::int64_t>() + counts["dropped"].get<std::int64_t>();
}

const json* cell_of(const json& document, const std::string& name) {
    if (!document.is_object() || !document.contains("cells")) return nullptr;
    for (const auto& cell : document.at("cells"))
        if (cell["cell"] == name) return &cell;
    return nullptr;
}

// Every member of the Fleet shape, whatever its values (docs/fleet.md "Plant view").
void expect_fleet_shape(const json& document) {
    ASSERT_TRUE(document.is_object()) << document;
    EXPECT_TRUE(document["broker"]["url"].is_string());
    EXPECT_TRUE(document["broker"]["connected"].is_boolean());
    ASSERT_TRUE(document["cells"].is_array());
    for (const auto& cell : document["cells"]) {
        for (const char* member : {"cell", "online", "link", "job", "objects_per_minute", "counts", "page_url", "last_seen"})
            EXPECT_TRUE(cell.contains(member)) << member << " in " << cell;
    }
}

class PlantView : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        broker_ = std::make_unique<Broker>();
        for (const char* name : {"cell-a", "cell-b"}) {
            cells_.push_back(std::make_unique<ServeProcess>(std::vector<std::string>{
                "--mqtt", broker_->url(), "--mqtt-user", "cell", "--mqtt-password-file",
                broker_->password_file("cell").string(), "--cell", name}));
        }
    }
    static void TearDownTestSuite() {
        cells_.clear();
        broker_.reset();
    }

    // Reads `armd fleet --json` until a document satisfies `done`; that document, or null at the deadline.
    static json follow(Armd& view, const std::function<bool(const json&)>& done, std::chrono::seconds within = 60s) {
        const auto deadline = Clock::now() + within;
        while (const auto text = view.line(deadline)) {
            const json document = json::parse(*text, nullptr, false);
            EXPECT_FALSE(document.is_discarded()) << "not one JSON document per line: " << *text;
            if (document.is_discarded()) return nullptr;
            expect_fleet_shape(document);
            if (done(document)) return document;
        }
        return nullptr;
    }

    static bool both_present(const json& document) {
        for (const char* name : {"cell-a", "cell-b"}) {
            const json* cell = cell_of(document, name);
            if (!cell || (*cell)["online"] != true || (*cell)["link"] != "ready" || (*cell)["counts"].is_null() ||
                (*cell)["page_url"].is_null())
                return false;
        }
        return true;
    }

    inline static std::unique_ptr<Broker> broker_;
    inline static std::vector<std::unique_ptr<ServeProcess>> cells_;
};

TEST_F(PlantView, JsonLinesFollowTwoCellsAndAJobsObjectsCountedOnce) {
    Armd view(viewer_args(*broker_, {"--json"}));
    const json present = follow(view, both_present);
    ASSERT_FALSE(present.is_null()) << "both cells never showed online; stderr: " << view.error_output();
    EXPECT_EQ(present["broker"]["connected"], true);
    for (std::size_t i = 0; i < cells_.size(); ++i) {
        const json* cell = cell_of(present, i == 0 ? "cell-a" : "cell-b");
        EXPECT_EQ((*cell)["page_url"], cells_[i]->get("/api/status").json()["mqtt"]["page_url"]);
    }
    const std::int64_t before = class_total((*cell_of(present, "cell-a"))["counts"]);

    ServeProcess& a = *cells_[0];
    const auto started = a.post("/api/jobs", {{"mode", 2}, {"count", 3}}, a.take_lease());
    ASSERT_EQ(started.status, 201) << started.body;
    const auto job = started.json()["id"];
    const json sorted = follow(view, [&](const json& d) {
        const json* cell_a = cell_of(d, "cell-a");
        EXPECT_EQ((*cell_of(d, "cell-b"))["objects_per_minute"], 0) << "cell-b sorted nothing";
        return (*cell_a)["job"].is_object() && (*cell_a)["job"]["id"] == job && (*cell_a)["job"]["status"] == "completed" &&
               class_total((*cell_a)["counts"]) == before + 3 && (*cell_a)["objects_per_minute"] == 3;
    }, 180s);
    ASSERT_FALSE(sorted.is_null()) << "the job's end, its counts and its three objects never showed";
    EXPECT_EQ(class_total((*cell_of(sorted, "cell-a"))["counts"]), a.get("/api/objects?limit=0").json()["total"]);

    // A message sent again after a reconnection is a repeat: the same cell and row id. A new row
    // follows it, then a marker; a client's messages arrive in order, so once the marker shows,
    // the view has read both.
    const auto last = a.get("/api/objects?limit=1").json()["rows"][0];
    json fresh = last;
    fresh["id"] = last["id"].get<std::int64_t>() + 1000;
    Subscriber resender(broker_->port(), "resender", "cell");
    ASSERT_EQ(resender.wait_connected(), 0);
    ASSERT_TRUE(resender.publish("armd/cell-a/objects", json{{"cell", "cell-a"}, {"object", last}}.dump()));
    ASSERT_TRUE(resender.publish("armd/cell-a/objects", json{{"cell", "cell-a"}, {"object", fresh}}.dump()));
    ASSERT_TRUE(resender.publish("armd/marker/online", "online"));
    const json counted = follow(view, [](const json& d) { return cell_of(d, "marker") != nullptr; });
    ASSERT_FALSE(counted.is_null());
    EXPECT_EQ((*cell_of(counted, "cell-a"))["objects_per_minute"], 4) << "the repeat was counted, or the new row not";
    EXPECT_EQ(view.terminate(), 0);
}

TEST_F(PlantView, OnceAfterPrintsOneSnapshotAndExits) {
    Armd view(viewer_args(*broker_, {"--json", "--once-after", "1"}));
    ASSERT_EQ(view.wait(30s), 0) << view.error_output();
    const auto text = view.line(Clock::now() + 5s);
    ASSERT_TRUE(text);
    const json document = json::parse(*text, nullptr, false);
    expect_fleet_shape(document);
    EXPECT_EQ(document["broker"]["connected"], true);
    EXPECT_FALSE(view.line(Clock::now() + 1s)) << "one snapshot only";

    Armd table(viewer_args(*broker_, {"--once-after", "1"}));
    ASSERT_EQ(table.wait(30s), 0) << table.error_output();
    EXPECT_EQ(table.line(Clock::now() + 5s), "broker " + broker_->url() + ": connected");
}

TEST_F(PlantView, ServeAnswersTheFleetAndDeclaresIt) {
    const auto port = app::test::free_loopback_port();
    std::vector<std::string> args = viewer_args(*broker_, {"--listen", "127.0.0.1:" + std::to_string(port)});
    args.insert(args.begin() + 1, "serve");
    Armd page(args);
    const auto printed = page.line(Clock::now() + 20s);
    ASSERT_EQ(printed, "page: http://127.0.0.1:" + std::to_string(port) + "/") << page.error_output();
    json fleet;
    ASSERT_TRUE(eventually([&] {
        const auto reply = app::test::http(port, "GET", "/api/fleet");
        fleet = reply.json();
        return reply.status == 200 && both_present(fleet);
    })) << fleet;
    expect_fleet_shape(fleet);
    const json document = app::test::http(port, "GET", "/api/openapi.json").json();
    EXPECT_EQ(document["paths"]["/api/fleet"]["get"]["responses"]["200"]["content"]["application/json"]["schema"]["$ref"],
              "#/components/schemas/Fleet");
    EXPECT_TRUE(document["components"]["schemas"].contains("ws.fleet"));
    EXPECT_EQ(app::test::http(port, "POST", "/api/jobs", {{"Origin", "http://127.0.0.1:" + std::to_string(port)}}, "{}").status, 404)
        << "the view controls nothing";
    EXPECT_EQ(page.terminate(), 0);
}

TEST(PlantViewRefusals, ABadUrlAnUnreachableBrokerAndARefusedLoginAreSaidClearly) {
    Armd bad_url({"fleet", "--mqtt", "http://broker:1883"});
    EXPECT_EQ(bad_url.wait(20s), 2);
    EXPECT_NE(bad_url.error_output().find("--mqtt: 'http://broker:1883' is not mqtt://host[:port]"), std::string::npos)
        << bad_url.error_output();

    const std::string nobody = "mqtt://127.0.0.1:" + std::to_string(app::test::free_loopback_port());
    Armd unreachable({"fleet", "--mqtt", nobody, "--once-after", "1"});
    EXPECT_EQ(unreachable.wait(20s), 1);
    EXPECT_NE(unreachable.error_output().find("the broker " + nobody + " did not accept the connection within 1 s"),
              std::string::npos)
        << unreachable.error_output();

    Broker broker;
    Armd refused({"fleet", "--mqtt", broker.url(), "--mqtt-user", "viewer", "--mqtt-password-file",
                  broker.password_file("cell").string(), "--once-after", "1"});
    EXPECT_EQ(refused.wait(20s), 1);
    EXPECT_NE(refused.error_output().find("refused"), std::string::npos) << refused.error_output();
}

}  // namespace
}  // namespace armd::mqtt::test
