// GET /api/objects.csv of a million rows from `armd serve --sim`: how much armd's resident memory
// grows while it streams them, and how many rows per second reach the client. Prints the figures
// against the goals (growth < 10 MB, >= 200k rows/s) and exits 1 when one is not met.
//   bench_csv_export [--rows N] [--armd PATH]
#include <boost/asio/connect.hpp>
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
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "armd_process.hpp"
#include "store/store.hpp"

namespace {

namespace beast = boost::beast;
namespace http = beast::http;
using Clock = std::chrono::steady_clock;
using namespace armd::store;

constexpr double kMaxGrowthMb = 10;
constexpr double kMinRowsPerSecond = 200'000;
constexpr std::size_t kBatch = 100'000;

[[noreturn]] void die(const std::string& what) {
    std::fprintf(stderr, "bench_csv_export: %s\n", what.c_str());
    std::exit(2);
}

template <typename T>
T checked(armd::Result<T> result) {
    if (!result) die(result.error().code + ": " + result.error().message);
    return std::move(result).value();
}

// One running job's rows, a day apart per thousand, recorded in batches so the bench itself
// never holds them all either.
void fill(const std::filesystem::path& db, std::size_t rows) {
    Store store = checked(Store::open(db.string()));
    const Job job = checked(store.create_job(2, "{}", Timestamp{}));
    SortedObject object;
    object.job_id = job.id;
    object.mode = 2;
    object.raw_samples = {301, 305, 299, 302, 300, 298, 303};
    object.confidence = 0.9;
    object.cycle_time_s = 7;
    std::vector<SortedObject> batch;
    for (std::size_t i = 0; i < rows; ++i) {
        object.time = Timestamp(std::chrono::seconds(static_cast<std::int64_t>(i) * 7));
        const bool tall = i % 2 == 1;
        object.height_m = (tall ? 70.0 : 22.0) / 1000 + static_cast<double>(i % 97) * 1e-5;
        object.distance_m = 0.138 - object.height_m;
        object.height_class = tall ? HeightClass::tall_object : HeightClass::short_object;
        object.destination = tall ? "bucket_right" : "bucket_left";
        batch.push_back(object);
        if (batch.size() == kBatch || i + 1 == rows) {
            if (auto status = store.record_objects(batch); !status) die(status.error().message);
            batch.clear();
        }
    }
}

struct Export {
    int status = 0;
    bool chunked = false;
    std::string header_row;
    std::size_t lines = 0;
    std::size_t bytes = 0;
    double seconds = 0;
};

// Reads the body through a fixed buffer, counting lines: the client holds no more than armd.
Export fetch(std::uint16_t port, const std::string& token) {
    boost::asio::io_context io;
    boost::asio::ip::tcp::socket socket(io);
    socket.connect({boost::asio::ip::make_address("127.0.0.1"), port});
    const auto start = Clock::now();
    http::request<http::empty_body> request{http::verb::get, "/api/objects.csv", 11};
    request.set(http::field::host, "127.0.0.1");
    request.set("X-Api-Key", token);
    http::write(socket, request);
    beast::flat_buffer buffer;
    http::response_parser<http::buffer_body> parser;
    parser.body_limit(std::numeric_limits<std::uint64_t>::max());
    http::read_header(socket, buffer, parser);
    Export out;
    out.status = parser.get().result_int();
    out.chunked = parser.get().chunked();
    std::array<char, 64 * 1024> data{};
    bool in_header_row = true;
    while (!parser.is_done()) {
        parser.get().body().data = data.data();
        parser.get().body().size = data.size();
        beast::error_code ec;
        http::read(socket, buffer, parser, ec);
        if (ec && ec != http::error::need_buffer) die("reading the export: " + ec.message());
        const std::size_t n = data.size() - parser.get().body().size;
        const char* end = data.data() + n;
        for (const char* p = data.data(); p < end; ++p) {
            if (in_header_row) {
                out.header_row += *p;
                in_header_row = *p != '\n';
            }
            if (*p == '\n') ++out.lines;
        }
        out.bytes += n;
    }
    out.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return out;
}

// The largest VmRSS seen while `run` runs, sampled every 5 ms from another thread.
template <typename Run>
long peak_rss_kb(pid_t pid, Run&& run) {
    std::atomic<bool> running = true;
    std::atomic<long> peak = bench::vm_kb(pid, "VmRSS");
    std::thread sampler([&] {
        while (running) {
            peak = std::max(peak.load(), bench::vm_kb(pid, "VmRSS"));
            std::this_thread::sleep_for(std::chrono::milliseconds(5));  // the sampling period
        }
    });
    run();
    running = false;
    sampler.join();
    return std::max(peak.load(), bench::vm_kb(pid, "VmRSS"));
}

}  // namespace

int main(int argc, char** argv) {
    std::size_t rows = 1'000'000;
    std::string binary = ARMD_BINARY;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (std::strcmp(argv[i], "--rows") == 0) rows = std::stoul(argv[i + 1]);
        else if (std::strcmp(argv[i], "--armd") == 0) binary = argv[i + 1];
        else die(std::string("unknown option ") + argv[i]);
    }
    const auto dir = std::filesystem::temp_directory_path() / ("armd-bench-csv-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto fill_start = Clock::now();
    fill(dir / "history.db", rows);
    std::printf("setup: %zu rows in %.1f s\n", rows, std::chrono::duration<double>(Clock::now() - fill_start).count());

    bench::ArmdArgs args;
    args.db = dir / "history.db";
    args.end_with_bench = true;
    int failed = 0;
    {
        bench::ArmdProcess armd(binary, args);
        if (!armd.wait_ready(60)) die("armd did not start; see " + armd.log_file().string());
        const long before_kb = bench::vm_kb(armd.pid(), "VmRSS");
        Export got;
        const long peak_kb = peak_rss_kb(armd.pid(), [&] { got = fetch(armd.port(), armd.token()); });
        const double growth_mb = static_cast<double>(peak_kb - before_kb) / 1024;
        const double rate = static_cast<double>(rows) / got.seconds;
        const bool complete = got.status == 200 && got.chunked && got.lines == rows + 1 &&
                              got.header_row.starts_with("id,job_id,time_utc,");
        const bool small = growth_mb < kMaxGrowthMb;
        const bool fast = rate >= kMinRowsPerSecond;
        std::printf("export: status %d, %s, %zu lines (%zu expected), %.1f MB in %.2f s\n", got.status,
                    got.chunked ? "chunked" : "NOT chunked", got.lines, rows + 1, static_cast<double>(got.bytes) / 1e6,
                    got.seconds);
        std::printf("armd VmRSS: %.1f MB before, %.1f MB peak: grew %.1f MB (goal < %.0f MB) — %s\n",
                    static_cast<double>(before_kb) / 1024, static_cast<double>(peak_kb) / 1024, growth_mb, kMaxGrowthMb,
                    small ? "met" : "NOT met");
        std::printf("rate: %.0f rows/s (goal >= %.0f) — %s\n", rate, kMinRowsPerSecond, fast ? "met" : "NOT met");
        if (!complete) std::printf("the export was incomplete or not chunked — NOT met\n");
        failed = complete && small && fast ? 0 : 1;
    }
    std::error_code ignored;
    std::filesystem::remove_all(dir, ignored);
    return failed;
}
