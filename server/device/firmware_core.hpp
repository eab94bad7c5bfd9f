#pragma once
// The core for armd's own firmware (docs/protocol.md): numbered, checksummed lines matched to
// their replies, the banner handshake, the heartbeat, status and IR lines the board sends
// unasked. Private to server/device.
#include <boost/asio/steady_timer.hpp>
#include <array>
#include <deque>
#include <list>

#include "device/board_core.hpp"
#include "device/line_framing.hpp"
#include "device/transport.hpp"

namespace armd::device {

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

class FirmwareCore final : public BoardCore {
public:
    FirmwareCore(boost::asio::any_io_executor executor, DeviceOptions options, arm::ArmConfig arm,
                 sensor::SensorModel sensor, std::shared_ptr<StatePublisher> publisher);

    BoardKind kind() const override { return BoardKind::botboarduino; }
    void start() override;
    void stop() override;
    void set_url(BoardUrl url) override { url_ = std::move(url); }
    boost::asio::awaitable<Status> save_settings() override;
    boost::asio::awaitable<CommandResult> command(std::string text) override { return line(std::move(text)); }
    boost::asio::awaitable<CommandResult> move(std::vector<arm::ServoTarget> group,
                                               std::chrono::milliseconds duration) override;
    boost::asio::awaitable<CommandResult> limp(int channel) override;
    boost::asio::awaitable<CommandResult> hold() override { return line("H"); }
    boost::asio::awaitable<CommandResult> clear_alarm() override { return line("$X"); }
    boost::asio::awaitable<Status> emergency_stop() override;
    boost::asio::awaitable<Result<StatusLine>> query_status() override;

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

    std::shared_ptr<FirmwareCore> self() { return std::static_pointer_cast<FirmwareCore>(shared_from_this()); }
    boost::asio::awaitable<CommandResult> line(std::string text, bool during_handshake = false);

    // Connection lifecycle (firmware_connection.cpp).
    boost::asio::awaitable<void> run(std::uint64_t generation);
    boost::asio::awaitable<bool> run_session(std::unique_ptr<ByteStream> stream);
    boost::asio::awaitable<void> monitor(std::uint64_t generation);
    // Whether the loops of start() number `generation` should go on: a stop, or a stop and a
    // new start while they were suspended, ends them.
    bool current(std::uint64_t generation) const { return running_ && generation == generation_; }
    boost::asio::awaitable<void> sleep_for(std::chrono::milliseconds delay);
    void open_session(std::unique_ptr<ByteStream> stream);
    void link_lost(const std::string& reason);

    // Handshake (firmware_handshake.cpp).
    boost::asio::awaitable<Status> handshake(bool expect_banner);
    boost::asio::awaitable<Result<BannerLine>> await_banner();
    boost::asio::awaitable<std::optional<Result<BannerLine>>> ask_banner(
        std::shared_ptr<Session> session, std::shared_ptr<Pending<Result<BannerLine>>> waiter);
    boost::asio::awaitable<Status> configure();
    boost::asio::awaitable<Status> write_saved_settings(bool during_handshake);

    // Bytes and lines (firmware_io.cpp).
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

    // Requests (firmware_requests.cpp).
    void pump_commands();
    // (Re)sends the line in flight under a fresh sequence number and starts its reply timer.
    void send_in_flight();
    // Sends the line in flight again if it has tries left; false once it has used them all.
    bool resend_in_flight();
    void finish_in_flight(CommandResult result);
    void fail_requests(const Error& error);

    BoardUrl url_;
    bool running_ = false;
    std::uint64_t generation_ = 0;
    std::shared_ptr<Session> session_;
    boost::asio::steady_timer backoff_timer_;
    boost::asio::steady_timer reply_timer_;
    std::deque<Request> queue_;
    std::optional<InFlight> in_flight_;
    std::uint16_t next_seq_ = 1;
};

}  // namespace armd::device
