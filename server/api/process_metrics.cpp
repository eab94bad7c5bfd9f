#include "api/process_metrics.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace armd::api {
namespace {

struct ProcStat {
    double cpu_ticks = 0;    // user and system
    double start_ticks = 0;  // after boot
    double virtual_bytes = 0;
    double resident_pages = 0;
};

std::string read_file(const char* path) {
    std::ifstream in(path);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// proc(5): the command name (field 2) may hold spaces and parentheses, so the fields are
// counted from after its last ')'; the first of them is field 3.
std::optional<ProcStat> read_stat() {
    const std::string text = read_file("/proc/self/stat");
    const auto name_end = text.rfind(')');
    if (name_end == std::string::npos) return std::nullopt;
    std::istringstream rest(text.substr(name_end + 1));
    const std::vector<std::string> f{std::istream_iterator<std::string>(rest), std::istream_iterator<std::string>()};
    if (f.size() < 22) return std::nullopt;
    const auto field = [&f](std::size_t number) { return std::stod(f[number - 3]); };
    return ProcStat{field(14) + field(15), field(22), field(23), field(24)};
}

double boot_time_s() {
    std::istringstream lines(read_file("/proc/stat"));
    for (std::string key; lines >> key;) {
        if (key == "btime") {
            double seconds = 0;
            lines >> seconds;
            return seconds;
        }
    }
    return 0;
}

// Counts the descriptor of the listing itself too, as Prometheus's clients do.
double open_fds() {
    std::error_code ec;
    const auto fds = std::filesystem::directory_iterator("/proc/self/fd", ec);
    return ec ? 0 : static_cast<double>(std::distance(fds, std::filesystem::directory_iterator()));
}

}  // namespace

void add_process_metrics(Metrics& metrics) {
    auto& cpu = metrics.counter("process_cpu_seconds_total", "Total user and system CPU time spent in seconds.");
    auto& resident = metrics.gauge("process_resident_memory_bytes", "Resident memory size in bytes.");
    auto& virtual_memory = metrics.gauge("process_virtual_memory_bytes", "Virtual memory size in bytes.");
    auto& fds = metrics.gauge("process_open_fds", "Number of open file descriptors.");
    auto& start = metrics.gauge("process_start_time_seconds", "Start time of the process since unix epoch in seconds.");
    const double tick = static_cast<double>(::sysconf(_SC_CLK_TCK));
    const double page = static_cast<double>(::sysconf(_SC_PAGESIZE));
    if (const auto stat = read_stat()) start.set(boot_time_s() + stat->start_ticks / tick);
    metrics.on_collect([&cpu, &resident, &virtual_memory, &fds, tick, page] {
        fds.set(open_fds());
        const auto stat = read_stat();
        if (!stat) return;
        // The kernel keeps the total; the counter only ever catches up with it.
        if (const double total = stat->cpu_ticks / tick; total > cpu.value()) cpu.inc(total - cpu.value());
        resident.set(stat->resident_pages * page);
        virtual_memory.set(stat->virtual_bytes);
    });
}

void add_build_info(Metrics& metrics) {
    metrics.gauge("armd_build_info", "The running armd's version and compiler; always 1",
                  {{"version", ARMD_VERSION}, {"compiler", ARMD_COMPILER}})
        .set(1);
}

}  // namespace armd::api
