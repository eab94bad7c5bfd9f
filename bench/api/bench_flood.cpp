// bench_flood, issue 15's "Connections": armd serve --sim under a connection flood from ten
// loopback addresses (127.0.0.2 ... 127.0.0.11; all of 127/8 is loopback on Linux): idle
// sockets, slow-loris requests, WebSockets that never authenticate and WebSockets that flood
// messages without reading, each reconnecting shortly after the server drops it. Meanwhile an
// operator on 127.0.0.1 (token and lease, one kept-alive connection, a live WebSocket) polls,
// jogs with the dead-man and presses the emergency stop, and a reloaded page (a new connection:
// GET /, then POST /api/estop) stops the arm too. Prints a table of figures; exits 1 when a goal
// is not met (or armd did not start), 2 on any other error.
#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <boost/asio/as_tuple.hpp>
#include <boost/asio/co_spawn.hpp>
#include <boost/asio/detached.hpp>
#include <boost/asio/experimental/awaitable_operators.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/use_awaitable.hpp>
#include <boost/asio/write.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "armd_process.hpp"
#include "bench_flags.hpp"
#include "goal_table.hpp"
#include "http_client.hpp"
#include "ws_subscribe.hpp"

namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace websocket = beast::websocket;
using asio::awaitable;
using asio::ip::tcp;
using nlohmann::json;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;
using namespace asio::experimental::awaitable_operators;
constexpr auto use_tuple = asio::as_tuple(asio::use_awaitable);

// The e-stop's goal: answered within this at p99. armd answers only once the board reports
// Estop, which it can only do after the `!!` reached it, so the answer bounds the `!!` too.
constexpr double kEstopGoalMs = 100;
// The operator's stream (IR ~26 Hz) counts as kept if it never fell silent this long.
constexpr double kStreamGapGoalS = 1.0;
constexpr auto kKeepalivePeriod = 100ms;
constexpr auto kJogTime = 1500ms;
constexpr auto kDripPeriod = 1s;  // a slow-loris client's next header line

struct Options {
    std::string armd = ARMD_BINARY;
    int idle = 1000;
    int slowloris = 300;
    int ws_silent = 100;
    int ws_flood = 20;
    int peers = 10;          // attack addresses 127.0.0.2 onwards
    int rounds = 20;         // e-stops from each of the two operator clients
    double warmup_s = 3;     // attack alone before the operator acts
    int reconnect_ms = 100;  // an attack client's pause before reconnecting after a drop
};

Options parse(int argc, char** argv) {
    Options o;
    bench::for_each_flag(argc, argv, [&o](const std::string& flag, const std::string& value) {
        if (flag == "--armd") o.armd = value;
        else if (flag == "--idle") o.idle = std::stoi(value);
        else if (flag == "--slowloris") o.slowloris = std::stoi(value);
        else if (flag == "--ws-silent") o.ws_silent = std::stoi(value);
        else if (flag == "--ws-flood") o.ws_flood = std::stoi(value);
        else if (flag == "--peers") o.peers = std::stoi(value);
        else if (flag == "--rounds") o.rounds = std::stoi(value);
        else if (flag == "--warmup-s") o.warmup_s = std::stod(value);
        else if (flag == "--reconnect-ms") o.reconnect_ms = std::stoi(value);
        else return false;
        return true;
    });
    return o;
}

using bench::fixed;
using bench::percentile;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Each attack client holds one connection at a time and opens the next after the server drops it.
enum Kind { idle, slowloris, ws_silent, ws_flood, kinds };
const char* const kKindNames[kinds] = {"idle", "slow-loris", "WS never authenticating", "WS flooding"};

struct KindStats {
    int clients = 0;
    std::atomic<int> opened{0};
    std::atomic<int> connect_failed{0};
    std::atomic<int> open_now{0};
    std::mutex mutex;
    std::vector<double> lived_s;  // connections the server ended
};

class Attack {
public:
    Attack(std::uint16_t port, std::string token, const Options& o) : port_(port), token_(std::move(token)), o_(o) {}

    void start() {
        const int counts[kinds] = {o_.idle, o_.slowloris, o_.ws_silent, o_.ws_flood};
        int n = 0;
        for (int kind = 0; kind < kinds; ++kind) {
            stats_[kind].clients = counts[kind];
            for (int i = 0; i < counts[kind]; ++i, ++n) {
                const auto from = asio::ip::make_address_v4("127.0.0." + std::to_string(2 + n % o_.peers));
                asio::co_spawn(io_, client(static_cast<Kind>(kind), from, i), asio::detached);
            }
        }
        thread_ = std::thread([this] { io_.run(); });
    }

    // Connections still open are abandoned with the io_context: their lifetimes are not counted.
    void stop() {
        io_.stop();
        thread_.join();
    }

    KindStats& stats(int kind) { return stats_[kind]; }

private:
    awaitable<void> client(Kind kind, asio::ip::address_v4 from, int index) {
        asio::steady_timer pause(io_);
        for (;;) {
            tcp::socket socket(io_);
            boost::system::error_code ec;
            socket.open(tcp::v4(), ec);
            if (!ec) socket.bind({from, 0}, ec);
            if (!ec) {
                auto [connect_ec] = co_await socket.async_connect({asio::ip::make_address_v4("127.0.0.1"), port_}, use_tuple);
                ec = connect_ec;
            }
            if (ec) {
                ++stats_[kind].connect_failed;
            } else {
                auto& stats = stats_[kind];
                ++stats.opened;
                ++stats.open_now;
                const auto start = Clock::now();
                co_await hold(kind, std::move(socket), index);
                --stats.open_now;
                std::lock_guard lock(stats.mutex);
                stats.lived_s.push_back(seconds_since(start));
            }
            pause.expires_after(std::chrono::milliseconds(o_.reconnect_ms));
            co_await pause.async_wait(use_tuple);
        }
    }

    // Returns when the server ended the connection.
    awaitable<void> hold(Kind kind, tcp::socket socket, int index) {
        switch (kind) {
            case idle: {
                char scratch[512];
                co_await socket.async_read_some(asio::buffer(scratch), use_tuple);
                co_return;
            }
            case slowloris: co_await drip(socket); co_return;
            case ws_silent:
            case ws_flood: {
                bench::WsStream ws(std::move(socket));
                const std::string host = "127.0.0.1:" + std::to_string(port_);
                auto [ec] = co_await ws.async_handshake(host, "/ws", use_tuple);
                if (ec) co_return;
                if (kind == ws_silent) {
                    // Reading answers pings: only the authentication deadline ends it.
                    beast::flat_buffer buffer;
                    for (;;) {
                        auto [read_ec, n] = co_await ws.async_read(buffer, use_tuple);
                        if (read_ec) co_return;
                        buffer.clear();
                    }
                }
                co_await flood(ws, index % 2 == 1);
                co_return;
            }
            case kinds: co_return;
        }
    }

    // A header that never ends: one more line every second, the server's answer awaited meanwhile.
    awaitable<void> drip(tcp::socket& socket) {
        const std::string start = "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\n";
        auto [ec, n] = co_await asio::async_write(socket, asio::buffer(start), use_tuple);
        if (ec) co_return;
        char scratch[512];
        asio::steady_timer drip_timer(io_);
        for (;;) {
            drip_timer.expires_after(kDripPeriod);
            auto first = co_await (socket.async_read_some(asio::buffer(scratch), use_tuple) ||
                                   drip_timer.async_wait(use_tuple));
            if (first.index() == 0) co_return;  // answered or closed: either way the server ended it
            const std::string line = "X-Drip: 1\r\n";
            auto [write_ec, m] = co_await asio::async_write(socket, asio::buffer(line), use_tuple);
            if (write_ec) co_return;
        }
    }

    // Messages as fast as the socket takes them, never reading: half without authenticating
    // (junk), half with the token (a runaway page) asking to subscribe again and again, whose
    // answers pile up unread.
    awaitable<void> flood(bench::WsStream& ws, bool with_token) {
        if (with_token) {
            const std::string auth = json{{"type", "auth"}, {"token", token_}}.dump();
            auto [ec, n] = co_await ws.async_write(asio::buffer(auth), use_tuple);
            if (ec) co_return;
        }
        const std::string message = with_token
                                        ? json{{"type", "subscribe"}, {"topics", {"ir", "joints", "job"}}}.dump()
                                        : json{{"type", "junk"}, {"pad", std::string(4000, 'x')}}.dump();
        for (;;) {
            auto [ec, n] = co_await ws.async_write(asio::buffer(message), use_tuple);
            if (ec) co_return;
        }
    }

    KindStats stats_[kinds];  // before io_: frames abandoned in io_ are destroyed with it
    asio::io_context io_;
    std::thread thread_;
    std::uint16_t port_;
    std::string token_;
    const Options& o_;
};

// The operator's live stream, on its own thread as a browser's would be: every topic the page
// subscribes to, the longest silence, and whether the server ever dropped it.
class OperatorStream {
public:
    OperatorStream(std::uint16_t port, std::string token) : ws_(io_) {
        const std::string subscribe =
            json{{"type", "subscribe"}, {"topics", {"ir", "joints", "link", "job"}}, {"max_rate_hz", 50}}.dump();
        asio::co_spawn(io_, run(port, std::move(token), subscribe), asio::detached);
        thread_ = std::thread([this] { io_.run(); });
    }

    void stop() {
        asio::post(io_, [this] {
            stopping_ = true;
            beast::get_lowest_layer(ws_).close();
        });
        thread_.join();
    }

    bool subscribed = false;
    bool dropped = false;
    long messages = 0;
    double longest_gap_s = 0;

private:
    awaitable<void> run(std::uint16_t port, std::string token, std::string subscribe) {
        try {
            subscribed = co_await bench::connect_and_subscribe(ws_, port, std::move(token), std::move(subscribe));
            if (!subscribed) co_return;
            auto last = Clock::now();
            beast::flat_buffer buffer;
            for (;;) {
                co_await ws_.async_read(buffer, asio::use_awaitable);
                buffer.clear();
                ++messages;
                longest_gap_s = std::max(longest_gap_s, seconds_since(last));
                last = Clock::now();
            }
        } catch (const std::exception&) {
            dropped = !stopping_;
        }
    }

    asio::io_context io_;
    bench::WsStream ws_;
    std::thread thread_;
    bool stopping_ = false;
};

struct OperatorResult {
    std::vector<double> request_ms;  // every answered request of the kept-alive connection
    std::vector<double> estop_ms;
    std::vector<double> fresh_page_ms;   // GET / on the reloaded page's new connection
    std::vector<double> fresh_estop_ms;  // POST /api/estop right after, on that connection
    int failures = 0;
    std::vector<std::string> faults;
    int jogs = 0;
    int keepalives = 0;
};

class Operator {
public:
    Operator(std::uint16_t port, std::string token) : port_(port), token_(std::move(token)), http_(port_, token_) {}

    // Empty, or what went wrong.
    std::string prepare() {
        // The simulated board's banner comes a moment after armd listens.
        const auto deadline = Clock::now() + 20s;
        while (http_.get("/api/status").body.value("link", json::object()).value("state", "") != "ready") {
            if (Clock::now() > deadline) return "the link did not become ready";
            std::this_thread::sleep_for(100ms);
        }
        const auto lease = http_.post("/api/lease", json{{"holder", "bench_flood operator"}});
        if (lease.status != 200) return "POST /api/lease: " + std::to_string(lease.status) + " " + lease.text;
        http_.set_lease(lease.body.at("lease_id").get<std::string>());
        // A continuous jog of a servo never given a pulse is refused: the gripper gets one first.
        const auto opened = http_.post("/api/gripper", json{{"action", "open"}});
        if (opened.status != 200) return "POST /api/gripper: " + std::to_string(opened.status) + " " + opened.text;
        return "";
    }

    // Jogs first (an e-stop ends manual motion until the operator starts again), then rounds of
    // an e-stop from the kept-alive connection and one from a reloaded page, each cleared after.
    void run(int rounds) {
        jog(1);
        jog(-1);
        for (int round = 0; round < rounds; ++round) {
            poll();
            const auto stopped = ask(http_.post("/api/estop"), "operator e-stop", true);
            if (stopped) result.estop_ms.push_back(*stopped);
            reset();
            fresh_page();
            reset();
        }
    }

    OperatorResult result;

private:
    // The answer's time, or nullopt (and a fault) when it is not a 200 (with estop set, for an e-stop).
    std::optional<double> ask(const bench::HttpReply& r, const std::string& what, bool estop = false) {
        const bool ok = r.status == 200 &&
                        (!estop || (r.body.is_object() && r.body.at("device").value("estop", false)));
        if (!ok) {
            ++result.failures;
            result.faults.push_back(what + ": " + (r.status == 0 ? "no answer" : std::to_string(r.status) + " " + r.error_code()));
            return std::nullopt;
        }
        result.request_ms.push_back(r.ms);
        return r.ms;
    }

    void poll() { ask(http_.get("/api/status"), "GET /api/status"); }

    void reset() { ask(http_.post("/api/estop/reset"), "POST /api/estop/reset"); }

    // Held by the dead-man: a keepalive every 100 ms for the whole jog, then the stop.
    void jog(int direction) {
        if (!ask(http_.post("/api/jog/continuous", json{{"joint", "gripper"}, {"direction", direction}}), "jog")) return;
        ++result.jogs;
        const auto end = Clock::now() + kJogTime;
        for (auto next = Clock::now() + kKeepalivePeriod; next < end; next += kKeepalivePeriod) {
            std::this_thread::sleep_until(next);
            ++result.keepalives;
            ask(http_.post("/api/jog/keepalive"), "keepalive");
        }
        ask(http_.post("/api/jog/stop"), "jog stop");
    }

    // A reloaded page: a new connection, the page without a token, then the e-stop with it.
    void fresh_page() {
        bench::HttpClient page(port_, "");
        const auto loaded = page.get("/");
        if (loaded.status != 200) {
            ++result.failures;
            result.faults.push_back("fresh GET /: " + (loaded.status == 0 ? std::string("no answer") : std::to_string(loaded.status)));
        } else {
            result.fresh_page_ms.push_back(loaded.ms);
        }
        page.set_token(token_);
        const auto stopped = page.post("/api/estop");
        const bool ok = stopped.status == 200 && stopped.body.is_object() && stopped.body.at("device").value("estop", false);
        if (!ok) {
            ++result.failures;
            result.faults.push_back("fresh e-stop: " + (stopped.status == 0 ? std::string("no answer") : std::to_string(stopped.status) + " " + stopped.error_code()));
            return;
        }
        result.fresh_estop_ms.push_back(stopped.ms);
    }

    std::uint16_t port_;
    std::string token_;
    bench::HttpClient http_;
};

// armd_connections_closed_total{reason="..."} from /metrics; -1 if armd has no such figure.
double closed_total(const std::string& metrics, const std::string& reason) {
    std::smatch match;
    const std::regex line("armd_connections_closed_total\\{reason=\"" + reason + "\"\\} ([0-9.e+]+)");
    return std::regex_search(metrics, match, line) ? std::stod(match[1]) : -1;
}

std::string count_or_na(double value) { return value < 0 ? "n/a" : fixed(value, 0); }

// Descriptors for every attack socket and a margin for the operator's.
void raise_fd_limit(const Options& o) {
    rlimit limit{};
    ::getrlimit(RLIMIT_NOFILE, &limit);
    const rlim_t needed = static_cast<rlim_t>(o.idle + o.slowloris + o.ws_silent + o.ws_flood + 256);
    limit.rlim_cur = std::max(limit.rlim_cur, std::min(limit.rlim_max, needed));
    ::setrlimit(RLIMIT_NOFILE, &limit);
    if (limit.rlim_cur < needed) throw std::runtime_error("RLIMIT_NOFILE hard limit too low for the attack");
}

std::string lived(KindStats& s) {
    std::lock_guard lock(s.mutex);
    if (s.lived_s.empty()) return "none ended";
    return fixed(percentile(s.lived_s, 0.5), 2) + " / " + fixed(percentile(s.lived_s, 0.99), 2) + " / " +
           fixed(percentile(s.lived_s, 1.0), 2);
}

int run(const Options& o) {
    raise_fd_limit(o);
    const auto web = std::filesystem::temp_directory_path() / ("bench-flood-web-" + std::to_string(::getpid()));
    std::filesystem::create_directories(web);
    std::ofstream(web / "index.html") << "<!doctype html><title>armd</title><p>the page\n";
    bench::ArmdArgs args;
    args.web_root = web;
    args.end_with_bench = true;
    bench::ArmdProcess armd(o.armd, args);
    if (!armd.wait_ready(30)) {
        std::cerr << "armd did not start; see its log in " << armd.dir() << "\n";
        return 1;
    }
    Operator op(armd.port(), armd.token());
    if (const auto failed = op.prepare(); !failed.empty()) {
        std::cerr << "the operator could not start: " << failed << "\n";
        return 1;
    }
    OperatorStream stream(armd.port(), armd.token());

    std::cerr << "flood: " << o.idle << " idle, " << o.slowloris << " slow-loris, " << o.ws_silent
              << " silent WS, " << o.ws_flood << " flooding WS from " << o.peers << " addresses...\n";
    const double cpu0 = bench::cpu_seconds(armd.pid()).value_or(0);
    const auto attack_start = Clock::now();
    Attack attack(armd.port(), armd.token(), o);
    attack.start();
    std::this_thread::sleep_for(std::chrono::duration<double>(o.warmup_s));
    std::cerr << o.rounds << " rounds of the operator...\n";
    op.run(o.rounds);
    const long rss_kb = bench::vm_kb(armd.pid(), "VmRSS");
    const double attack_s = seconds_since(attack_start);
    const double cpu = (bench::cpu_seconds(armd.pid()).value_or(0) - cpu0) / attack_s;
    int open_at_end[kinds];
    for (int kind = 0; kind < kinds; ++kind) open_at_end[kind] = attack.stats(kind).open_now;
    attack.stop();
    stream.stop();
    bench::HttpClient after(armd.port(), armd.token());
    const std::string metrics = after.get("/metrics").text;
    const long hwm_kb = bench::vm_kb(armd.pid(), "VmHWM");
    std::filesystem::remove_all(web);

    const auto& r = op.result;
    bench::GoalTable t(52, 30, 10);
    t.row("attack, s (operator from " + fixed(o.warmup_s, 0) + " s on)", fixed(attack_s, 1));
    for (int kind = 0; kind < kinds; ++kind) {
        auto& s = attack.stats(kind);
        t.row(std::string(kKindNames[kind]) + ": clients / opened / open at end",
              std::to_string(s.clients) + " / " + std::to_string(s.opened.load()) + " / " + std::to_string(open_at_end[kind]));
        t.row("  lived p50 / p99 / max, s", lived(s));
    }
    t.row("operator requests answered (kept-alive connection)", std::to_string(r.request_ms.size()));
    t.row("  latency p50 / p99 / max, ms", fixed(percentile(r.request_ms, 0.5), 2) + " / " +
                                               fixed(percentile(r.request_ms, 0.99), 2) + " / " +
                                               fixed(percentile(r.request_ms, 1.0), 2));
    t.row("  jogs / keepalives (gripper, dead-man 300 ms)", std::to_string(r.jogs) + " / " + std::to_string(r.keepalives));
    const double op_p99 = percentile(r.estop_ms, 0.99);
    t.row("e-stop, kept-alive operator: answered", std::to_string(r.estop_ms.size()) + " of " + std::to_string(o.rounds), "all",
          static_cast<int>(r.estop_ms.size()) == o.rounds);
    t.row("  p50 / p99, ms", fixed(percentile(r.estop_ms, 0.5), 2) + " / " + fixed(op_p99, 2), "p99 < 100",
          op_p99 >= 0 && op_p99 < kEstopGoalMs);
    t.row("reloaded page: GET / answered 200", std::to_string(r.fresh_page_ms.size()) + " of " + std::to_string(o.rounds), "all",
          static_cast<int>(r.fresh_page_ms.size()) == o.rounds);
    t.row("  GET / p50 / p99, ms", fixed(percentile(r.fresh_page_ms, 0.5), 2) + " / " + fixed(percentile(r.fresh_page_ms, 0.99), 2));
    const double fresh_p99 = percentile(r.fresh_estop_ms, 0.99);
    t.row("  then e-stop answered", std::to_string(r.fresh_estop_ms.size()) + " of " + std::to_string(o.rounds), "all",
          static_cast<int>(r.fresh_estop_ms.size()) == o.rounds);
    t.row("  e-stop p50 / p99, ms", fixed(percentile(r.fresh_estop_ms, 0.5), 2) + " / " + fixed(fresh_p99, 2), "p99 < 100",
          fresh_p99 >= 0 && fresh_p99 < kEstopGoalMs);
    t.row("operator requests failed", std::to_string(r.failures), "0", r.failures == 0);
    t.row("operator's WebSocket: subscribed, kept", std::string(stream.subscribed ? "yes" : "no") + ", " +
                                                        (stream.dropped ? "dropped" : "kept"),
          "yes, kept", stream.subscribed && !stream.dropped);
    t.row("  messages / longest silence, s", std::to_string(stream.messages) + " / " + fixed(stream.longest_gap_s, 2),
          "< 1 s", stream.subscribed && stream.longest_gap_s < kStreamGapGoalS);
    t.row("armd CPU during the attack, % of one core", fixed(100 * cpu, 0));
    t.row("armd VmRSS at the end / VmHWM, MB", fixed(rss_kb / 1024.0, 1) + " / " + fixed(hwm_kb / 1024.0, 1));
    t.row("armd closed: displaced per address / global",
          count_or_na(closed_total(metrics, "displaced_peer")) + " / " + count_or_na(closed_total(metrics, "displaced_global")));
    t.row("  refused per address / full", count_or_na(closed_total(metrics, "refused_peer")) + " / " +
                                              count_or_na(closed_total(metrics, "refused_full")));
    t.row("  header / idle / WS auth / WS idle timeouts",
          count_or_na(closed_total(metrics, "header_timeout")) + " / " + count_or_na(closed_total(metrics, "idle_timeout")) +
              " / " + count_or_na(closed_total(metrics, "ws_auth_timeout")) + " / " +
              count_or_na(closed_total(metrics, "ws_idle_timeout")));
    for (std::size_t i = 0; i < r.faults.size() && i < 10; ++i) std::cerr << "fault: " << r.faults[i] << "\n";
    return t.failed() ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        return run(parse(argc, argv));
    } catch (const std::exception& e) {
        std::cerr << "bench_flood: " << e.what() << "\n";
        return 2;
    }
}
