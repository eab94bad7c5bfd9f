#include "device/device.hpp"

#include "device/device_core.hpp"

namespace armd::device {

namespace asio = boost::asio;

Device::Device(asio::any_io_executor executor, DeviceOptions options, arm::ArmConfig arm, sensor::SensorModel sensor)
    : core_(std::make_shared<DeviceCore>(std::move(executor), std::move(options), std::move(arm), std::move(sensor))) {}

Device::~Device() { core_->stop(); }

void Device::start() { core_->start(); }
void Device::stop() { core_->stop(); }
void Device::connect(std::string url) { core_->connect(std::move(url)); }
void Device::set_arm(arm::ArmConfig arm) { core_->set_arm(std::move(arm)); }
void Device::set_sensor(sensor::SensorModel sensor) { core_->set_sensor(std::move(sensor)); }
const BoardSettings& Device::settings() const { return core_->settings(); }

asio::awaitable<Status> Device::save_settings() {
    const auto core = core_;
    co_return co_await core->save_settings();
}
const DeviceState& Device::state() const { return core_->state(); }
std::chrono::steady_clock::time_point Device::last_line_written() const { return core_->last_line_written(); }
Subscription Device::subscribe(StateObserver observer) { return core_->subscribe(std::move(observer)); }

// Each call holds the core, so a coroutine suspended in it keeps the core alive.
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
    co_return co_await core->command("#" + std::to_string(channel) + "P0");
}

asio::awaitable<CommandResult> Device::hold() {
    const auto core = core_;
    co_return co_await core->command("H");
}

asio::awaitable<CommandResult> Device::clear_alarm() {
    const auto core = core_;
    co_return co_await core->command("$X");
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
