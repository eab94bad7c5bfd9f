// JSON request bodies of the domain routes (server/routes: jog, move, gripper, jobs, poses,
// calibration, connection, estop, programs, statics), through handle_request into the real handlers, on a
// Domain wired as app/appliance.cpp wires it. The device is never started: the link stays down,
// so a motion request is parsed and validated, then refused (link_down, position_unknown)
// without waiting on a board. A body must never make a handler throw (a 500) or hang, and every
// refusal must be JSON naming an error code.
//
// Isolation: a fresh appliance (io_context, in-memory store, device, sorting service and its
// motion executor, server state) per input, so nothing one input starts (a job, a jog, a lease) can
// change how the next one is answered, and every crash reproduces from its input alone.
#include <boost/asio/co_spawn.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "api/builtin_routes.hpp"
#include "api/request_pipeline.hpp"
#include "route_paths.hpp"
#include "api/server.hpp"
#include "api/server_state.hpp"
#include "arm/config_loader.hpp"
#include "calibration/calibration_section.hpp"
#include "calibration/sensor_calibration_section.hpp"
#include "calibration/sensor_calibrator.hpp"
#include "calibration/servo_calibrator.hpp"
#include "device/board_settings.hpp"
#include "flash/firmware_service.hpp"
#include "motion/motion_model.hpp"
#include "programs/program_service.hpp"
#include "routes/routes.hpp"
#include "sensor/sensor_config.hpp"
#include "sorting/sorting_config.hpp"
#include "store/history_reader.hpp"
#include "store/store.hpp"

namespace {

namespace net = boost::asio;
namespace fs = std::filesystem;
using namespace armd;
using nlohmann::json;

constexpr const char* kToken = "fuzz-token-0123456789abcdef";
constexpr const char* kClient = "192.0.2.7";
// With the link down every handler answers at once; one still waiting after this never will.
constexpr auto kDeadline = std::chrono::seconds(2);

[[noreturn]] void fail(std::string_view what, std::string_view detail) {
    std::fprintf(stderr, "domain_body_fuzzer: %.*s: %.*s\n", static_cast<int>(what.size()), what.data(),
                 static_cast<int>(detail.size()), detail.data());
    std::abort();
}

template <typename T>
T must(Result<T> result, std::string_view what) {
    if (!result) fail(what, result.error().message);
    return std::move(result).value();
}

// The shipped config, loaded once as app/app_config.cpp loads it (that file belongs to the armd
// executable). It ships uncalibrated, so the nominal arm and sensor are the ones in effect.
// Teaching and calibrating save into the config file: they get a scratch copy.
struct Config {
    fs::path file;
    arm::ArmConfig arm;
    sensor::SensorModel sensor;
    sorting::SortingConfig sorting;
    motion::MotionModel motion;
    calibration::ServoCalibrationSection servos;
    calibration::SensorCalibrationSection swept;
    // The history's reader only serves GET routes, which this fuzzer never sends: one empty
    // database for every input keeps the domain wired as the app wires it.
    std::optional<store::Store> history_store;
    std::unique_ptr<store::HistoryReader> history;

    Config() : file(fs::temp_directory_path() / ("armd-fuzz-" + std::to_string(::getpid()))) {
        fs::create_directories(file);
        const fs::path database = file / "history.db";
        file /= "al5d.json";
        fs::copy_file(ARMD_FUZZ_CONFIG, file, fs::copy_options::overwrite_existing);
        arm = must(arm::load_arm_config(file), "arm config");
        std::ifstream in(file);
        const json document = json::parse(in);
        sensor = must(sensor::sensor_model_from_config(document), "sensor config");
        sorting = must(sorting::parse_sorting_config(document, arm), "sorting config");
        motion = must(motion::make_motion_model(arm, {}), "motion model");
        servos = must(calibration::parse_servo_calibration(document, arm), "servo calibration");
        swept = must(calibration::parse_sensor_calibration(document), "sensor calibration");
        history_store.emplace(must(store::Store::open(database.string()), "history store"));
        history = must(store::HistoryReader::open(database.string()), "history reader");
    }
    ~Config() {
        history.reset();
        history_store.reset();
        fs::remove_all(file.parent_path());
    }
};

const Config& config() {
    static const Config loaded;
    return loaded;
}

struct Appliance {
    explicit Appliance(const Config& c)
        : store(must(store::Store::open(":memory:"), "store")),
          device(io.get_executor(), {.settings = device::board_settings_from_arm(c.arm)}, c.arm, c.sensor),
          sorting(io.get_executor(), device, store, c.motion, c.sensor, c.sorting, c.file),
          // No image to flash: a flash request is parsed and validated, then refused (no_image)
          // before any port is opened or avrdude run.
          firmware(io.get_executor(), device, c.file.parent_path() / "no-such-image.hex",
                   flash::LinkHooks{.release_link = [this] { return release_link(); }, .restore_link = [](const std::string&) {}}),
          calibrator(device, c.file, c.arm, c.servos, [](const arm::ArmConfig&) -> Status { return Ok{}; }),
          sensor_calibrator(io.get_executor(), sorting, c.file, c.sensor, c.swept,
                            [](const sensor::SensorModel&) -> Status { return Ok{}; }),
          programs(io.get_executor(), sorting),
          domain{.executor = io.get_executor(), .arm = c.arm, .motion = c.motion, .sensor = c.sensor,
                 .store = &store, .history = c.history.get(), .device = &device, .sorting = &sorting,
                 .motion_exec = &sorting.motion(), .programs = &programs, .firmware = &firmware, .calibrator = &calibrator,
                 .sensor_calibrator = &sensor_calibrator,
                 // The real connect opens whatever port, pty or host the body names.
                 .connect = [](std::string) -> net::awaitable<Status> {
                     co_return make_error("link_refused", "the fuzzer opens no links");
                 },
                 .disconnect = [this] { return release_link(); }},
          server(io, {}, kToken),
          state(std::make_shared<api::ServerState>(io, api::ServerConfig{}, kToken)) {
        must(routes::add_routes(server, domain), "the domain routes");
        // handle_request runs on a ServerState, which the Server keeps private: the domain routes
        // are copied onto one of our own, beside the built-in routes the Server would add.
        api::add_builtin_routes(*state);
        const auto builtin = state->router.routes();
        for (const auto& route : server.router().routes()) {
            const bool is_builtin = std::ranges::any_of(builtin, [&](const api::Route& b) {
                return b.method == route.method && b.pattern == route.pattern;
            });
            if (is_builtin) continue;
            state->router.add(route.method, route.pattern, route.meta, route.handler);
            // Any method but GET may carry a body; routes without a schema must ignore it.
            if (route.method != "GET") with_body.push_back(&state->router.routes().back());
        }
    }

    Status release_link() {
        sorting.motion().cancel(make_error("link_down", "disconnected by the operator"));
        device.stop();
        return Ok{};
    }

    net::io_context io;
    store::Store store;
    device::Device device;
    sorting::SortingService sorting;
    flash::FirmwareService firmware;
    calibration::ServoCalibrator calibrator;
    calibration::SensorCalibrator sensor_calibrator;
    programs::ProgramService programs;
    routes::Domain domain;
    api::Server server;
    std::shared_ptr<api::ServerState> state;
    std::vector<const api::Route*> with_body;
};

std::optional<api::Response> answer(Appliance& app, api::RequestContext& ctx) {
    std::optional<api::Response> response;
    net::steady_timer deadline(app.io, kDeadline);
    deadline.async_wait([&](boost::system::error_code ec) {
        if (!ec) app.io.stop();
    });
    net::co_spawn(app.io, api::handle_request(*app.state, ctx), [&](std::exception_ptr error, api::Handled handled) {
        if (error) std::rethrow_exception(error);
        response = std::move(handled.response);
        app.io.stop();  // a lease taken arms its expiry timer; do not wait for it
    });
    app.io.run();
    return response;
}

bool is_error_body(const std::string& body) {
    const json parsed = json::parse(body, nullptr, false);
    if (!parsed.is_object()) return false;
    const auto error = parsed.find("error");
    if (error == parsed.end() || !error->is_object()) return false;
    const auto code = error->find("code");
    return code != error->end() && code->is_string() && !code->get<std::string>().empty();
}

// One request to the `index`th domain route that may take a body, with or without the lease.
void check_route(std::size_t index, bool with_lease, const std::string& body) {
    Appliance app(config());
    const api::Route& route = *app.with_body[index % app.with_body.size()];

    api::Request request{.method = route.method, .target = armd::fuzz::concrete_path(route.pattern),
                         .headers = {{"x-api-key", kToken}, {"content-type", "application/json"}},
                         .body = body, .client_address = kClient};
    if (with_lease) {
        auto lease = app.state->lease.take("fuzz", std::nullopt, std::nullopt, api::ControlLease::Clock::now());
        if (!lease) fail("a free lease could not be taken", lease.error().message);
        request.headers.emplace_back("x-lease-id", lease->id);
    }
    api::RequestContext ctx(std::move(request));
    const auto response = answer(app, ctx);

    const std::string what = route.method + " " + route.pattern;
    if (!response) fail(what + " did not answer within the deadline", body);
    const std::string answered = what + " answered " + std::to_string(response->status) + " " + response->body;
    if (response->status >= 500) fail(answered, body);
    if (response->status >= 300 && !is_error_body(response->body)) fail(answered + " (no error.code)", body);
    if (response->content_type == "application/json" && !response->body.empty() &&
        !json::accept(response->body))
        fail(answered + " (not JSON)", body);
}

}  // namespace

// Every route once with an empty object, with and without the lease, before any mutation: the
// seed corpus names routes by index, which shifts as routes are added, so a new route would
// otherwise wait for the mutator to find it.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
    const std::size_t routes = Appliance(config()).with_body.size();
    for (std::size_t index = 0; index < routes; ++index) {
        check_route(index, false, "{}");
        check_route(index, true, "{}");
    }
    return 0;
}

// Byte 0: bits 0-6 pick a domain route that may take a body, bit 7 whether the client holds the
// lease. The rest is the body.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    check_route(data[0] & 0x7F, (data[0] & 0x80) != 0, std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
    return 0;
}
