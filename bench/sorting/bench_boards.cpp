// The two boards side by side (issue 16): the same mode-2 job on the default scenario, on armd's
// firmware at 115200 baud and on a stock SSC-32U at each of its three rates, in simulated time
// with the line paced at the board's baud. Per object: the cycle time the store records (first IR
// sample of the reading to the arm back at the measure pose) and the job's time divided by its
// objects; the IR samples the host received a second; each direction's share of the line, at 10
// bits a byte. Arguments pick variants: `firmware`, `firmware-r20`, `9600`, `38400`, `115200`
// (the SSC-32U's); none runs all five. `--smoke` runs two objects on the SSC-32U at 9600 only,
// to keep the program working in the suite.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numeric>
#include <optional>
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
    std::optional<int> report_ms;  // the firmware's; none: the config's
};

// Each stored height against the scenario's object nearest it: the mean and the largest error.
std::pair<double, double> height_error_mm(const bench::SortRun& run, const sim::Scenario& scenario) {
    double sum = 0, largest = 0;
    for (const auto& row : run.rows) {
        double error = 1e9;
        for (const auto& spec : scenario.objects) error = std::min(error, std::abs(row.height_m - spec.height_m));
        sum += error;
        largest = std::max(largest, error);
    }
    return {sum / static_cast<double>(run.rows.size()) * 1000, largest * 1000};
}

void print(const Variant& v, const bench::SortRun& run, const sim::Scenario& scenario, int objects) {
    const double cycle = std::accumulate(run.rows.begin(), run.rows.end(), 0.0,
                                         [](double sum, const store::SortedObject& o) { return sum + o.cycle_time_s; }) /
                         static_cast<double>(run.rows.size());
    const auto share = [&](std::uint64_t bytes) { return 100.0 * bytes * 10.0 / v.baud / run.simulated_s; };
    const auto [mean_mm, max_mm] = height_error_mm(run, scenario);
    std::printf("%-18s %6u %5d %9.3f s %9.3f s %9.1f /s %9.1f %% %9.1f %% %5.1f/%4.1f mm %8llu %8llu\n", v.name, v.baud,
                objects, cycle, run.simulated_s / objects, run.ir_samples / run.simulated_s, share(run.line.from_host),
                share(run.line.to_host), mean_mm, max_mm, static_cast<unsigned long long>(run.counters.resends),
                static_cast<unsigned long long>(run.counters.timeouts));
}

// What one converter count is in distance where the sensor looks at the bare table, and at the
// top of the tallest object: the curve is flattest far away.
void print_resolution(const bench::SortBench& bench) {
    const double baseline = bench.config.settings.thresholds.baseline_m;
    double tallest = 0;
    for (const auto& spec : bench.scenario.objects) tallest = std::max(tallest, spec.height_m);
    std::printf("\none count in distance:");
    for (const double d : {baseline, baseline - tallest}) {
        const double v = bench.sensor.curve.volts_at(d);
        const auto mm_per = [&](double step) { return (d - bench.sensor.curve.distance_at(v + step).distance_m) * 1000; };
        std::printf("  at %.0f mm %.2f mm (10-bit) %.2f mm (8-bit);", d * 1000, mm_per(5.0 / 1024), mm_per(5.0 / 256));
    }
    std::printf("\n");
}

// The firmware twice: with the shipped report period, and at 20 ms, where its moving flags
// arrive about as soon as an SSC-32U's read-back at 38400.
const Variant kVariants[] = {
    {"firmware", "armd's firmware", sim::BoardKind::botboarduino, 115'200, std::nullopt},
    {"firmware-r20", "  ... $R=20", sim::BoardKind::botboarduino, 115'200, 20},
    {"9600", "SSC-32U", sim::BoardKind::ssc32u, 9600, std::nullopt},
    {"38400", "SSC-32U", sim::BoardKind::ssc32u, 38'400, std::nullopt},
    {"115200", "SSC-32U", sim::BoardKind::ssc32u, 115'200, std::nullopt},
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
        std::fprintf(stderr, "usage: bench_boards [--smoke] [firmware] [firmware-r20] [9600] [38400] [115200]\n");
        return 2;
    }
    const auto bench = bench::load_sort_bench();
    bench::SortRunOptions options;
    options.objects = smoke ? 2 : static_cast<int>(bench.scenario.objects.size()) * 2;
    std::printf("sort cycle on both boards, mode 2, %s, time factor %.0f, simulated seconds\n\n",
                bench.scenario.name.c_str(), options.time_factor);
    std::printf("%-18s %6s %5s %11s %11s %12s %11s %11s %12s %8s %8s\n", "board", "baud", "objs", "cycle", "job/object",
                "IR samples", "line out", "line in", "height err", "resends", "timeouts");
    for (const auto& v : variants) {
        options.board = v.board;
        options.baud = v.baud;
        options.report_ms = v.report_ms;
        const auto run = bench::run_sort(bench, options);
        if (static_cast<int>(run.rows.size()) != options.objects) {
            std::fprintf(stderr, "%s at %u: %zu objects stored of %d\n", v.name, v.baud, run.rows.size(), options.objects);
            return 1;
        }
        print(v, run, bench.scenario, options.objects);
    }
    print_resolution(bench);
    std::printf("line out: host to board; line in: board to host; each at the board's baud. height err: mean/max\n"
                "of |stored - true| over the job's objects.\n");
    return 0;
}
