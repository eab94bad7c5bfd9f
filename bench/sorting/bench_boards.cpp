// The two boards side by side (issue 16): the same mode-2 job on the default scenario, on armd's
// firmware at 115200 baud and on a stock SSC-32U at each of its three rates, in simulated time
// with the line paced at the board's baud. Per object: the cycle time the store records (first IR
// sample of the reading to the arm back at the measure pose) and the job's time divided by its
// objects; the IR samples the host received a second; each direction's share of the line, at 10
// bits a byte. Arguments pick variants: `firmware`, `9600`, `38400`, `115200` (the SSC-32U's);
// none runs all four. `--smoke` runs two objects on the SSC-32U at 9600 only, to keep the program
// working in the suite.
#include <cstdio>
#include <cstring>
#include <numeric>
#include <string>
#include <vector>

#include "sort_run.hpp"

namespace {

using namespace armd;

struct Variant {
    const char* arg;
    const char* name;
    sim::BoardKind board;
    std::uint32_t baud;
};

void print(const Variant& v, const bench::SortRun& run, int objects) {
    const double cycle = std::accumulate(run.rows.begin(), run.rows.end(), 0.0,
                                         [](double sum, const store::SortedObject& o) { return sum + o.cycle_time_s; }) /
                         static_cast<double>(run.rows.size());
    const auto share = [&](std::uint64_t bytes) { return 100.0 * bytes * 10.0 / v.baud / run.simulated_s; };
    std::printf("%-18s %6u %5d %9.3f s %9.3f s %9.1f /s %9.1f %% %9.1f %% %8llu %8llu\n", v.name, v.baud, objects,
                cycle, run.simulated_s / objects, run.ir_samples / run.simulated_s, share(run.line.from_host),
                share(run.line.to_host), static_cast<unsigned long long>(run.counters.resends),
                static_cast<unsigned long long>(run.counters.timeouts));
}

const Variant kVariants[] = {
    {"firmware", "armd's firmware", sim::BoardKind::botboarduino, 115'200},
    {"9600", "SSC-32U", sim::BoardKind::ssc32u, 9600},
    {"38400", "SSC-32U", sim::BoardKind::ssc32u, 38'400},
    {"115200", "SSC-32U", sim::BoardKind::ssc32u, 115'200},
};

}  // namespace

int main(int argc, char** argv) {
    const bool smoke = argc > 1 && std::strcmp(argv[1], "--smoke") == 0;
    std::vector<Variant> variants;
    for (const auto& v : kVariants) {
        bool named = smoke ? std::strcmp(v.arg, "9600") == 0 : argc == 1;
        for (int i = 1; i < argc && !smoke; ++i) named = named || std::strcmp(argv[i], v.arg) == 0;
        if (named) variants.push_back(v);
    }
    if (variants.empty()) {
        std::fprintf(stderr, "usage: bench_boards [--smoke] [firmware] [9600] [38400] [115200]\n");
        return 2;
    }
    const auto bench = bench::load_sort_bench();
    bench::SortRunOptions options;
    options.objects = smoke ? 2 : static_cast<int>(bench.scenario.objects.size()) * 2;
    std::printf("sort cycle on both boards, mode 2, %s, time factor %.0f, simulated seconds\n\n",
                bench.scenario.name.c_str(), options.time_factor);
    std::printf("%-18s %6s %5s %11s %11s %12s %11s %11s %8s %8s\n", "board", "baud", "objs", "cycle", "job/object",
                "IR samples", "line out", "line in", "resends", "timeouts");
    for (const auto& v : variants) {
        options.board = v.board;
        options.baud = v.baud;
        const auto run = bench::run_sort(bench, options);
        if (static_cast<int>(run.rows.size()) != options.objects) {
            std::fprintf(stderr, "%s at %u: %zu objects stored of %d\n", v.name, v.baud, run.rows.size(), options.objects);
            return 1;
        }
        print(v, run, options.objects);
    }
    std::printf("\nline out: host to board; line in: board to host; each at the board's baud.\n");
    return 0;
}
