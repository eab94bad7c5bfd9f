#pragma once
// The board as the rest of the server sees it: one Device per arm, all I/O on the caller's
// single-threaded executor. It keeps the link up (handshake, heartbeat, reconnect with backoff),
// turns commands into checked, numbered lines matched to their replies, and keeps the one
// authoritative DeviceState, published on every change. It never decides what to do: after a
// reconnect or a board reset nothing moves until a caller says so.
#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/awaitable.hpp>
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "arm/arm_config.hpp"
#include "arm/servo_target.hpp"
#include "common/result.hpp"
#include "device/board_url.hpp"
#include "device/board_settings.hpp"
#include "device/command_error.hpp"
#include "device/device_state.hpp"
#include "device/state_publisher.hpp"
#include "sensor/sensor_config.hpp"

namespace armd::device {

using namespace std::chrono_literals;

struct DeviceOptions {
    std::string url;  // a board URL (board_url.hpp): the kind, then a port path, pty or tcp://host:port
    BoardSettings settings;
    std::chrono::milliseconds banner_timeout = 3000ms;  // an Arduino's bootloader takes ~1-2 s
    // No banner this soon after opening: the board may not have reset (DTR stayed up), so ask.
    std::chrono::milliseconds banner_ask_after = 300ms;
    std::chrono::milliseconds command_timeout = 500ms;
    std::chrono::milliseconds heartbeat_interval = 200ms;
    std::chrono::milliseconds silence_timeout = 600ms;  // no valid line for this long: link lost
    std::chrono::milliseconds reconnect_initial = 100ms;
    std::chrono::milliseconds reconnect_max = 2000ms;
    std::size_t ir_capacity = 256;
    // How much faster than the host's clock the board's runs: a simulator's time factor, 1 on a
    // real board. An SSC-32U is polled on the host's clock, so its poll periods shrink by it.
    double board_time_factor = 1.0;
};

struct CommandReply {
    std::vector<std::string> output;  // lines the command printed before its `ok`
};
using CommandResult = Result<CommandReply>;

class BoardCore;

class Device {
public:
    Device(boost::asio::any_io_executor executor, DeviceOptions options, arm::ArmConfig arm,
           sensor::SensorModel sensor);
    ~Device();
    Device(const Device&) = delete;
    Device& operator=(const Device&) = delete;

    // Connects and keeps connecting until stop(); a protocol mismatch stops it in `fault`.
    void start();
    void stop();
    // Ends the current link, if any, and starts one to `url`: the same Device, its subscribers
    // and its counters serve every board the operator connects to, of either kind. Error code:
    // "bad_url" (and the link is left as it was).
    Status connect(const std::string& url);
    BoardKind board_kind() const;
    // A new calibration: the joint angles the state reports are read through it from now on,
    // and every move is checked against its pulse ranges, which the next handshake or
    // save_settings() writes into the board's EEPROM.
    void set_arm(arm::ArmConfig arm);
    // What the board is made to hold (armd's firmware); on an SSC-32U, what armd enforces for it.
    const BoardSettings& settings() const;
    // The saved settings the board holds otherwise, written; the rest spared their EEPROM
    // cycles. Error codes: errors::link_down, errors::unsupported (an SSC-32U keeps none), the board's.
    boost::asio::awaitable<Status> save_settings();
    // This sensor's curve: the distance of every IR sample from now on is read through it.
    void set_sensor(sensor::SensorModel sensor);

    const DeviceState& state() const;
    // When the latest command line was handed to the port (its write completed): for measuring
    // the path from a request to the wire.
    std::chrono::steady_clock::time_point last_line_written() const;
    Subscription subscribe(StateObserver observer);

    // Error codes: errors::timeout.
    boost::asio::awaitable<Status> wait_ready(std::chrono::milliseconds timeout);

    // One SSC-32 group: all channels start and finish together, over at least `duration`
    // (0 = immediate unless a speed is given). Checked against the limits before it is sent.
    boost::asio::awaitable<CommandResult> move(std::vector<arm::ServoTarget> group, std::chrono::milliseconds duration);
    boost::asio::awaitable<CommandResult> limp(int channel);
    boost::asio::awaitable<CommandResult> hold();
    boost::asio::awaitable<CommandResult> clear_alarm();
    // Any command line of armd's protocol, framed with a sequence number and checksum.
    // Error code errors::unsupported on an SSC-32U, which speaks another.
    boost::asio::awaitable<CommandResult> send(std::string command);
    // The real-time `!`, sent ahead of any queued line; done when the board reports Estop.
    boost::asio::awaitable<Status> emergency_stop();
    boost::asio::awaitable<Result<StatusLine>> query_status();

    // Done when a status report newer than the call shows no channel moving. Error codes:
    // errors::timeout, errors::link_down, "stopped" (Estop or Alarm ended the motion).
    boost::asio::awaitable<Status> wait_move_finished(std::chrono::milliseconds timeout);
    // The next n IR samples (n <= ir_capacity), oldest first.
    boost::asio::awaitable<Result<std::vector<IrSample>>> wait_ir_samples(std::size_t n,
                                                                       std::chrono::milliseconds timeout);

private:
    std::shared_ptr<BoardCore> make_core(BoardKind kind) const;

    boost::asio::any_io_executor executor_;
    DeviceOptions options_;
    arm::ArmConfig arm_;
    sensor::SensorModel sensor_;
    std::shared_ptr<StatePublisher> publisher_ = std::make_shared<StatePublisher>();
    std::shared_ptr<BoardCore> core_;
};

}  // namespace armd::device
