#pragma once
// What every kind of board's core shares: the one DeviceState, its subscribers, the conditions
// callers await on it, and the checks a move passes before any board hears of it. One core per
// board kind derives from it: FirmwareCore for armd's own firmware, Ssc32uCore for Lynxmotion's
// SSC-32U. Device holds one at a time and swaps it when the operator connects another kind, so
// its subscribers and counters serve every board. Private to server/device.
#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/awaitable.hpp>
#include <functional>
#include <list>
#include <memory>

#include "device/device.hpp"
#include "device/pending.hpp"

namespace armd::device {

using Clock = std::chrono::steady_clock;

class BoardCore : public std::enable_shared_from_this<BoardCore> {
public:
    BoardCore(boost::asio::any_io_executor executor, DeviceOptions options, arm::ArmConfig arm,
              sensor::SensorModel sensor, std::shared_ptr<StatePublisher> publisher);
    virtual ~BoardCore() = default;
    BoardCore(const BoardCore&) = delete;
    BoardCore& operator=(const BoardCore&) = delete;

    virtual BoardKind kind() const = 0;
    virtual void start() = 0;
    virtual void stop() = 0;
    // Where start() goes; board_url.hpp has already told the kind.
    virtual void set_url(BoardUrl url) = 0;
    // Ends the link, if any, and starts one to url.
    void connect(BoardUrl url) {
        stop();
        set_url(std::move(url));
        start();
    }
    virtual boost::asio::awaitable<Status> save_settings() = 0;
    virtual boost::asio::awaitable<CommandResult> command(std::string text) = 0;
    virtual boost::asio::awaitable<CommandResult> move(std::vector<arm::ServoTarget> group,
                                                       std::chrono::milliseconds duration) = 0;
    virtual boost::asio::awaitable<CommandResult> limp(int channel) = 0;
    virtual boost::asio::awaitable<CommandResult> hold() = 0;
    virtual boost::asio::awaitable<CommandResult> clear_alarm() = 0;
    virtual boost::asio::awaitable<Status> emergency_stop() = 0;
    virtual boost::asio::awaitable<Result<StatusLine>> query_status() = 0;

    void set_arm(arm::ArmConfig arm);
    void set_sensor(sensor::SensorModel sensor) { sensor_ = std::move(sensor); }
    const BoardSettings& settings() const { return options_.settings; }
    const DeviceState& state() const { return state_; }
    Clock::time_point last_line_written() const { return last_line_written_; }
    // The counters and IR history of the core this one replaces: they belong to the Device.
    void adopt(const DeviceState& previous);

    boost::asio::awaitable<Status> wait_ready(std::chrono::milliseconds timeout);
    boost::asio::awaitable<Status> wait_move_finished(std::chrono::milliseconds timeout);
    boost::asio::awaitable<Result<std::vector<IrSample>>> wait_ir_samples(std::size_t n,
                                                                       std::chrono::milliseconds timeout);

protected:
    using Check = std::function<std::optional<Status>(const DeviceState&)>;

    void changed(EventKind kind, std::string detail = {});
    boost::asio::awaitable<Status> wait_for(Check check, std::chrono::milliseconds timeout);
    void set_link(LinkState link, std::string reason);
    void update_joint_angles();
    // The state as a status report: what query_status answers once a fresh one is in.
    StatusLine status_line() const;
    // The pulse limits, before anything reaches the wire. Error code: errors::invalid_argument.
    Status check_group(const std::vector<arm::ServoTarget>& group) const;

    boost::asio::any_io_executor executor_;
    DeviceOptions options_;
    arm::ArmConfig arm_;
    sensor::SensorModel sensor_;
    DeviceState state_;
    Clock::time_point last_line_written_{};  // when the latest command line left for the port

private:
    // A condition on the state someone awaits; evaluated after every change.
    struct Watcher {
        std::uint64_t id;
        Check check;
        std::shared_ptr<Pending<Status>> done;
    };

    std::shared_ptr<StatePublisher> publisher_;
    std::list<Watcher> watchers_;
    std::uint64_t next_watcher_id_ = 1;
};

// The link's own failure as a waiter's outcome: nothing while it is `allowed` (or ready when
// connecting is allowed), link_down otherwise.
std::optional<Status> unless_down(const DeviceState& s, LinkState allowed = LinkState::ready);

}  // namespace armd::device
