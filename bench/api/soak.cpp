// armd_soak, the soak load of issue 8: 200 WebSocket viewers, one operator jogging and sort jobs
// running for 10 minutes together against `armd serve --sim`; no jog keepalive missed, sorting
// correct, memory flat. Prints a table of figures against those goals and exits 1 if one is not
// met. How the operator's jogs and the jobs share the arm: soak_operator.hpp.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numeric>
#include <string>
#include <thread>

#include "armd_process.hpp"
#include "bench_flags.hpp"
#include "goal_table.hpp"
#include "http_client.hpp"
#include "soak_operator.hpp"
#include "soak_sampler.hpp"
#include "soak_sorting.hpp"
#include "soak_viewers.hpp"

namespace {

using namespace std::chrono_literals;

// A viewer this long without a message was no longer served: IR alone comes ~26 times a second.
constexpr double kStarvedS = 5.0;
// Memory is judged after the first minute: by then every viewer's buffers, SQLite's page cache
// of a young database and the allocator's arenas have reached their working size. What still
// grows legitimately is small: the simulator's ground truth keeps every object fed (~0.2 kB
// each) and the database a row per object (~1 kB with its raw samples and indexes), a few
// hundred objects in 10 minutes: well under 1 MB of an RSS near 10 MB. 10 % leaves room for
// allocator noise, yet a leak of one byte per WebSocket message sent (200 viewers x ~40 a second
// for 9 minutes: ~4 MB) or per request would be far above it.
constexpr double kRssGrowthLimit = 0.10;
constexpr auto kWarmUp = 60s;

struct Options {
    std::string armd = ARMD_BINARY;
    std::filesystem::path scenario = std::filesystem::path(ARMD_SOURCE_DIR) / "bench/api/soak-scenario.json";
    int viewers = 200;
    double minutes = 10;
    double time_factor = 1;
};

Options parse(int argc, char** argv) {
    Options o;
    bench::for_each_flag(argc, argv, [&o](const std::string& flag, const std::string& value) {
        if (flag == "--armd") o.armd = value;
        else if (flag == "--scenario") o.scenario = value;
        else if (flag == "--viewers") o.viewers = std::stoi(value);
        else if (flag == "--minutes") o.minutes = std::stod(value);
        else if (flag == "--time-factor") o.time_factor = std::stod(value);
        else return false;
        return true;
    });
    if (o.viewers < 0 || o.minutes <= 0 || o.time_factor <= 0) throw std::invalid_argument("values must be positive");
    return o;
}

using bench::fixed;
using bench::percentile;

std::string of(long a, long b) { return std::to_string(a) + " of " + std::to_string(b); }

struct Run {
    std::vector<bench::ViewerStats> viewers;
    bench::OperatorResult op;
    bench::SortCheck sorting;
    std::vector<bench::Sample> samples;
    int deadman_trips = 0;
    double minutes = 0;
};

// The server's own word on a jog stopped for want of keepalives: every jog here ends by
// POST /api/jog/stop, which cancels the dead-man, so any trip is a keepalive that came too late.
int deadman_trips(const std::filesystem::path& log) {
    std::ifstream in(log);
    int trips = 0;
    for (std::string line; std::getline(in, line);) trips += line.find("event=jog.deadman") != std::string::npos;
    return trips;
}

void viewer_rows(bench::GoalTable& t, const std::vector<bench::ViewerStats>& v) {
    const auto n = static_cast<long>(v.size());
    const long subscribed = std::ranges::count_if(v, [](auto& s) { return s.subscribed; });
    const long kept = std::ranges::count_if(v, [](auto& s) { return s.subscribed && !s.lost && s.max_gap_s <= kStarvedS; });
    std::vector<double> counts;
    double worst_gap = 0;
    for (const auto& s : v) {
        if (s.subscribed) counts.push_back(static_cast<double>(s.messages));
        worst_gap = std::max(worst_gap, s.max_gap_s);
    }
    const double total = std::accumulate(counts.begin(), counts.end(), 0.0);
    t.row("viewers subscribed", of(subscribed, n), "all", subscribed == n);
    t.row("viewers kept: never dropped, never silent > 5 s", of(kept, n), "all", kept == n);
    t.row("messages received, all viewers", fixed(total, 0));
    t.row("  per viewer min / median / max", fixed(percentile(counts, 0), 0) + " / " + fixed(percentile(counts, 0.5), 0) +
                                                 " / " + fixed(percentile(counts, 1), 0));
    t.row("  longest silence of any viewer, s", fixed(worst_gap, 2), "<= 5", worst_gap <= kStarvedS);
}

void operator_rows(bench::GoalTable& t, const Run& r) {
    const auto& op = r.op;
    t.row("sort jobs (mode 2), one per turn of the arm", std::to_string(op.jobs));
    t.row("jog attempts during a job refused 409 job_running", of(op.probes_refused, op.probes), "all",
          op.probes_refused == op.probes);
    t.row("continuous jogs (base, between jobs)", std::to_string(op.jogs));
    t.row("keepalives sent / missed (POST /api/jog/keepalive)",
          std::to_string(op.keepalives_sent) + " / " + std::to_string(op.keepalives_missed), "0 missed",
          op.keepalives_sent > 0 && op.keepalives_missed == 0);
    t.row("dead-man trips (armd log jog.deadman)", std::to_string(r.deadman_trips), "0", r.deadman_trips == 0);
    t.row("jogs cut short (travel < half of speed x time)", std::to_string(op.jogs_cut_short), "0", op.jogs_cut_short == 0);
    t.row("keepalive round trip p50 / p99 / max, ms", fixed(percentile(op.keepalive_ms, 0.5), 2) + " / " +
                                                         fixed(percentile(op.keepalive_ms, 0.99), 2) + " / " +
                                                         fixed(percentile(op.keepalive_ms, 1), 2));
    t.row("operator faults (see stderr)", std::to_string(op.faults.size()), "0", op.faults.empty());
}

void sorting_rows(bench::GoalTable& t, const bench::SortCheck& s) {
    t.row("objects sorted (rows placed)", std::to_string(s.placed_rows), "> 0", s.placed_rows > 0);
    t.row("  matching the truth: bin, class, height", of(s.matched, s.placed_rows));
    t.row("  rows dropped (missed grasp, retried) / flagged", std::to_string(s.dropped_rows) + " / " + std::to_string(s.flagged_rows));
    t.row("  objects in bins / elsewhere than bin or area", std::to_string(s.in_bins) + " / " + std::to_string(s.misplaced));
    t.row("all sorted correctly", s.correct() ? "yes" : "no", "yes", s.correct());
}

// The baseline is the first sample after the warm-up (a third of a run shorter than 3 minutes).
void memory_rows(bench::GoalTable& t, const std::vector<bench::Sample>& samples, double minutes) {
    const double warm_s = std::min(std::chrono::duration<double>(kWarmUp).count(), minutes * 60 / 3);
    const auto warm = std::ranges::find_if(samples, [&](auto& s) { return s.t_s >= warm_s; });
    const long first = samples.front().rss_kb, last = samples.back().rss_kb;
    const long base = warm != samples.end() ? warm->rss_kb : last;
    const long max = std::ranges::max_element(samples, {}, &bench::Sample::rss_kb)->rss_kb;
    const double growth = base > 0 ? static_cast<double>(last - base) / static_cast<double>(base) : 1;
    const auto mb = [](long kb) { return fixed(static_cast<double>(kb) / 1024, 1); };
    t.row("VmRSS first / after warm-up / last / max, MB", mb(first) + " / " + mb(base) + " / " + mb(last) + " / " + mb(max));
    t.row("VmRSS growth after warm-up (" + fixed(warm_s, 0) + " s), %", fixed(100 * growth, 1), "< 10",
          growth < kRssGrowthLimit);
    std::vector<double> cpu;
    for (std::size_t i = 1; i < samples.size(); ++i) cpu.push_back(samples[i].cpu_pct);
    const double mean = cpu.empty() ? 0 : std::accumulate(cpu.begin(), cpu.end(), 0.0) / static_cast<double>(cpu.size());
    t.row("CPU, whole armd process, mean / max 10 s, %", fixed(mean, 1) + " / " + fixed(percentile(cpu, 1), 1));
    t.row("samples (every 10 s) over minutes", std::to_string(samples.size()) + " over " + fixed(minutes, 1));
}

bool report(const Run& r) {
    bench::GoalTable t(50, 26, 8);
    viewer_rows(t, r.viewers);
    operator_rows(t, r);
    sorting_rows(t, r.sorting);
    memory_rows(t, r.samples, r.minutes);
    return !t.failed();
}

void explain(const Run& r) {
    for (std::size_t i = 0; i < r.op.faults.size() && i < 20; ++i) std::cerr << "operator: " << r.op.faults[i] << "\n";
    if (!r.sorting.first_problem.empty()) std::cerr << "sorting: " << r.sorting.first_problem << "\n";
    for (std::size_t i = 0; i < r.viewers.size(); ++i) {
        const auto& v = r.viewers[i];
        if (!v.subscribed || v.lost || v.max_gap_s > kStarvedS)
            std::cerr << "viewer " << i << ": " << (v.error.empty() ? "silent " + fixed(v.max_gap_s, 1) + " s" : v.error) << "\n";
    }
}

// The port accepts before the simulated board has booted and answered: jobs need the link.
bool link_ready(bench::HttpClient& http, std::chrono::seconds deadline) {
    const auto until = std::chrono::steady_clock::now() + deadline;
    while (std::chrono::steady_clock::now() < until) {
        const auto r = http.get("/api/status");
        if (r.status == 200 && r.body.at("link").value("state", std::string()) == "ready") return true;
        std::this_thread::sleep_for(200ms);
    }
    return false;
}

Run soak(const Options& o, bench::ArmdProcess& armd) {
    Run r;
    r.minutes = o.minutes;
    bench::HttpClient http(armd.port(), armd.token());
    if (!link_ready(http, 30s)) std::cerr << "the link to the simulated board is not ready after 30 s; going on\n";
    bench::Sampler sampler(armd.pid(), 10s);
    bench::ViewerPool viewers(armd.port(), armd.token(), o.viewers);
    if (!viewers.wait_subscribed(30s)) std::cerr << "not every viewer subscribed within 30 s; going on\n";
    std::cerr << "viewers in; operator and jobs for " << o.minutes << " min...\n";
    r.op = bench::run_operator(http, std::chrono::seconds(static_cast<long>(o.minutes * 60)), o.time_factor);
    r.viewers = viewers.stop();
    r.samples = sampler.stop();
    try {
        r.sorting = bench::check_sorting(http);
    } catch (const std::exception& e) {
        r.sorting.first_problem = e.what();
    }
    r.deadman_trips = deadman_trips(armd.log_file());
    return r;
}

int run(const Options& o) {
    // Each viewer is a connection; so are the operator's and the check's: 256 in all.
    if (o.viewers > 250) std::cerr << "note: armd holds 256 connections in all; some viewers will be refused\n";
    bench::ArmdProcess armd(o.armd, {.scenario = o.scenario, .time_factor = o.time_factor, .log_level = "info",
                                     .db = {}, .web_root = {}, .end_with_bench = true});
    if (!armd.wait_ready(30)) {
        std::cerr << "armd did not start; see its log in " << armd.dir() << "\n";
        return 2;
    }
    const Run r = soak(o, armd);
    const bool met = report(r);
    if (!met) {
        explain(r);
        std::filesystem::copy_file(armd.log_file(), "armd_soak-armd.log", std::filesystem::copy_options::overwrite_existing);
        std::cerr << "armd's log: armd_soak-armd.log\n";
    }
    return met ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        return run(parse(argc, argv));
    } catch (const std::exception& e) {
        std::cerr << "armd_soak: " << e.what() << "\n";
        return 2;
    }
}
