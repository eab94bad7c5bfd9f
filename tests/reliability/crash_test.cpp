// Issue #8: `kill -9` of armd during sorting, 50 times. After every kill the history file passes
// PRAGMA integrity_check and agrees with the simulator's ground truth, which armsim keeps across
// the kills because it is a process of its own.
//
// The invariant, per world (one armsim run) and checked after every kill, once the arm is still:
// the `placed` rows of the jobs run against it map one to one, in order, onto the objects in its
// bins (reconcile()), with one exception that the next job resolves: an object still in the jaws
// at its release point whose row is already written (carry phase releasing), which the next job
// lets go there. Nothing else may be in a bin without a row or have a row without being in a bin,
// and an object in the jaws always has its carry record. This holds because armd keeps DTR up,
// so the restarted armd finds the board as the kill left it (servos powered, the object held),
// and because a job writes the placed row at the release point before the jaws open, in the
// transaction that marks the carry releasing (server/sorting/job_runner.cpp, job_recovery.cpp).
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
// placed object's event, which armd publishes right after the row's commit and just before it
// tells the jaws to open.
struct KillTarget {
    const char* step;
    int max_ms;
    bool from_record = false;
};
constexpr std::array kTargets{KillTarget{"starting", 60},  KillTarget{"measuring", 320},
                              KillTarget{"picking", 80},   KillTarget{"verifying", 50},
                              KillTarget{"placing", 60},   KillTarget{"placing", 3, true}};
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
    bool from_record = false;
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

struct Figures {
    int rounds = 0;
    int worlds = 0;
    int integrity_ok = 0;
    int kills_while_moving = 0;
    int kills_holding = 0;
    int kills_just_after_a_write = 0;
    std::optional<std::int64_t> closest_after_write_us;
    std::map<std::string, int> kills_by_step;
    std::map<std::string, int> carry_phase_at_kill;  // "none" when nothing was carried
    int held_at_release_with_row = 0;  // the one exception to rows = bins, resolved by the next job
    std::int64_t placed_rows = 0;
    std::int64_t dropped_rows = 0;
    std::chrono::milliseconds slowest_start{0};
};

// One armsim run: its world survives every kill of armd until a fresh one is needed.
struct World {
    std::unique_ptr<Armsim> sim;
    std::set<std::int64_t> jobs;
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
    json settle(const json& at_kill);
    void note_kill(const Kill& kill, const json& at_kill, const json& settled, const History& history);
    void note_write_gap(const History& history, std::int64_t job, const Kill& kill);
    void check_history(int n, const History& history, const json& settled);
    void check_jobs(const History& history);
    void check_rows(int n, const History& history, const json& settled);
    void check_jaws(int n, const History& history, const json& settled);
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
    ws.send({{"type", "subscribe"}, {"topics", {"job", "object"}}});
    require(ws.read_topic("subscribed").has_value(), "the job and object topics were not subscribed");
}

KillPlan KillDuringSorting::plan_kill(int n) {
    const KillTarget& target = kTargets[static_cast<std::size_t>(n) % kTargets.size()];
    const bool first_step = std::string(target.step) == "starting";
    return {target.step, first_step ? 0 : std::uniform_int_distribution(0, kMaxSortedFirst)(rng_), target.from_record,
            std::chrono::milliseconds(std::uniform_int_distribution(0, target.max_ms)(rng_))};
}

// Follows the job's transitions (and its placed objects, for a kill aimed at a row's write) until
// the plan's moment and kills armd there.
Kill KillDuringSorting::kill_as_planned(const KillPlan& plan, app::test::WebSocket& ws, Armd& armd,
                                        std::int64_t job) {
    const auto give_up = Clock::now() + 30s;
    std::string step = "starting";
    std::int64_t sorted = 0;
    auto kill_at = step == plan.step ? Clock::now() + plan.delay : Clock::time_point::max();
    for (auto end = std::min(kill_at, give_up); Clock::now() < end; end = std::min(kill_at, give_up)) {
        const auto message = ws.read(std::chrono::ceil<std::chrono::milliseconds>(end - Clock::now()));
        require(message || Clock::now() >= end, "the WebSocket closed while the job ran");
        if (!message || kill_at != Clock::time_point::max()) continue;
        const json& data = (*message)["data"];
        const std::string topic = message->value("topic", "");
        if (topic == "object" && plan.from_record && data["job_id"] == job && data["outcome"] == "placed" &&
            step == plan.step && sorted >= plan.sorted_first) {
            kill_at = Clock::now() + plan.delay;
        }
        if (topic != "job" || data["id"] != job) continue;
        require(data["status"] == "running", "the job ended before the kill: " + data.dump());
        step = data["step"];
        sorted = data["counts"]["sorted"];
        if (!plan.from_record && step == plan.step && sorted >= plan.sorted_first) kill_at = Clock::now() + plan.delay;
    }
    require(kill_at <= give_up, "the job never reached the step " + plan.step + " after " +
                                    std::to_string(plan.sorted_first) + " objects");
    const auto at = std::chrono::time_point_cast<std::chrono::microseconds>(std::chrono::system_clock::now());
    armd.kill();
    return {step, at.time_since_epoch().count()};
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

void KillDuringSorting::note_kill(const Kill& kill, const json& at_kill, const json& settled,
                                  const History& history) {
    ++figures_.rounds;
    ++figures_.kills_by_step[kill.step];
    ++figures_.carry_phase_at_kill[history.carried ? history.carried->phase : "none"];
    figures_.kills_while_moving += positions(at_kill) != positions(settled);
    figures_.kills_holding += !at_kill["held"].is_null();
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
    const History history = read_history(dir_ / "armd.db");
    note_kill(kill, at_kill, settled, history);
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
    check_jaws(n, history, settled);
}

// Every job but the newest was cut off by a kill and the next start marked it interrupted.
void KillDuringSorting::check_jobs(const History& history) {
    ASSERT_EQ(static_cast<std::int64_t>(history.jobs.size()), jobs_started_);
    for (std::size_t i = 0; i + 1 < history.jobs.size(); ++i)
        EXPECT_EQ(history.jobs[i].status, "interrupted") << "job " << history.jobs[i].id;
    EXPECT_EQ(history.jobs.back().status, "running") << "job " << history.jobs.back().id;
}

std::optional<int> held_object(const json& truth) {
    if (truth["held"].is_null()) return std::nullopt;
    return truth["held"].get<int>();
}

double height_of(const json& truth, int id) {
    for (const auto& o : truth["objects"]) {
        if (o["id"] == id) return o["height_mm"];
    }
    throw std::runtime_error("no object " + std::to_string(id) + " in the truth");
}

void KillDuringSorting::check_rows(int n, const History& history, const json& settled) {
    const auto held = held_object(settled);
    const bool row_of_held = held && history.carried && history.carried->placed_id;
    std::vector<ObjectRow> placed_rows;
    for (const auto& row : history.objects) {
        if (!world_.jobs.contains(row.job_id) || row.outcome != "placed") continue;
        if (row_of_held && row.id == *history.carried->placed_id) {
            EXPECT_NEAR(row.height_mm, height_of(settled, *held), kHeightToleranceMm)
                << "round " << n << ": the carry's placed row is not the held object's";
            continue;
        }
        placed_rows.push_back(row);
    }
    figures_.held_at_release_with_row += row_of_held;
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
    EXPECT_TRUE(r.unrecorded.empty()) << "objects in a bin without a row: " << json(r.unrecorded).dump() << "\n"
                                      << context();
}

// Whatever the jaws hold at rest is the object of the carry record, so the next job knows of it.
void KillDuringSorting::check_jaws(int n, const History& history, const json& settled) {
    const auto held = held_object(settled);
    if (!held) return;
    ASSERT_TRUE(history.carried.has_value()) << "round " << n << ": object " << *held
                                             << " is in the jaws without a carry record";
    EXPECT_NEAR(history.carried->height_mm, height_of(settled, *held), kHeightToleranceMm)
        << "round " << n << ": the carry record is not the held object's";
}

void KillDuringSorting::print_figures(const History& history, std::chrono::seconds took) {
    for (const auto& row : history.objects) {
        figures_.placed_rows += row.outcome == "placed";
        figures_.dropped_rows += row.outcome == "dropped";
    }
    std::string steps;
    for (const auto& [step, count] : figures_.kills_by_step) steps += " " + step + "=" + std::to_string(count);
    std::string phases;
    for (const auto& [phase, count] : figures_.carry_phase_at_kill) phases += " " + phase + "=" + std::to_string(count);
    std::printf("crash test figures: rounds %d, worlds (armsim runs) %d, wall %lld s\n"
                "  kills by last published step:%s\n"
                "  carry record at the kill:%s\n"
                "  kills with a servo moving %d, with an object in the jaws %d\n"
                "  rows placed %lld, dropped %lld; objects in a bin without a row 0, rows without an object 0\n"
                "  held at the release point with the row written (let go by the next job) %d\n"
                "  kills less than %lld ms after the killed job's last row was written %d (closest %.3f ms)\n"
                "  integrity_check ok %d of %d; slowest armd start to link ready %lld ms\n",
                figures_.rounds, figures_.worlds, static_cast<long long>(took.count()), steps.c_str(), phases.c_str(),
                figures_.kills_while_moving, figures_.kills_holding, static_cast<long long>(figures_.placed_rows),
                static_cast<long long>(figures_.dropped_rows), figures_.held_at_release_with_row,
                static_cast<long long>(kJustAfterWriteUs / 1000), figures_.kills_just_after_a_write,
                static_cast<double>(figures_.closest_after_write_us.value_or(-1)) / 1000, figures_.integrity_ok,
                figures_.rounds, static_cast<long long>(figures_.slowest_start.count()));
    RecordProperty("rounds", figures_.rounds);
    RecordProperty("rows_placed", static_cast<int>(figures_.placed_rows));
    RecordProperty("held_at_release_with_row", figures_.held_at_release_with_row);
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
