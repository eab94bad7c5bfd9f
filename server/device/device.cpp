#include "device/device.hpp"

#include "device/firmware_core.hpp"
#include "device/ssc32u_core.hpp"

namespace armd::device {

namespace asio = boost::asio;

namespace {

BoardUrl board_url_or_plain(const std::string& url) {
    auto parsed = parse_board_url(url);
    return parsed ? std::move(parsed).value() : BoardUrl{BoardKind::botboarduino, url, {}, kSsc32uDefaultIrInput};
}

}  // namespace

Device::Device(asio::any_io_executor executor, DeviceOptions options, arm::ArmConfig arm, sensor::SensorModel sensor)
    : executor_(std::move(executor)), options_(std::move(options)), arm_(std::move(arm)), sensor_(std::move(sensor)) {
    const auto url = board_url_or_plain(options_.url);
    core_ = make_core(url.kind);
    core_->set_url(url);
}

Device::~Device() { core_->stop(); }

std::shared_ptr<BoardCore> Device::make_core(BoardKind kind) const {
    if (kind == BoardKind::ssc32u) return std::make_shared<Ssc32uCore>(executor_, options_, arm_, sensor_, publisher_);
    return std::make_shared<FirmwareCore>(executor_, options_, arm_, sensor_, publisher_);
}

void Device::start() { core_->start(); }
void Device::stop() { core_->stop(); }

Status Device::connect(const std::string& url) {
    auto parsed = parse_board_url(url);
    if (!parsed) return parsed.error();
    if (parsed.value().kind != core_->kind()) {
        core_->stop();
        auto next = make_core(parsed.value().kind);
        next->adopt(core_->state());
        core_ = std::move(next);
    }
    core_->connect(std::move(parsed).value());
    return Ok{};
}

BoardKind Device::board_kind() const { return core_->kind(); }

void Device::set_arm(arm::ArmConfig arm) {
    arm_ = arm;
    core_->set_arm(std::move(arm));
}

void Device::set_sensor(sensor::SensorModel sensor) {
    sensor_ = sensor;
    core_->set_sensor(std::move(sensor));
}

const BoardSettings& Device::settings() const { return core_->settings(); }
const DeviceState& Device::state() const { return core_->state(); }
std::chrono::steady_clock::time_point Device::last_line_written() const { return core_->last_line_written(); }
Subscription Device::subscribe(StateObserver observer) { return publisher_->subscribe(std::move(observer)); }

// Each call holds the core, so a coroutine suspended in it keeps the core alive, even one that a
// connect to another kind of board has replaced.
asio::awaitable<Status> Device::save_settings() {
    const auto core = core_;
    co_return co_await core->save_settings();
}

asio::awaitable<Status> Device::wait_ready(std::chrono::milliseconds timeout) {
    const auto core = core_;
    co_return co_await core->wait_ready(timeout);
}

asio::awaitable<CommandResult> Device::move(std::vector<arm::ServoTarget> group, std::chrono::milliseconds duration) {
    const auto core = core_;
    co_return co_await core->move(std::move(group), duration);
}

asio::awaitable<CommandResult> Device::limp(int channel) {
    const auto core = core_;
    if (channel < 0 || channel >= channel_count)
        co_return make_error(errors::invalid_argument, "channel " + std::to_string(channel) + " out of 0..5");
    co_return co_await core->limp(channel);
}

asio::awaitable<CommandResult> Device::hold() {
    const auto core = core_;
    co_return co_await core->hold();
}

asio::awaitable<CommandResult> Device::clear_alarm() {
    const auto core = core_;
    co_return co_await core->clear_alarm();
}

asio::awaitable<CommandResult> Device::send(std::string command) {
    const auto core = core_;
    co_return co_await core->command(std::move(command));
}

asio::awaitable<Status> Device::emergency_stop() {
    const auto core = core_;
    co_return co_await core->emergency_stop();
}

asio::awaitable<Result<StatusLine>> Device::query_status() {
    const auto core = core_;
    co_return co_await core->query_status();
}

asio::awaitable<Status> Device::wait_move_finished(std::chrono::milliseconds timeout) {
    const auto core = core_;
    co_return co_await core->wait_move_finished(timeout);
}

asio::awaitable<Result<std::vector<IrSample>>> Device::wait_ir_samples(std::size_t n,
                                                                      std::chrono::milliseconds timeout) {
    const auto core = core_;
    co_return co_await core->wait_ir_samples(n, timeout);
}

}  // namespace armd::device
