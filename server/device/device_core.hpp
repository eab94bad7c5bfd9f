#pragma once
// Device's implementation, shared with its own coroutines and handlers so that they can outlive
// a Device destroyed while they are suspended. Private to server/device.
#include <boost/asio/steady_timer.hpp>
#include <array>
#include <deque>
#include <list>

#include "device/device.hpp"
#include "device/line_framing.hpp"
#include "device/pending.hpp"
#include "device/transport.hpp"

namespace armd::device {

using Clock = std::chrono::steady_clock;

// Why a ready session stops waiting: the link went away or the board restarted under it.
enum class Interrupt { lost, board_reset };

struct Session {
    std::unique_ptr<ByteStream> stream;
    LineSplitter splitter;
    std::array<char, 512> read_buffer{};
    std::list<std::string> writes;  // a list: the front is being written and must not move
    bool writing = false;
    Clock::time_point last_line{};
    Clock::time_point last_heartbeat{};
    std::shared_ptr<Pending<Result<BannerLine>>> banner;  // set while the handshake expects one
    std::shared_ptr<Pending<Interrupt>> interrupt;         // set while ready
    std::uint64_t banners = 0;         // board starts seen
    bool banner_asked = false;         // the handshake's $I is in flight: a banner answers it
};

class DeviceCore : public std::enable_shared_from_this<DeviceCore> {
public:
    DeviceCore(boost::asio::any_io_executor executor, DeviceOptions options, arm::ArmConfig arm,
               sensor::SensorModel sensor);

    void start();
    void stop();
    void connect(std::string url);
    void set_arm(arm::ArmConfig arm);
    void set_sensor(sensor::SensorModel sensor) { sensor_ = std::move(sensor); }
    const BoardSettings& settings() const { return options_.settings; }
    boost::asio::awaitable<Status> save_settings();

    const DeviceState& state() const { return state_; }
    Clock::time_point last_line_written() const { return last_line_written_; }
    Subscription subscribe(StateObserver observer) { return publisher_.subscribe(std::move(observer)); }

    boost::asio::awaitable<CommandResult> command(std::string text, bool during_handshake = false);
    boost::asio::awaitable<CommandResult> move(std::vector<arm::ServoTarget> group, std::chrono::milliseconds duration);
    boost::asio::awaitable<Status> emergency_stop();
    boost::asio::awaitable<Result<StatusLine>> query_status();
    boost::asio::awaitable<Status> wait_ready(std::chrono::milliseconds timeout);
    boost::asio::awaitable<Status> wait_move_finished(std::chrono::milliseconds timeout);
    boost::asio::awaitable<Result<std::vector<IrSample>>> wait_ir_samples(std::size_t n,
                                                                       std::chrono::milliseconds timeout);

private:
    struct Request {
        std::string text;
        std::shared_ptr<Pending<CommandResult>> done;
    };
    struct InFlight {
        std::uint16_t seq;
        std::shared_ptr<Pending<CommandResult>> done;
        std::vector<std::string> output;
        std::string text;
        int resends = 0;
    };
    // A condition on the state someone awaits; evaluated after every change.
    struct Watcher {
        std::uint64_t id;
        std::function<std::optional<Status>(const DeviceState&)> check;
        std::shared_ptr<Pending<Status>> done;
    };

    // Connection lifecycle (device_connection.cpp).
    boost::asio::awaitable<void> run(std::uint64_t generation);
    boost::asio::awaitable<bool> run_session(std::unique_ptr<ByteStream> stream);
    boost::asio::awaitable<void> monitor(std::uint64_t generation);
    // Whether the loops of start() number `generation` should go on: a stop, or a stop and a
    // new start while they were suspended, ends them.
    bool current(std::uint64_t generation) const { return running_ && generation == generation_; }
    boost::asio::awaitable<void> sleep_for(std::chrono::milliseconds delay);
    void open_session(std::unique_ptr<ByteStream> stream);
    void link_lost(const std::string& reason);
    void set_link(LinkState link, std::string reason);

    // Handshake (device_handshake.cpp).
    boost::asio::awaitable<Status> handshake(bool expect_banner);
    boost::asio::awaitable<Result<BannerLine>> await_banner();
    boost::asio::awaitable<std::optional<Result<BannerLine>>> ask_banner(
        std::shared_ptr<Session> session, std::shared_ptr<Pending<Result<BannerLine>>> waiter);
    boost::asio::awaitable<Status> configure();
    boost::asio::awaitable<Status> write_saved_settings(bool during_handshake);

    // Bytes and lines (device_io.cpp).
    void start_read(const std::shared_ptr<Session>& session);
    void on_read(const std::shared_ptr<Session>& session, boost::system::error_code ec, std::size_t n);
    void write(std::string bytes, bool urgent);
    void pump_writes(const std::shared_ptr<Session>& session);
    void handle_line(const std::string& line);
    void on_reply(const ReplyLine& reply);
    void on_banner(const BannerLine& banner);
    void on_status(const StatusLine& status);
    void on_ir(const IrLine& ir);
    void on_alarm(const AlarmLine& alarm);

    // Requests and waiters (device_requests.cpp).
    void pump_commands();
    // (Re)sends the line in flight under a fresh sequence number and starts its reply timer.
    void send_in_flight();
    // Sends the line in flight again if it has tries left; false once it has used them all.
    bool resend_in_flight();
    void finish_in_flight(CommandResult result);
    void fail_requests(const Error& error);
    boost::asio::awaitable<Status> wait_for(std::function<std::optional<Status>(const DeviceState&)> check,
                                            std::chrono::milliseconds timeout);
    void changed(EventKind kind, std::string detail = {});
    void update_joint_angles();

    boost::asio::any_io_executor executor_;
    DeviceOptions options_;
    arm::ArmConfig arm_;
    sensor::SensorModel sensor_;
    DeviceState state_;
    Clock::time_point last_line_written_{};  // when the latest command line left for the port
    StatePublisher publisher_;

    bool running_ = false;
    std::uint64_t generation_ = 0;
    std::shared_ptr<Session> session_;
    boost::asio::steady_timer backoff_timer_;
    boost::asio::steady_timer reply_timer_;
    std::deque<Request> queue_;
    std::optional<InFlight> in_flight_;
    std::uint16_t next_seq_ = 1;
    std::list<Watcher> watchers_;
    std::uint64_t next_watcher_id_ = 1;
};

}  // namespace armd::device
