// The control path while the history is busy (issue 15, "Slow work never blocks the control
// loop"). Seeds a history of N objects, then:
//  - statistics over all of it in-process: from the cells (what armd answers) and from a scan
//    of the rows (how it was answered before), which must agree;
//  - against `armd serve --sim` on that history: GET /api/status, POST /api/estop (+ reset) and
//    the jog round trip (POST /api/jog/continuous + stop) first idle, then while one client
//    exports the whole history as CSV over and over and another asks for statistics over and
//    over (alternately from the cells and a scan of the rows, whose bin width the cells cannot
//    answer), and GET /api/objects/stats over all rows idle.
// Prints the figures against the goals and exits 1 when one is not met.
//   bench_history_load [--rows 1000000] [--samples 200] [--armd PATH] [--smoke]
// --smoke: 20,000 rows and 40 samples, for ctest: everything must be answered and agree, but the
// latency goals are shown without a verdict, as forty samples make no p99 and a test must not
// depend on the machine's speed.
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core/flat_buffer.hpp>
#include <boost/beast/http.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "armd_process.hpp"
#include "goal_table.hpp"
#include "http_client.hpp"
#include "store/history_reader.hpp"
#include "store/statistics.hpp"
#include "store/store.hpp"

namespace {

namespace beast = boost::beast;
namespace http = beast::http;
using Clock = std::chrono::steady_clock;
using namespace armd::store;

// p99 under load: a control request may wait for the io_context's other work and for the CPU
// that the workers and this bench's own clients share, never for a query.
constexpr double kMaxLoadedP99Ms = 25;
constexpr double kMaxStatsMs = 50;

[[noreturn]] void die(const std::string& what) {
    std::fprintf(stderr, "bench_history_load: %s\n", what.c_str());
    std::exit(2);
}

template <typename T>
T checked(armd::Result<T> result) {
    if (!result) die(result.error().code + ": " + result.error().message);
    return std::move(result).value();
}

double ms_since(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

using bench::fixed;
using bench::percentile;

// Three jobs (one per mode), objects 7 s apart in time order, in one transaction through one
// prepared statement. In time order each object's place in its cell is the next rank and the
// running sums, as Store::record_object would write them (the in-process check below compares
// the cells' statistics with the rows' to prove it); recording them one by one through the
// store takes 30 to 120 s for a million.
void seed(const std::string& path, std::size_t rows) {
    Store store = checked(Store::open(path));
    std::array<std::int64_t, 3> jobs{};
    for (int mode = 1; mode <= 3; ++mode) jobs[static_cast<std::size_t>(mode - 1)] = checked(store.create_job(mode, "{}", Timestamp{})).id;
    Database& db = store.database();
    checked(db.exec("BEGIN"));
    Statement insert = checked(db.prepare(
        "INSERT INTO objects (job_id, time_us, mode, raw_samples, distance_mm, height_mm, class, confidence,"
        " destination, cycle_time_s, outcome, height_bin, cell_rank, cell_height_sum, cell_height_sq_sum)"
        " VALUES (?, ?, ?, '[301,305,299,302,300]', ?, ?, ?, 0.9, ?, 7, ?, ?, ?, ?, ?)"));
    struct Place {
        std::int64_t rank = 0;
        double sum = 0;
        double sq_sum = 0;
    };
    std::map<std::tuple<int, std::string, std::string, std::int64_t>, Place> cells;
    std::map<std::pair<std::int64_t, std::string>, std::int64_t> job_counts;
    for (std::size_t i = 0; i < rows; ++i) {
        const int mode = static_cast<int>(i % 3) + 1;
        const bool tall = i % 2 == 1;
        const std::string height_class = i % 50 == 7 ? "unknown" : tall ? "tall" : "short";
        const std::string outcome = height_class == "unknown" ? "flagged" : i % 40 == 3 ? "dropped" : "placed";
        const double height_mm = (tall ? 55.0 : 15.0) + static_cast<double>((i * 7919) % 4000) / 100.0;
        const auto bin = static_cast<std::int64_t>(height_mm);
        Place& place = cells[{mode, height_class, outcome, bin}];
        place.rank += 1;
        place.sum += height_mm;
        place.sq_sum += height_mm * height_mm;
        const std::int64_t job = jobs[static_cast<std::size_t>(mode - 1)];
        const std::string counted = outcome == "placed" ? height_class : outcome;
        ++job_counts[{job, counted}];
        const armd::Status bound = insert.bind_all(
            {job, static_cast<std::int64_t>(i) * 7'000'000, std::int64_t{mode}, 138.0 - height_mm, height_mm,
             height_class, std::string(tall ? "bucket_right" : "bucket_left"), outcome, bin, place.rank, place.sum,
             place.sq_sum});
        if (!bound) die(bound.error().message);
        checked(insert.run());
    }
    Statement cell = checked(db.prepare("INSERT INTO object_cells (mode, class, outcome, height_bin) VALUES (?, ?, ?, ?)"));
    for (const auto& [key, place] : cells) {
        const auto& [mode, height_class, outcome, bin] = key;
        checked(cell.bind_all({std::int64_t{mode}, height_class, outcome, bin}));
        checked(cell.run());
    }
    // The jobs' own counts: a placed unknown counts as flagged.
    for (const auto& [key, n] : job_counts) {
        const auto& [job, counted] = key;
        checked(db.exec("UPDATE jobs SET short_count = short_count + " + std::to_string(counted == "short" ? n : 0) +
                        ", tall_count = tall_count + " + std::to_string(counted == "tall" ? n : 0) +
                        ", flagged_count = flagged_count + " +
                        std::to_string(counted == "flagged" || counted == "unknown" ? n : 0) +
                        ", dropped_count = dropped_count + " + std::to_string(counted == "dropped" ? n : 0) +
                        " WHERE id = " + std::to_string(job)));
    }
    checked(db.exec("COMMIT"));
}

struct StatsFigures {
    double cells_p50_ms = 0;
    double cells_max_ms = 0;
    double rows_ms = 0;
    bool agree = false;
};

bool same(const Statistics& a, const Statistics& b) {
    if (a.total != b.total || a.histogram.size() != b.histogram.size() || a.first != b.first || a.last != b.last)
        return false;
    for (std::size_t i = 0; i < a.histogram.size(); ++i) {
        if (a.histogram[i].count != b.histogram[i].count) return false;
    }
    for (std::size_t i = 0; i < a.classes.size(); ++i) {
        if (a.classes[i].count != b.classes[i].count ||
            std::abs(a.classes[i].mean_height_m - b.classes[i].mean_height_m) > 1e-12)
            return false;
    }
    return true;
}

// On a reader's connection, as armd's workers query.
StatsFigures stats_in_process(const std::string& path, int samples) {
    Database db = checked(open_reader(path));
    StatsFigures out;
    std::vector<double> times;
    Statistics cells;
    for (int i = 0; i < samples; ++i) {
        const auto start = Clock::now();
        cells = checked(statistics(db, {}, 0.005));
        times.push_back(ms_since(start));
    }
    out.cells_p50_ms = percentile(times, 0.5);
    out.cells_max_ms = percentile(times, 1.0);
    const auto start = Clock::now();
    const Statistics rows = checked(statistics_from_rows(db, {}, 0.005));
    out.rows_ms = ms_since(start);
    out.agree = same(cells, rows);
    return out;
}

// Reads the whole export through a fixed buffer; returns false if it did not complete with 200.
bool export_once(std::uint16_t port, const std::string& token, const std::atomic<bool>& stop) {
    boost::asio::io_context io;
    boost::asio::ip::tcp::socket socket(io);
    socket.connect({boost::asio::ip::make_address("127.0.0.1"), port});
    http::request<http::empty_body> request{http::verb::get, "/api/objects.csv", 11};
    request.set(http::field::host, "127.0.0.1");
    request.set("X-Api-Key", token);
    http::write(socket, request);
    beast::flat_buffer buffer;
    http::response_parser<http::buffer_body> parser;
    parser.body_limit(std::numeric_limits<std::uint64_t>::max());
    http::read_header(socket, buffer, parser);
    if (parser.get().result_int() != 200) return false;
    std::array<char, 64 * 1024> data{};
    while (!parser.is_done() && !stop) {
        parser.get().body().data = data.data();
        parser.get().body().size = data.size();
        beast::error_code ec;
        http::read(socket, buffer, parser, ec);
        if (ec && ec != http::error::need_buffer) return false;
    }
    return true;
}

struct ControlTimes {
    std::vector<double> status_ms;
    std::vector<double> estop_ms;
    std::vector<double> jog_ms;
    int failed = 0;
    std::map<std::string, int> failures;  // "POST /api/jog/continuous 422 stopped" → how often

    void fail(const std::string& what, const bench::HttpReply& reply) {
        ++failed;
        ++failures[what + " " + std::to_string(reply.status) + " " + reply.error_code()];
    }
};

// The lease, then the gripper to a known pulse (a continuous jog of a limp servo is refused);
// the link may still be coming up just after armd starts.
bool prepare(bench::HttpClient& c) {
    for (int attempt = 0; attempt < 50; ++attempt) {
        const auto lease = c.post("/api/lease", {{"holder", "bench"}});
        if (lease.status == 200 || lease.status == 201) {
            c.set_lease(lease.body.at("lease_id").get<std::string>());
            if (c.post("/api/gripper", {{"action", "open"}}).status == 200) return true;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the link's start-up
    }
    return false;
}

// The reset clears the board's alarm; its next state report clears the e-stop. The reply that
// failed, if one did.
std::optional<bench::HttpReply> recovered(bench::HttpClient& c) {
    if (auto reset = c.post("/api/estop/reset"); reset.status != 200) return reset;
    for (int attempt = 0; attempt < 100; ++attempt) {
        auto status = c.get("/api/status");
        if (status.body["device"]["estop"] == false) {
            auto gripper = c.post("/api/gripper", {{"action", "open"}});
            if (gripper.status == 200) return std::nullopt;
            return gripper;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));  // the board's report period is 40 ms
    }
    return bench::HttpReply{};
}

// `samples` of the status and the jog (and its stop), and an e-stop every fourth (then its reset,
// after which the gripper is opened again so that the next jog finds it held).
ControlTimes control_times(bench::HttpClient& c, int samples) {
    ControlTimes t;
    for (int i = 0; i < samples; ++i) {
        const auto status = c.get("/api/status");
        if (status.status == 200) t.status_ms.push_back(status.ms); else t.fail("GET /api/status", status);
        const auto jog = c.post("/api/jog/continuous", {{"joint", "gripper"}, {"direction", i % 2 ? 1 : -1}});
        if (jog.status == 200) t.jog_ms.push_back(jog.ms); else t.fail("POST /api/jog/continuous", jog);
        c.post("/api/jog/stop");
        if (i % 4 == 0) {
            const auto estop = c.post("/api/estop");
            if (estop.status == 200) t.estop_ms.push_back(estop.ms); else t.fail("POST /api/estop", estop);
            if (auto failed = recovered(c)) t.fail("recovery", *failed);
        }
    }
    return t;
}

struct Load {
    std::atomic<int> exports = 0;
    std::atomic<int> stats = 0;
    std::atomic<int> busy = 0;
    std::atomic<int> failed = 0;
};

}  // namespace

int main(int argc, char** argv) {
    std::size_t rows = 1'000'000;
    int samples = 200;
    std::string binary = ARMD_BINARY;
    bool smoke = false;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--smoke") == 0) {
            smoke = true;
            rows = 20'000;
            samples = 40;
            continue;
        }
        if (i + 1 == argc) die(std::string("missing value of ") + argv[i]);
        if (std::strcmp(argv[i], "--rows") == 0) rows = std::stoul(argv[++i]);
        else if (std::strcmp(argv[i], "--samples") == 0) samples = std::stoi(argv[++i]);
        else if (std::strcmp(argv[i], "--armd") == 0) binary = argv[++i];
        else die(std::string("unknown option ") + argv[i]);
    }
    const auto dir = std::filesystem::temp_directory_path() / ("armd-bench-history-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto db_path = dir / "history.db";
    const auto seed_start = Clock::now();
    seed(db_path.string(), rows);
    std::printf("setup: %zu rows in %.1f s\n", rows, ms_since(seed_start) / 1000);
    const StatsFigures in_process = stats_in_process(db_path.string(), 20);

    bench::ArmdArgs args;
    args.db = db_path;
    args.end_with_bench = true;
    bool failed = false;
    {
        bench::ArmdProcess armd(binary, args);
        if (!armd.wait_ready(60)) die("armd did not start; see " + armd.log_file().string());
        bench::HttpClient control(armd.port(), armd.token());
        if (!prepare(control)) die("could not take the lease and open the gripper; see " + armd.log_file().string());

        std::vector<double> stats_http;
        bench::HttpClient reader(armd.port(), armd.token(), std::chrono::seconds(60));
        for (int i = 0; i < 20; ++i) {
            const auto reply = reader.get("/api/objects/stats");
            if (reply.status == 200 && reply.body["counts"]["total"] == rows) stats_http.push_back(reply.ms);
        }
        const ControlTimes idle = control_times(control, samples);

        Load load;
        std::atomic<bool> stop = false;
        std::thread exporter([&] {
            while (!stop) {
                try {
                    if (export_once(armd.port(), armd.token(), stop)) ++load.exports; else ++load.failed;
                } catch (const std::exception&) {
                    ++load.failed;
                }
            }
        });
        std::thread statistician([&] {
            bench::HttpClient c(armd.port(), armd.token(), std::chrono::seconds(60));
            for (int i = 0; !stop; ++i) {
                const auto reply = c.get(i % 2 ? "/api/objects/stats?bin_mm=2.5" : "/api/objects/stats");
                if (reply.status == 200) ++load.stats;
                else if (reply.error_code() == "busy") ++load.busy;
                else ++load.failed;
            }
        });
        // Both loops under way before the first sample.
        while (load.stats == 0 && load.failed == 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
        const auto loaded_start = Clock::now();
        const ControlTimes loaded = control_times(control, samples);
        const double loaded_s = ms_since(loaded_start) / 1000;
        stop = true;
        exporter.join();
        statistician.join();

        std::printf("\nhistory of %zu objects; under load (%.1f s): %d exports completed, %d statistics answered, "
                    "%d busy, %d failed\n\n",
                    rows, loaded_s, load.exports.load(), load.stats.load(), load.busy.load(), load.failed.load());
        bench::GoalTable t(52, 24, 12);
        // A smoke run shows the speed goals without judging them.
        const auto speed = [&](const std::string& figure, const std::string& value, const char* goal, bool met) {
            if (smoke) t.row(figure, value, "", true); else t.row(figure, value, goal, met);
        };
        speed("statistics from the cells, in-process, p50 / max, ms",
              fixed(in_process.cells_p50_ms, 2) + " / " + fixed(in_process.cells_max_ms, 2), "p50 < 50",
              in_process.cells_p50_ms < kMaxStatsMs);
        t.row("statistics from the rows (before), in-process, ms", fixed(in_process.rows_ms, 1));
        t.row("cells and rows agree", in_process.agree ? "yes" : "NO", "yes", in_process.agree);
        const double stats_p50 = percentile(stats_http, 0.5);
        t.row("GET /api/objects/stats idle answered", std::to_string(stats_http.size()) + " of 20", "all",
              stats_http.size() == 20);
        speed("GET /api/objects/stats idle, p50 / max, ms",
              fixed(stats_p50, 2) + " / " + fixed(percentile(stats_http, 1.0), 2), "p50 < 50", stats_p50 < kMaxStatsMs);
        const auto pair = [&](const char* name, const std::vector<double>& a, const std::vector<double>& b) {
            t.row(std::string(name) + " idle p50 / p99 / max, ms", fixed(percentile(a, 0.5), 2) + " / " +
                                                                  fixed(percentile(a, 0.99), 2) + " / " +
                                                                  fixed(percentile(a, 1.0), 2));
            const double p99 = percentile(b, 0.99);
            speed(std::string(name) + " loaded p50 / p99 / max, ms",
                  fixed(percentile(b, 0.5), 2) + " / " + fixed(p99, 2) + " / " + fixed(percentile(b, 1.0), 2),
                  "p99 < 25", !b.empty() && p99 < kMaxLoadedP99Ms);
        };
        pair("/api/status", idle.status_ms, loaded.status_ms);
        pair("e-stop", idle.estop_ms, loaded.estop_ms);
        pair("jog", idle.jog_ms, loaded.jog_ms);
        const bool all_answered = idle.failed == 0 && loaded.failed == 0;
        t.row("control requests failed, idle / loaded", std::to_string(idle.failed) + " / " + std::to_string(loaded.failed),
              "0", all_answered);
        const bool loaded_really = load.exports + load.stats > 0 && load.failed == 0;
        t.row("history requests completed under load / failed",
              std::to_string(load.exports + load.stats) + " / " + std::to_string(load.failed.load()), "> 0 / 0",
              loaded_really);
        for (const auto* times : {&idle, &loaded}) {
            for (const auto& [what, n] : times->failures) {
                std::printf("%s failed: %s, %d times\n", times == &idle ? "idle" : "loaded", what.c_str(), n);
            }
        }
        // What armd said about the link, when a control request failed.
        if (idle.failed + loaded.failed > 0) {
            std::ifstream log(armd.log_file());
            for (std::string line; std::getline(log, line);) {
                if (line.find("link") != std::string::npos) std::printf("armd: %s\n", line.c_str());
            }
        }
        failed = t.failed();
    }
    std::error_code ignored;
    std::filesystem::remove_all(dir, ignored);
    return failed ? 1 : 0;
}
