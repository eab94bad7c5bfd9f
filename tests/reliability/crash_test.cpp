// Issue #8: `kill -9` of armd during sorting, 50 times. After every kill the history file passes
// PRAGMA integrity_check and agrees with the simulator's ground truth, which armsim keeps across
// the kills because it is a process of its own.
//
// The invariant, per world (one armsim run) and checked after every kill: the `placed` rows of
// the jobs run against it map one to one, in order, onto the objects in its bins (reconcile()):
// no object is recorded twice, none is recorded that is not in a bin. An object in a bin may lack
// its row only if it is the object in hand at one of this world's kills (object_in_hand()), at
// most one per kill. A cycle writes the row when the place plan has ended, i.e. once a status
// report shows the gripper's opening ramp finished (sort_one in server/sorting/job_runner.cpp),
// while the object drops as soon as the jaws open past its width: a kill in between leaves it
// in the bin without a row. And an object still in the jaws falls wherever the arm stands when
// the next armd opens the port (the board resets and the gripper goes limp), which may be above
// a bin. Every other object in a bin has exactly one row.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "history.hpp"
#include "processes.hpp"
#include "reconcile.hpp"

namespace armd::reliability {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

constexpr int kRounds = 50;
// A cycle then takes about half a second of wall time, and the steps are long enough to aim at.
constexpr double kTimeFactor = 10;

// Where a round's kill lands: once the job has sorted `sorted_first` objects and then published
// `step`, after a random 0..max_ms more. The bounds are about each step's wall time at
// kTimeFactor, so that the kills spread over the whole step; `measuring` includes waiting for the
// feeder. The last target aims at the row's write instead: its few milliseconds count from the
// jaws letting go of the object, seen in the truth, and armd inserts the row once the board
// reports the gripper open, about 3 ms later.
struct KillTarget {
    const char* step;
    int max_ms;
    bool from_release = false;
};
constexpr std::array kTargets{KillTarget{"starting", 60},  KillTarget{"measuring", 320},
                              KillTarget{"picking", 80},   KillTarget{"verifying", 50},
                              KillTarget{"placing", 60},   KillTarget{"placing", 6, true}};
// A kill this soon after the killed job's last row was taken to be written counts as one that
// came close to the write, in the figures.
constexpr std::int64_t kJustAfterWriteUs = 5000;
// Up to this many whole cycles before the kill, so that rows are written between the kills too.
constexpr int kMaxSortedFirst = 2;

struct Kill {
    std::string step;        // the last one armd published
    std::int64_t at_us = 0;  // Unix time, as the rows' time_us
};

struct KillPlan {
    std::string step;
    int sorted_first = 0;
    bool from_release = false;
    std::chrono::milliseconds delay{0};
};

void require(bool condition, const std::string& why) {
    if (!condition) throw std::runtime_error(why);
}

std::filesystem::path fresh_dir() {
    std::random_device seed;
    auto dir = std::filesystem::temp_directory_path() / ("armd-crash-" + std::to_string(seed()));
    std::filesystem::create_directories(dir);
    return dir;
}

unsigned seed_from_environment() {
    const char* text = std::getenv("ARMD_CRASH_SEED");
    return text ? static_cast<unsigned>(std::strtoul(text, nullptr, 10)) : std::random_device{}();
}

json read_json(const std::filesystem::path& file) {
    std::ifstream in(file);
    return json::parse(in);
}

// The servos' positions, which stay put at rest; `moving` does not, since a gripper pressing on a
// held object counts as moving.
std::vector<double> positions(const json& truth) {
    std::vector<double> out;
    for (const auto& servo : truth["servos"]) out.push_back(servo["position_us"]);
    return out;
}

// Nothing turned across three servo frames (20 ms each) of board time.
bool at_rest(const json& before, const json& after) {
    return after["board_time_ms"].get<double>() - before["board_time_ms"].get<double>() >= 60 &&
           positions(before) == positions(after);
}

std::string tail(const std::filesystem::path& file, std::size_t lines) {
    std::ifstream in(file);
    std::vector<std::string> last;
    for (std::string line; std::getline(in, line);) {
        last.push_back(line);
        if (last.size() > lines) last.erase(last.begin());
    }
    std::string out;
    for (const auto& line : last) out += line + "\n";
    return out;
}

// A world's placed objects without a row, by how they came to be: released before the kill, or in
// the jaws at it (they fell into a bin when the next armd reset the board).
struct Unrecorded {
    int released = 0;
    int held = 0;
};

struct Figures {
    int rounds = 0;
    int worlds = 0;
    int integrity_ok = 0;
    int kills_while_moving = 0;
    int kills_holding = 0;
    int kills_just_after_a_write = 0;
    std::optional<std::int64_t> closest_after_write_us;
    std::map<std::string, int> kills_by_step;
    std::vector<Unrecorded> unrecorded_per_world;
    std::int64_t placed_rows = 0;
    std::int64_t dropped_rows = 0;
    std::chrono::milliseconds slowest_start{0};
};

// One armsim run: its world survives every kill of armd until a fresh one is needed.
struct World {
    std::unique_ptr<Armsim> sim;
    std::set<std::int64_t> jobs;
    std::map<int, InHand> in_hand;  // the objects in hand at this world's kills, by id
    bool stuck = false;
};

class KillDuringSorting : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;

    void run_round(int n);
    void start_world();
    ArmdSetup armd_setup() const;
    std::int64_t start_job(const Armd& armd);
    KillPlan plan_kill(int n);
    Kill kill_as_planned(const KillPlan& plan, app::test::WebSocket& ws, Armd& armd, std::int64_t job);
    void wait_for_release(Clock::time_point deadline);
    json settle(const json& at_kill);
    void note_kill(const Kill& kill, const json& at_kill, const json& settled);
    void note_write_gap(const History& history, std::int64_t job, const Kill& kill);
    void check_history(int n, const History& history, const json& settled);
    void check_jobs(const History& history);
    void check_rows(int n, const History& history, const json& settled);
    void print_figures(const History& history, std::chrono::seconds took);

    std::filesystem::path dir_ = fresh_dir();
    json scenario_ = read_json(ARMD_RELIABILITY_DIR "/scenarios/crash.json");
    unsigned seed_ = seed_from_environment();
    std::mt19937 rng_{seed_};
    World world_;
    std::int64_t jobs_started_ = 0;
    Figures figures_;
};

void KillDuringSorting::SetUp() {
    // A write to armsim's stdin after it died must fail the test, not kill it.
    ::signal(SIGPIPE, SIG_IGN);
    std::filesystem::copy_file(ARMD_CONFIG_DIR "/al5d.json", dir_ / "al5d.json");
    std::printf("crash test: seed %u (ARMD_CRASH_SEED repeats a run), files in %s\n", seed_, dir_.c_str());
}

void KillDuringSorting::TearDown() {
    world_.sim.reset();
    if (HasFailure()) {
        std::printf("--- armd.log, last lines ---\n%s--- armsim.log, last lines ---\n%s",
                    tail(dir_ / "armd.log", 40).c_str(), tail(dir_ / "armsim.log", 20).c_str());
    }
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
}

void KillDuringSorting::start_world() {
    world_ = World{};
    const auto link = dir_ / ("arm-" + std::to_string(figures_.worlds++));
    world_.sim = std::make_unique<Armsim>(ARMD_RELIABILITY_DIR "/scenarios/crash.json", link, kTimeFactor,
                                          dir_ / "armsim.log");
    figures_.unrecorded_per_world.emplace_back();
}

ArmdSetup KillDuringSorting::armd_setup() const {
    return {world_.sim->link(), dir_ / "armd.db", dir_ / "al5d.json", kTimeFactor, dir_ / "armd.log"};
}

std::int64_t KillDuringSorting::start_job(const Armd& armd) {
    const auto lease = armd.post("/api/lease", nullptr);
    require(lease.status == 200, "POST /api/lease: " + std::to_string(lease.status) + " " + lease.body);
    const auto job = armd.post("/api/jobs", {{"mode", 2}, {"count", 100}}, lease.json()["lease_id"]);
    require(job.status == 201, "POST /api/jobs: " + std::to_string(job.status) + " " + job.body);
    ++jobs_started_;
    return job.json()["id"].get<std::int64_t>();
}

void subscribe_jobs(app::test::WebSocket& ws, const Armd& armd) {
    require(ws.connect(armd.port(), armd.origin()), "no WebSocket to armd");
    ws.send({{"type", "auth"}, {"token", armd.token()}});
    require(ws.read_topic("auth_ok").has_value(), "the WebSocket was not authenticated");
    ws.send({{"type", "subscribe"}, {"topics", {"job"}}});
    require(ws.read_topic("subscribed").has_value(), "the job topic was not subscribed");
}

KillPlan KillDuringSorting::plan_kill(int n) {
    const KillTarget& target = kTargets[static_cast<std::size_t>(n) % kTargets.size()];
    const bool first_step = std::string(target.step) == "starting";
    return {target.step, first_step ? 0 : std::uniform_int_distribution(0, kMaxSortedFirst)(rng_), target.from_release,
            std::chrono::milliseconds(std::uniform_int_distribution(0, target.max_ms)(rng_))};
}

// Follows the job's transitions until the plan's moment and kills armd there.
Kill KillDuringSorting::kill_as_planned(const KillPlan& plan, app::test::WebSocket& ws, Armd& armd,
                                        std::int64_t job) {
    const auto give_up = Clock::now() + 30s;
    std::string step = "starting";
    auto kill_at = step == plan.step ? Clock::now() + plan.delay : Clock::time_point::max();
    for (auto end = std::min(kill_at, give_up); Clock::now() < end; end = std::min(kill_at, give_up)) {
        const auto message = ws.read(std::chrono::ceil<std::chrono::milliseconds>(end - Clock::now()));
        require(message || Clock::now() >= end, "the WebSocket closed while the job ran");
        if (!message || message->value("topic", "") != "job" || (*message)["data"]["id"] != job) continue;
        const json& data = (*message)["data"];
        require(data["status"] == "running", "the job ended before the kill: " + data.dump());
        step = data["step"];
        if (kill_at == Clock::time_point::max() && step == plan.step && data["counts"]["sorted"] >= plan.sorted_first) {
            if (plan.from_release) wait_for_release(give_up);
            kill_at = Clock::now() + plan.delay;
        }
    }
    require(kill_at <= give_up, "the job never reached the step " + plan.step + " after " +
                                    std::to_string(plan.sorted_first) + " objects");
    const auto at = std::chrono::time_point_cast<std::chrono::microseconds>(std::chrono::system_clock::now());
    armd.kill();
    return {step, at.time_since_epoch().count()};
}

// Until the jaws have let go of the object they carry.
void KillDuringSorting::wait_for_release(Clock::time_point deadline) {
    while (Clock::now() < deadline) {
        if (world_.sim->truth()["held"].is_null()) return;
        std::this_thread::sleep_for(1ms);  // a poll interval: armsim pushes no event when an object drops
    }
    throw std::runtime_error("the jaws never let go of the object");
}

// The truth once the arm is still: after the kill the board finishes the move it was given (or its
// host watchdog stops it), and only then is it certain where a held object will fall.
json KillDuringSorting::settle(const json& at_kill) {
    const auto end = Clock::now() + 10s;
    for (json before = at_kill; Clock::now() < end;) {
        std::this_thread::sleep_for(5ms);  // a poll interval: armsim pushes no event when motion ends
        json now = world_.sim->truth();
        if (at_rest(before, now)) return now;
        before = std::move(now);
    }
    throw std::runtime_error("the arm was still moving 10 s after the kill");
}

void KillDuringSorting::note_kill(const Kill& kill, const json& at_kill, const json& settled) {
    ++figures_.rounds;
    ++figures_.kills_by_step[kill.step];
    figures_.kills_while_moving += positions(at_kill) != positions(settled);
    figures_.kills_holding += !at_kill["held"].is_null();
    if (const auto object = object_in_hand(at_kill, settled, kill.step)) world_.in_hand[object->id] = *object;
}

// How close the kill came after the killed job's last write: the row's time is taken just before
// its insert, so a kill a fraction of a millisecond later cut into the write or its aftermath.
void KillDuringSorting::note_write_gap(const History& history, std::int64_t job, const Kill& kill) {
    const auto last = std::ranges::find_if(history.objects.rbegin(), history.objects.rend(),
                                           [&](const ObjectRow& row) { return row.job_id == job; });
    if (last == history.objects.rend()) return;
    const std::int64_t gap = kill.at_us - last->time_us;
    figures_.kills_just_after_a_write += gap < kJustAfterWriteUs;
    figures_.closest_after_write_us = std::min(gap, figures_.closest_after_write_us.value_or(gap));
}

void KillDuringSorting::run_round(int n) {
    if (!world_.sim || world_.stuck) start_world();
    Armd armd(armd_setup());
    figures_.slowest_start = std::max(figures_.slowest_start, armd.start_time());
    app::test::WebSocket ws;
    subscribe_jobs(ws, armd);
    const auto job = start_job(armd);
    world_.jobs.insert(job);
    const Kill kill = kill_as_planned(plan_kill(n), ws, armd, job);
    const json at_kill = world_.sim->truth();
    const json settled = settle(at_kill);
    note_kill(kill, at_kill, settled);
    const History history = read_history(dir_ / "armd.db");
    check_history(n, history, settled);
    note_write_gap(history, job, kill);
    world_.stuck = world_is_stuck(settled, scenario_);
}

void KillDuringSorting::check_history(int n, const History& history, const json& settled) {
    EXPECT_EQ(history.integrity, "ok") << "round " << n;
    figures_.integrity_ok += history.integrity == "ok";
    EXPECT_EQ(counts_mismatch(history), "") << "round " << n;
    ASSERT_NO_FATAL_FAILURE(check_jobs(history)) << "round " << n;
    check_rows(n, history, settled);
}

// Every job but the newest was cut off by a kill and the next start marked it interrupted.
void KillDuringSorting::check_jobs(const History& history) {
    ASSERT_EQ(static_cast<std::int64_t>(history.jobs.size()), jobs_started_);
    for (std::size_t i = 0; i + 1 < history.jobs.size(); ++i)
        EXPECT_EQ(history.jobs[i].status, "interrupted") << "job " << history.jobs[i].id;
    EXPECT_EQ(history.jobs.back().status, "running") << "job " << history.jobs.back().id;
}

void KillDuringSorting::check_rows(int n, const History& history, const json& settled) {
    std::vector<ObjectRow> placed_rows;
    for (const auto& row : history.objects) {
        if (world_.jobs.contains(row.job_id) && row.outcome == "placed") placed_rows.push_back(row);
    }
    const auto placed = bin_objects(settled);
    const Reconciliation r = reconcile(placed_rows, placed);
    const auto context = [&] {
        std::string text = "round " + std::to_string(n) + "; rows (id job height destination):";
        for (const auto& row : placed_rows)
            text += " " + std::to_string(row.id) + "/" + std::to_string(row.job_id) + "/" +
                    std::to_string(row.height_mm) + "/" + row.destination;
        text += "; in bins (id height bin):";
        for (const auto& o : placed)
            text += " " + std::to_string(o.id) + "/" + std::to_string(o.height_mm) + "/" + o.bin;
        return text;
    };
    EXPECT_TRUE(r.unmatched.empty()) << "rows without a placed object of their own (recorded twice, or never placed): "
                                     << json(r.unmatched).dump() << "\n" << context();
    Unrecorded& unrecorded = figures_.unrecorded_per_world.back() = {};
    for (const int id : r.unrecorded) {
        const auto in_hand = world_.in_hand.find(id);
        const bool allowed = in_hand != world_.in_hand.end();
        EXPECT_TRUE(allowed) << "object " << id << " is in a bin without a row, and was not in hand at a kill\n"
                             << context();
        if (allowed) ++(in_hand->second.held ? unrecorded.held : unrecorded.released);
    }
}

void KillDuringSorting::print_figures(const History& history, std::chrono::seconds took) {
    for (const auto& row : history.objects) {
        figures_.placed_rows += row.outcome == "placed";
        figures_.dropped_rows += row.outcome == "dropped";
    }
    Unrecorded total;
    for (const auto& u : figures_.unrecorded_per_world) {
        total.released += u.released;
        total.held += u.held;
    }
    std::string steps;
    for (const auto& [step, count] : figures_.kills_by_step) steps += " " + step + "=" + std::to_string(count);
    std::printf("crash test figures: rounds %d, worlds (armsim runs) %d, wall %lld s\n"
                "  kills by last published step:%s\n"
                "  kills with a servo moving %d, with an object in the jaws %d\n"
                "  rows placed %lld, dropped %lld\n"
                "  objects in a bin without a row: %d released before the kill, %d in the jaws at it\n"
                "  kills less than %lld ms after the killed job's last row was written %d (closest %.3f ms)\n"
                "  integrity_check ok %d of %d; slowest armd start to link ready %lld ms\n",
                figures_.rounds, figures_.worlds, static_cast<long long>(took.count()), steps.c_str(),
                figures_.kills_while_moving, figures_.kills_holding, static_cast<long long>(figures_.placed_rows),
                static_cast<long long>(figures_.dropped_rows), total.released, total.held,
                static_cast<long long>(kJustAfterWriteUs / 1000), figures_.kills_just_after_a_write,
                static_cast<double>(figures_.closest_after_write_us.value_or(-1)) / 1000, figures_.integrity_ok,
                figures_.rounds,
                static_cast<long long>(figures_.slowest_start.count()));
    RecordProperty("rounds", figures_.rounds);
    RecordProperty("rows_placed", static_cast<int>(figures_.placed_rows));
    RecordProperty("released_without_row", total.released);
    RecordProperty("held_without_row", total.held);
    RecordProperty("integrity_ok", figures_.integrity_ok);
    RecordProperty("kills_while_moving", figures_.kills_while_moving);
}

TEST_F(KillDuringSorting, FiftyKillsKeepTheHistorySoundAndExact) {
    const auto started = Clock::now();
    // The checks are cumulative, so a failed round would fail every later one of its world too.
    for (int n = 0; n < kRounds && !HasFailure(); ++n) run_round(n);
    const auto took = std::chrono::duration_cast<std::chrono::seconds>(Clock::now() - started);
    print_figures(read_history(dir_ / "armd.db"), took);
}

}  // namespace
}  // namespace armd::reliability
