#include "stack_fixture.hpp"

#include <boost/asio/co_spawn.hpp>
#include <boost/asio/steady_timer.hpp>
#include <algorithm>
#include <fstream>
#include <random>

#include "arm/config_loader.hpp"
#include "motion/motion_model.hpp"
#include "sim/scenario.hpp"
#include "sorting/cancel_token.hpp"

namespace armd::sorting::testing {
namespace {

std::filesystem::path fresh_dir() {
    std::random_device seed;
    const auto dir = std::filesystem::temp_directory_path() / ("armd-sorting-" + std::to_string(seed()));
    std::filesystem::create_directories(dir);
    return dir;
}

std::filesystem::path scenario_path(const std::string& name) {
    const std::filesystem::path own = std::filesystem::path(ARMD_TEST_SCENARIOS) / name;
    return std::filesystem::exists(own) ? own : std::filesystem::path(ARMD_CONFIG_DIR) / "scenarios" / name;
}

// Under ASan the host runs several times slower, but the simulated board, on its own clock, talks
// just as fast: at the full time factor its reports outrun the Device and every reply queues
// behind them until commands time out. A sanitized build slows the board's clock instead, and
// waits as much longer for a test to finish.
#if defined(__SANITIZE_ADDRESS__)
constexpr double kHostSlowdown = 4.0;
#else
constexpr double kHostSlowdown = 1.0;
#endif

}  // namespace

Stack::Stack(StackOptions options) : dir_(fresh_dir()), config_file_(dir_ / "al5d.json") {
    std::filesystem::copy_file(ARMD_CONFIG_DIR "/al5d.json", config_file_);
    arm_ = arm::load_arm_config(config_file_).value();
    std::ifstream in(config_file_);
    const auto document = nlohmann::json::parse(in);
    sensor_ = sensor::sensor_model_from_config(document).value();
    auto config = parse_sorting_config(document, arm_).value();
    if (options.adjust) options.adjust(config);

    sim::SimOptions sim_options;
    sim_options.time_factor = options.time_factor / kHostSlowdown;
    const bool ssc32u = options.board == device::BoardKind::ssc32u;
    sim_options.board = ssc32u ? sim::BoardKind::ssc32u : sim::BoardKind::botboarduino;
    sim_ = std::make_unique<sim::SimHost>(arm_, sensor_, sim::load_scenario(scenario_path(options.scenario)).value(),
                                          sim_options);

    device::DeviceOptions device_options;
    device_options.url = (ssc32u ? "ssc32u:" : "") + sim_->pty_path();
    device_options.board_time_factor = sim_options.time_factor;
    device_options.settings = device::board_settings_from_arm(arm_);
    // Board time runs time_factor times faster than the host's heartbeat: keep the firmware's
    // watchdog well beyond the heartbeat as the board sees it.
    device_options.settings.watchdog_ms = 20000;
    device_options.settings.report_ms = 40;
    device_options.heartbeat_interval = std::chrono::milliseconds(50);
    // At a high time factor the board talks many times faster than the host's clock runs, and a
    // loaded CI host can be slow to read it: the wall-clock reply and silence limits get room.
    device_options.command_timeout = std::chrono::milliseconds(2000);
    device_options.silence_timeout = std::chrono::milliseconds(2000);
    device_ = std::make_unique<device::Device>(io_.get_executor(), device_options, arm_, sensor_);
    store_ = std::make_unique<store::Store>(store::Store::open((dir_ / "armd.sqlite").string()).value());
    service_ = std::make_unique<SortingService>(io_.get_executor(), *device_, *store_,
                                                motion::make_motion_model(arm_, {}).value(), sensor_, config,
                                                config_file_);
}

Stack::~Stack() {
    service_.reset();
    device_.reset();
    store_.reset();
    sim_.reset();
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
}

void Stack::run(std::function<boost::asio::awaitable<void>()> body, std::chrono::seconds deadline) {
    const auto allowed = std::chrono::duration_cast<std::chrono::seconds>(deadline * kHostSlowdown);
    boost::asio::steady_timer guard(io_, allowed);
    bool finished = false;
    guard.async_wait([&](boost::system::error_code ec) {
        if (ec) return;
        ADD_FAILURE() << "the test did not finish within " << allowed.count() << " s";
        io_.stop();
    });
    boost::asio::co_spawn(io_, body(), [&](std::exception_ptr error) {
        finished = true;
        guard.cancel();
        device_->stop();
        io_.stop();
        if (error) std::rethrow_exception(error);
    });
    io_.run();
    io_.restart();
    EXPECT_TRUE(finished);
}

boost::asio::awaitable<void> Stack::connect() {
    device_->start();
    const auto ready = co_await device_->wait_ready(std::chrono::seconds(20));
    EXPECT_TRUE(ready.ok()) << (ready.ok() ? "" : ready.error().message);
}

boost::asio::awaitable<JobSnapshot> Stack::run_job(JobParams params) {
    auto started = service_->start_job(params);
    EXPECT_TRUE(started.ok()) << (started.ok() ? "" : started.error().message);
    if (!started) co_return JobSnapshot{};
    auto ended = co_await service_->wait_until_idle();
    co_return ended.value_or(JobSnapshot{});
}

boost::asio::awaitable<JobSnapshot> Stack::until_job(std::function<bool(const JobSnapshot&)> accept) {
    CancelToken seen(io_.get_executor());
    std::optional<JobSnapshot> match;
    auto subscription = service_->subscribe_jobs([&](const JobSnapshot& s) {
        if (!match && accept(s)) {
            match = s;
            seen.notify();
        }
    });
    while (!match) co_await seen.wait(std::chrono::steady_clock::time_point::max());
    co_return *match;
}

std::vector<store::SortedObject> Stack::objects_of(std::int64_t job_id) {
    store::ObjectQuery query;
    query.filter.job_id = job_id;
    query.order = {store::OrderField::time, store::Direction::ascending};
    query.limit = 1000;
    auto page = store_->query_objects(query);
    EXPECT_TRUE(page.ok());
    if (!page) return {};
    auto rows = page->rows;
    std::ranges::sort(rows, {}, &store::SortedObject::id);
    return rows;
}

store::HeightClass true_class(double height_mm, const Thresholds& thresholds) {
    const double distance_m = thresholds.baseline_m - height_mm / 1000;
    return distance_m < thresholds.tall_below_m ? store::HeightClass::tall_object : store::HeightClass::short_object;
}

std::string board_name(const ::testing::TestParamInfo<device::BoardKind>& info) {
    return std::string(device::to_string(info.param));
}

}  // namespace armd::sorting::testing
