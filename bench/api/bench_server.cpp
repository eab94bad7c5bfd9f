// bench_server: armd serve --sim on a free loopback port, measured against the goals of issue 6:
// /api/status throughput vs nginx on a same-sized file (wrk), IR delivery latency and the
// server's CPU share with 100 WebSocket clients, the jog command path, resident memory.
// Every phase has a fixed duration; armd and nginx are stopped before it returns. Exits 1 when a
// goal is not met (or armd did not start), 2 on any other error.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>
#include <thread>

#include "armd_process.hpp"
#include "bench_flags.hpp"
#include "goal_table.hpp"
#include "http_rate.hpp"
#include "jog_latency.hpp"
#include "ws_clients.hpp"

namespace {

using namespace std::chrono_literals;

struct Options {
    std::string armd = ARMD_BINARY;
    int wrk_seconds = 10;
    int ws_clients = 100;
    int ws_seconds = 15;
    int jogs = 200;
};

Options parse(int argc, char** argv) {
    Options o;
    bench::for_each_flag(argc, argv, [&o](const std::string& flag, const std::string& value) {
        if (flag == "--armd") o.armd = value;
        else if (flag == "--wrk-seconds") o.wrk_seconds = std::stoi(value);
        else if (flag == "--ws-clients") o.ws_clients = std::stoi(value);
        else if (flag == "--ws-seconds") o.ws_seconds = std::stoi(value);
        else if (flag == "--jogs") o.jogs = std::stoi(value);
        else return false;
        return true;
    });
    return o;
}

using bench::fixed;
using bench::percentile;

// CPU seconds of the whole process and of its main (io_context) thread over `work`.
struct CpuShare {
    double process = 0;
    double main_thread = 0;
};

template <class Work>
CpuShare cpu_share_during(pid_t pid, Work&& work) {
    const auto p0 = bench::cpu_seconds(pid).value_or(0), m0 = bench::cpu_seconds(pid, pid).value_or(0);
    const auto start = std::chrono::steady_clock::now();
    work();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return {(bench::cpu_seconds(pid).value_or(0) - p0) / wall, (bench::cpu_seconds(pid, pid).value_or(0) - m0) / wall};
}

int run(const Options& o) {
    bench::ArmdProcess armd(o.armd);
    if (!armd.wait_ready(30)) {
        std::cerr << "armd did not start; see its log in " << armd.dir() << "\n";
        return 1;
    }
    const auto status = bench::http_get_body(armd.port(), "/api/status", armd.token());
    if (!status) {
        std::cerr << "GET /api/status failed\n";
        return 1;
    }
    const bench::WrkRun wrk{1, 32, o.wrk_seconds};
    std::cerr << "wrk: armd /api/status (" << status->size() << " bytes), then nginx...\n";
    const auto armd_rps = bench::wrk_rate("http://127.0.0.1:" + std::to_string(armd.port()) + "/api/status",
                                          "X-Api-Key: " + armd.token(), wrk);
    const auto nginx_rps = bench::nginx_rate(status->size(), wrk);

    std::cerr << "idle " << o.ws_seconds << " s, then " << o.ws_clients << " WebSocket clients...\n";
    const auto idle = cpu_share_during(armd.pid(), [&] { std::this_thread::sleep_for(std::chrono::seconds(o.ws_seconds)); });
    bench::WsResult ws;
    const auto loaded = cpu_share_during(armd.pid(), [&] {
        ws = bench::run_ws_clients(armd.port(), armd.token(), o.ws_clients, std::chrono::seconds(o.ws_seconds));
    });
    const long rss_kb = bench::vm_kb(armd.pid(), "VmRSS");
    const long hwm_kb = bench::vm_kb(armd.pid(), "VmHWM");

    std::cerr << o.jogs << " continuous jogs...\n";
    const auto jogs = bench::jog_times(armd.port(), armd.token(), o.jogs);

    bench::GoalTable t(44, 22, 10);
    const double ratio = armd_rps && nginx_rps ? *armd_rps / *nginx_rps : 0;
    t.row("GET /api/status req/s (wrk -t1 -c32)", armd_rps ? fixed(*armd_rps, 0) : "failed");
    t.row("nginx, same-size static file, req/s", nginx_rps ? fixed(*nginx_rps, 0) : "failed");
    t.row("armd / nginx", fixed(ratio, 2), ">= 0.5", ratio >= 0.5);
    t.row("WS clients subscribed to ir", std::to_string(ws.subscribed) + " of " + std::to_string(ws.requested), "all",
        ws.subscribed == ws.requested);
    t.row("IR messages received (all clients)", std::to_string(ws.latency_ms.size()));
    const double p50 = percentile(ws.latency_ms, 0.5), p99 = percentile(ws.latency_ms, 0.99);
    t.row("IR publish -> receive p50 / p99, ms", fixed(p50, 3) + " / " + fixed(p99, 3), "p99 < 5", p99 >= 0 && p99 < 5);
    t.row("IR publish -> receive max, ms", fixed(percentile(ws.latency_ms, 1.0), 3));
    t.row("CPU, io_context thread, with clients, %", fixed(100 * loaded.main_thread, 1), "< 10", loaded.main_thread < 0.10);
    t.row("CPU, whole process (incl. simulator), %", fixed(100 * loaded.process, 1));
    t.row("CPU, idle before: thread / process, %", fixed(100 * idle.main_thread, 1) + " / " + fixed(100 * idle.process, 1));
    const double wire_p99 = jogs ? percentile(jogs->serial_write_ms, 0.99) : -1;
    t.row("jog request -> serial write p50, ms", jogs ? fixed(percentile(jogs->serial_write_ms, 0.5), 3) : "failed");
    t.row("  p99, ms", jogs ? fixed(wire_p99, 3) : "failed", "< 1", wire_p99 >= 0 && wire_p99 < 1);
    t.row("  max, ms", jogs ? fixed(percentile(jogs->serial_write_ms, 1.0), 3) : "failed");
    t.row("POST /api/jog/continuous round trip p50, ms", jogs ? fixed(percentile(jogs->round_trip_ms, 0.5), 3) : "failed");
    t.row("  p99, ms", jogs ? fixed(percentile(jogs->round_trip_ms, 0.99), 3) : "failed");
    t.row("  jogs answered 200", jogs ? std::to_string(jogs->round_trip_ms.size()) + " of " + std::to_string(o.jogs) : "0");
    t.row("VmRSS after the WS run / VmHWM, MB", fixed(rss_kb / 1024.0, 1) + " / " + fixed(hwm_kb / 1024.0, 1), "< 20",
        rss_kb > 0 && rss_kb < 20 * 1024);
    return t.failed() ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        return run(parse(argc, argv));
    } catch (const std::exception& e) {
        std::cerr << "bench_server: " << e.what() << "\n";
        return 2;
    }
}
