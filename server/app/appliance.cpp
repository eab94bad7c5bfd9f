#include "app/appliance.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <unistd.h>

#include "api/api_token.hpp"
#include "app/page_address.hpp"
#include "common/config_file.hpp"
#include "common/log.hpp"
#include "routes/routes.hpp"

namespace armd::app {

using boost::asio::awaitable;

namespace {

api::ServerConfig server_config(const ServeOptions& o) {
    api::ServerConfig config;
    config.address = o.address;
    config.port = o.port;
    config.web_root = o.web_root;
    config.public_reads = o.public_reads;
    config.allowed_origins = o.allowed_origins;
    config.allowed_hosts = machine_names();
    config.allowed_hosts.insert(config.allowed_hosts.end(), o.allowed_hosts.begin(), o.allowed_hosts.end());
    if (!o.tls_cert.empty()) config.tls = api::TlsFiles{o.tls_cert, o.tls_key};
    return config;
}

// The firmware counts board time, which a simulator runs time_factor times faster than the
// host's heartbeat: the watchdog is stretched by the same factor so heartbeats still arrive in
// time. The report period stays fine-grained: jobs judge a move finished from the reports, and
// at 200 ms the simulator's grasps failed.
device::DeviceOptions device_options(const AppConfig& c, double time_factor) {
    device::DeviceOptions options;
    options.settings = device::board_settings_from_arm(c.arm);
    const double factor = std::max(1.0, time_factor);
    options.settings.watchdog_ms = static_cast<int>(std::min(60000.0, options.settings.watchdog_ms * factor * 2));
    options.settings.report_ms = 40;
    options.board_time_factor = factor;
    return options;
}

// `created` is the token when this start made it, else left empty.
Result<std::string> token(const ServeOptions& o, std::string& created) {
    if (o.token_file.has_parent_path()) std::filesystem::create_directories(o.token_file.parent_path());
    return api::load_or_create_token(o.token_file, [&created](std::string_view token) {
        std::cout << "api token: " << token << std::endl;
        created = token;
    });
}

Result<store::Store> open_store(const std::filesystem::path& db) {
    if (db.has_parent_path()) std::filesystem::create_directories(db.parent_path());
    auto store = store::Store::open(db.string());
    if (!store) return make_error(store.error().code, db.string() + ": " + store.error().message);
    auto interrupted = store->mark_running_jobs_interrupted();
    if (!interrupted) return interrupted.error();
    if (*interrupted > 0) log::warn("store.interrupted_jobs", {{"count", static_cast<long long>(*interrupted)}});
    auto runs = store::mark_running_program_runs_interrupted(store->database());
    if (!runs) return runs.error();
    if (*runs > 0) log::warn("store.interrupted_program_runs", {{"count", static_cast<long long>(*runs)}});
    return store;
}

// Where a plant's view links to this cell: the address it listens on, or the machine's name when
// it listens on every address.
std::string default_page_url(const ServeOptions& o, std::uint16_t port) {
    const bool everywhere = o.address == "0.0.0.0" || o.address == "::" || o.address.empty();
    const std::string host = everywhere ? host_name() : o.address.find(':') != std::string::npos ? "[" + o.address + "]" : o.address;
    return std::string(o.tls_cert.empty() ? "http://" : "https://") + host + ":" + std::to_string(port) + "/";
}

// The config file's `mqtt` section under the --mqtt flags; nullopt when neither names a broker.
Result<std::optional<mqtt::MqttConfig>> mqtt_config(const ServeOptions& o) {
    auto text = read_text(o.config);
    if (!text) return text.error();
    const auto document = nlohmann::json::parse(*text, nullptr, false);
    auto config = mqtt::resolve_mqtt_config(document, o.mqtt, host_name());
    if (!config) return make_error(config.error().code, o.config.string() + ": " + config.error().message);
    return config;
}

}  // namespace

Result<std::unique_ptr<Appliance>> Appliance::create(boost::asio::io_context& io, const ServeOptions& options) {
    auto config = load_app_config(options.config);
    if (!config) return config.error();
    auto store = open_store(options.db);
    if (!store) return store.error();
    auto history = store::HistoryReader::open(options.db.string());
    if (!history) return make_error(history.error().code, options.db.string() + ": " + history.error().message);
    std::string created;
    auto api_token = token(options, created);
    if (!api_token) return api_token.error();
    auto app = std::unique_ptr<Appliance>(new Appliance(io, options, std::move(*config), std::move(*store),
                                                         std::move(history).value(), *api_token));
    app->created_token_ = std::move(created);
    auto mqtt = mqtt_config(options);
    if (!mqtt) return mqtt.error();
    app->mqtt_config_ = std::move(mqtt).value();
    // Without a broker no entries are written, so an outbox left by an earlier configuration stops growing.
    if (!app->mqtt_config_) {
        if (auto off = store::set_outbox_enabled(app->store_.database(), false); !off) return off.error();
    }
    if (options.sim) {
        auto scenario = sim::load_scenario(options.scenario);
        if (!scenario) return scenario.error();
        app->scenario_ = *scenario;
        app->domain_.layout = layout_from_scenario(*scenario);
        auto unit = sim::choose_unit(options.unit_file, options.unit_seed, app->config_.nominal_sensor);
        if (!unit) return unit.error();
        app->unit_ = *unit;
    }
    return app;
}

Appliance::Appliance(boost::asio::io_context& io, const ServeOptions& options, AppConfig config, store::Store store,
                     std::unique_ptr<store::HistoryReader> history, std::string token)
    : io_(io), options_(options), config_(std::move(config)), store_(std::move(store)), history_(std::move(history)) {
    domain_.executor = io.get_executor();
    domain_.arm = config_.arm;
    domain_.motion = config_.motion;
    domain_.sensor = config_.sensor;
    domain_.store = &store_;
    domain_.history = history_.get();
    domain_.layout = layout_from_poses(config_);
    domain_.connect = [this](std::string url) { return connect(std::move(url)); };
    domain_.disconnect = [this] { return disconnect(); };
    device_ = std::make_unique<device::Device>(io_.get_executor(), device_options(config_, options_.time_factor),
                                              config_.arm, config_.sensor);
    sorting_ = std::make_unique<sorting::SortingService>(io_.get_executor(), *device_, store_, config_.motion,
                                                         config_.sensor, config_.sorting, options_.config);
    domain_.device = device_.get();
    domain_.sorting = sorting_.get();
    domain_.device_url = options.device_url.value_or("");
    domain_.motion_exec = &sorting_->motion();
    programs_ = std::make_unique<programs::ProgramService>(io_.get_executor(), *sorting_);
    domain_.programs = programs_.get();
    firmware_ = std::make_unique<flash::FirmwareService>(
        io_.get_executor(), *device_, options_.firmware_hex,
        flash::LinkHooks{.release_link = [this] { return release_link("released for a firmware flash"); },
                         .restore_link = [this](const std::string& port) { attach(port); }});
    domain_.firmware = firmware_.get();
    calibrator_ = std::make_unique<calibration::ServoCalibrator>(
        *device_, options_.config, config_.nominal_arm, config_.servo_calibration,
        [this](const arm::ArmConfig& arm) { return set_arm(arm); });
    domain_.calibrator = calibrator_.get();
    sensor_calibrator_ = std::make_unique<calibration::SensorCalibrator>(
        io_.get_executor(), *sorting_, options_.config, config_.nominal_sensor, config_.sensor_calibration,
        [this](const sensor::SensorModel& sensor) { return set_sensor(sensor); });
    domain_.sensor_calibrator = sensor_calibrator_.get();
    server_ = std::make_unique<api::Server>(io, server_config(options), std::move(token));
    topics_ = std::make_unique<routes::Topics>(*server_, domain_);
    metrics_ = std::make_unique<routes::MetricsFeed>(server_->metrics(), domain_);
}

Appliance::~Appliance() = default;

Status Appliance::start() {
    if (scenario_) {
        sim::SimOptions sim_options;
        sim_options.time_factor = options_.time_factor;
        sim_options.unit = unit_;
        sim_options.board = options_.sim_board == device::BoardKind::ssc32u ? sim::BoardKind::ssc32u : sim::BoardKind::botboarduino;
        // The world is the arm as built, however armd has it calibrated.
        sim_ = std::make_unique<sim::SimHost>(config_.nominal_arm, config_.nominal_sensor, *scenario_, sim_options);
        domain_.sim_truth = [this] { return sim_->truth(); };
        domain_.sim_current_ma = [this] { return sim_->call([](sim::Simulator& s) { return s.world().current_a() * 1000; }); };
        domain_.device_url = (options_.sim_board == device::BoardKind::ssc32u ? "ssc32u:" : "") + sim_->pty_path();
        log::info("sim.started", {{"pty", sim_->pty_path()}, {"time_factor", options_.time_factor}});
    }
    if (auto added = routes::add_routes(*server_, domain_); !added) return added;
    topics_->bind();
    metrics_->bind();
    if (!domain_.device_url.empty()) {
        if (auto connected = device_->connect(domain_.device_url); !connected) return connected;
    }
    if (auto started = server_->start(); !started) return started;
    if (mqtt_config_) {
        if (mqtt_config_->page_url.empty()) mqtt_config_->page_url = default_page_url(options_, server_->port());
        auto publisher = mqtt::CellPublisher::start(io_.get_executor(), *mqtt_config_, domain_, *server_);
        if (!publisher) return publisher.error();
        mqtt_ = std::move(publisher).value();
        domain_.mqtt_state = [this] { return mqtt_ ? mqtt_->state_json() : nlohmann::json(nullptr); };
    }
    log::info("serve.listening", {{"address", options_.address}, {"port", static_cast<int>(server_->port())}});
    std::cout << "page: " << page_address(options_.address, server_->port(), !options_.tls_cert.empty(), created_token_) << std::endl;
    created_token_.clear();
    return Ok{};
}

awaitable<Status> Appliance::connect(std::string url) {
    if (sorting_->busy()) co_return make_error("job_running", "a job is running; stop it before reconnecting");
    if (firmware_->busy()) co_return make_error("flash_running", "the board is being flashed; wait for it to finish");
    if (auto board = device::parse_board_url(url); !board) co_return board.error();
    sorting_->motion().cancel(make_error("link_down", "the link is being replaced"));
    attach(std::move(url));
    co_return Ok{};
}

// The URL was checked (by serve's options, the connect route, or as the simulator's own).
void Appliance::attach(std::string url) {
    (void)device_->connect(url);
    domain_.device_url = std::move(url);
    log::info("device.connect", {{"url", domain_.device_url}});
}

Status Appliance::disconnect() {
    if (firmware_->busy()) return make_error("flash_running", "the board is being flashed; wait for it to finish");
    return release_link("disconnected by the operator");
}

Status Appliance::set_arm(const arm::ArmConfig& arm) {
    if (firmware_->busy()) return make_error("flash_running", "the board is being flashed; wait for it to finish");
    auto motion = motion::make_motion_model(arm, config_.motion.settings);
    if (!motion) return motion.error();
    if (auto set = sorting_->set_arm(arm); !set) return set;
    device_->set_arm(arm);
    config_.arm = arm;
    config_.motion = *motion;
    domain_.arm = arm;
    domain_.motion = *motion;
    return Ok{};
}

Status Appliance::set_sensor(const sensor::SensorModel& sensor) {
    if (auto set = sorting_->set_sensor(sensor); !set) return set;
    device_->set_sensor(sensor);
    config_.sensor = sensor;
    domain_.sensor = sensor;
    return Ok{};
}

Status Appliance::release_link(const std::string& why) {
    if (sorting_->busy()) return make_error("job_running", "a job is running; stop it first");
    sorting_->motion().cancel(make_error("link_down", why));
    device_->stop();
    log::info("device.disconnect", {{"url", domain_.device_url}, {"why", why}});
    return Ok{};
}

}  // namespace armd::app
