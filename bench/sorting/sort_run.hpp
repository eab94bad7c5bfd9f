#pragma once
// One sort job on the simulated arm, from a connected board to the job's end, on either board
// kind, with what the benches' figures come from: the rows it stored, the simulated time it took,
// and what crossed the line.
#include <cstdint>
#include <optional>
#include <vector>

#include "device/device_state.hpp"
#include "motion/motion_model.hpp"
#include "sensor/sensor_config.hpp"
#include "sim/simulator.hpp"
#include "sorting/sorting_config.hpp"
#include "store/records.hpp"

namespace armd::bench {

// The shipped arm, sensor and sorting config, and the default scenario (short and tall objects in
// turn).
struct SortBench {
    arm::ArmConfig arm;
    sensor::SensorModel sensor;
    sorting::SortingConfig config;
    motion::MotionModel model;
    sim::Scenario scenario;
};

SortBench load_sort_bench();

struct SortRunOptions {
    sim::BoardKind board = sim::BoardKind::botboarduino;
    std::uint32_t baud = 115'200;  // the SSC-32U's setting; armd's firmware always runs at 115200
    int objects = 16;
    double time_factor = 4.0;
    // The firmware's status report period, the moving flags' latency; none: the config's.
    std::optional<int> report_ms;
};

struct SortRun {
    std::vector<store::SortedObject> rows;
    double simulated_s = 0;  // from the job's start to its end
    std::uint64_t ir_samples = 0;
    sim::LineCounters line;  // bytes each way over the job
    device::LinkCounters counters;
};

// Exits the program with a message when the job cannot run or does not complete.
SortRun run_sort(const SortBench& bench, const SortRunOptions& options);

}  // namespace armd::bench
