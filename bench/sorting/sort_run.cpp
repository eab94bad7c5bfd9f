#include "sort_run.hpp"

#include <boost/asio/co_spawn.hpp>
#include <boost/asio/io_context.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <utility>
#include <unistd.h>

#include "arm/config_loader.hpp"
#include "sim/sim_host.hpp"
#include "sorting/sorting_service.hpp"

#include "bench_must.hpp"

namespace armd::bench {

SortBench load_sort_bench() {
    const std::string file = ARMD_CONFIG_DIR "/al5d.json";
    auto arm = must(arm::load_arm_config(file), "config");
    std::ifstream in(file);
    const auto document = nlohmann::json::parse(in);
    auto sensor = must(sensor::sensor_model_from_config(document), "sensor");
    auto config = must(sorting::parse_sorting_config(document, arm), "sorting config");
    auto model = must(motion::make_motion_model(arm, {}), "motion model");
    auto scenario = must(sim::load_scenario(ARMD_CONFIG_DIR "/scenarios/default.json"), "scenario");
    return {std::move(arm), std::move(sensor), std::move(config), std::move(model), std::move(scenario)};
}

namespace {

device::DeviceOptions device_options(const sim::SimHost& sim, const SortBench& bench, const SortRunOptions& options) {
    device::DeviceOptions device;
    const bool ssc32u = options.board == sim::BoardKind::ssc32u;
    device.url = ssc32u ? "ssc32u:" + sim.pty_path() + "?baud=" + std::to_string(options.baud) : sim.pty_path();
    device.board_time_factor = options.time_factor;
    device.settings = device::board_settings_from_arm(bench.arm);
    // The heartbeat runs on the host's clock, the watchdog on the board's, time_factor faster.
    device.settings.watchdog_ms = 20000;
    if (options.report_ms) device.settings.report_ms = *options.report_ms;
    device.heartbeat_interval = std::chrono::milliseconds(50);
    return device;
}

}  // namespace

SortRun run_sort(const SortBench& bench, const SortRunOptions& options) {
    const auto dir = std::filesystem::temp_directory_path() / ("armd-bench-sort-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    std::filesystem::copy_file(ARMD_CONFIG_DIR "/al5d.json", dir / "al5d.json",
                               std::filesystem::copy_options::overwrite_existing);

    sim::SimOptions sim_options;
    sim_options.time_factor = options.time_factor;
    sim_options.board = options.board;
    sim_options.ssc32u.baud = options.baud;
    sim::SimHost sim(bench.arm, bench.sensor, bench.scenario, sim_options);
    boost::asio::io_context io;
    device::Device device(io.get_executor(), device_options(sim, bench, options), bench.arm, bench.sensor);
    auto store = must(store::Store::open((dir / "bench.sqlite").string()), "store");
    sorting::SortingService service(io.get_executor(), device, store, bench.model, bench.sensor, bench.config,
                                    dir / "al5d.json");

    SortRun run;
    std::optional<sorting::JobSnapshot> ended;
    boost::asio::co_spawn(
        io,
        [&]() -> boost::asio::awaitable<void> {
            device.start();
            must(co_await device.wait_ready(std::chrono::seconds(20)), "connect");
            // The simulator's clock and line counters, read together on its thread.
            const auto clock_and_line = [&] {
                return sim.call([](sim::Simulator& s) { return std::pair{s.now_ms(), s.line_counters()}; });
            };
            const auto [start_ms, line] = clock_and_line();
            const auto counters = device.state().counters;
            must(service.start_job({sorting::SortMode::by_bucket, options.objects, std::nullopt}), "start");
            ended = co_await service.wait_until_idle();
            const auto [end_ms, after] = clock_and_line();
            run.simulated_s = (end_ms - start_ms) / 1000.0;
            run.line = {after.to_host - line.to_host, after.from_host - line.from_host};
            run.counters = device.state().counters;
            run.ir_samples = run.counters.ir_samples - counters.ir_samples;
        },
        [&](std::exception_ptr) {
            device.stop();
            io.stop();
        });
    io.run();
    if (!ended || ended->state != sorting::JobState::completed) {
        std::fprintf(stderr, "job did not complete: %s\n", ended ? ended->message.c_str() : "-");
        std::exit(1);
    }
    store::ObjectQuery query;
    query.filter.job_id = ended->id;
    query.limit = 1000;
    run.rows = must(store.query_objects(query), "query").rows;
    std::filesystem::remove_all(dir);
    return run;
}

}  // namespace armd::bench
