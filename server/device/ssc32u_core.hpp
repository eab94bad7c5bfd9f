#pragma once
// The core for Lynxmotion's SSC-32U on its stock firmware (docs/device.md, "SSC-32U"). The board
// answers only queries, in bare bytes, with no checksum, banner, limits, current budget or
// watchdog, so everything armd's firmware did on the board this core does on the host:
// - limits and the current budget are checked before a group leaves;
// - motion state and IR samples come from polling (`Q`, `QP`, `V<input>`), paced to the baud;
// - every group is checked against the pulses read back and sent again where they differ;
// - a board reset is told from pulses that read back as zero;
// - the emergency stop is `STOP` on every channel, checked by reading back.
// One exchange owns the line at a time: a reply is only ever matched to its own query.
#include <boost/asio/steady_timer.hpp>
#include <algorithm>
#include <array>
#include <deque>
#include <list>

#include "device/board_core.hpp"
#include "device/transport.hpp"

namespace armd::device {

class Ssc32uCore final : public BoardCore {
public:
    Ssc32uCore(boost::asio::any_io_executor executor, DeviceOptions options, arm::ArmConfig arm,
               sensor::SensorModel sensor, std::shared_ptr<StatePublisher> publisher);

    BoardKind kind() const override { return BoardKind::ssc32u; }
    void set_url(BoardUrl url) override { url_ = std::move(url); }
    void start() override;
    void stop() override;
    boost::asio::awaitable<Status> save_settings() override;
    boost::asio::awaitable<CommandResult> command(std::string text) override;
    boost::asio::awaitable<CommandResult> move(std::vector<arm::ServoTarget> group,
                                               std::chrono::milliseconds duration) override;
    boost::asio::awaitable<CommandResult> limp(int channel) override;
    boost::asio::awaitable<CommandResult> hold() override;
    boost::asio::awaitable<CommandResult> clear_alarm() override;
    boost::asio::awaitable<Status> emergency_stop() override;
    boost::asio::awaitable<Result<StatusLine>> query_status() override;

private:
    struct Session {
        std::unique_ptr<ByteStream> stream;
        std::array<char, 256> read_buffer{};
        std::string inbox;              // bytes since the exchange in progress began
        std::list<std::string> writes;  // the front is being written and must not move
        bool writing = false;
        std::uint32_t baud = 0;
        Clock::time_point opened{};
        Clock::time_point last_reply{};
        // When the last byte written so far will have left the UART: the port takes a line at
        // once, but at 9600 baud the board has a 40-byte group only 42 ms later.
        Clock::time_point line_clear{};
        std::shared_ptr<Pending<Ok>> drained;  // set while a group waits for the port to take it
        std::shared_ptr<Pending<Ok>> reply;  // set while an exchange waits
        std::size_t reply_bytes = 0;         // what completes it: that many bytes...
        bool reply_line = false;             // ...or a CR
    };
    // Where a channel is going, as sent: what its read-back pulse must agree with.
    struct ChannelPlan {
        std::uint16_t from_us = 0;
        std::uint16_t to_us = 0;
        Clock::time_point sent{};
        std::chrono::milliseconds duration{0};  // board time
        bool active = false;  // not yet read back at its target
        int suspect = 0;      // read-backs in a row that disagreed
        int resends = 0;
    };
    class LineTurn;

    std::shared_ptr<Ssc32uCore> self() { return std::static_pointer_cast<Ssc32uCore>(shared_from_this()); }

    // The line (ssc32u_line.cpp): bytes in and out, one exchange at a time.
    boost::asio::awaitable<void> take_line(bool urgent);
    void release_line();
    void start_read(const std::shared_ptr<Session>& session);
    void write(std::string bytes);
    void pump_writes(const std::shared_ptr<Session>& session);
    // Until the port has taken everything written so far. Error codes: errors::link_down,
    // errors::timeout.
    boost::asio::awaitable<Status> drain_writes();
    // Sends `line` and waits for `bytes` bytes of reply (or, with 0, one CR-ended line). Error
    // codes: errors::timeout, errors::link_down. The caller holds the line.
    boost::asio::awaitable<Result<std::string>> exchange(std::string line, std::size_t bytes);
    Clock::time_point reply_deadline(std::size_t in) const;
    // Simulated board seconds per host second (DeviceOptions::board_time_factor), 1 on a real board.
    double time_factor() const { return std::max(1.0, options_.board_time_factor); }
    std::chrono::milliseconds wall(std::chrono::milliseconds board) const;
    // The wall time `bytes` take on the wire at the session's baud, 10 bits a byte.
    Clock::duration wire_time(std::size_t bytes) const;

    // The link (ssc32u_link.cpp): find the board's baud, poll it while it answers.
    boost::asio::awaitable<void> run(std::uint64_t generation);
    boost::asio::awaitable<Result<std::string>> detect();
    boost::asio::awaitable<Result<std::string>> ask_version(std::uint32_t baud);
    boost::asio::awaitable<void> poll(std::uint64_t generation);
    boost::asio::awaitable<Status> poll_ir();
    boost::asio::awaitable<Status> poll_status();
    bool group_ended_since(Clock::time_point last_status) const;
    bool current(std::uint64_t generation) const { return running_ && generation == generation_; }
    void link_lost(const std::string& reason);
    bool reads_as_reset(const std::array<std::uint8_t, channel_count>& read) const;
    void board_reset_seen(const std::array<std::uint8_t, channel_count>& read);
    std::uint32_t board_time_ms() const;

    // Motion (ssc32u_motion.cpp): groups, their read-back, the stops.
    Status check_budget(const std::vector<arm::ServoTarget>& group) const;
    boost::asio::awaitable<CommandResult> send_group(const std::vector<arm::ServoTarget>& group,
                                                     std::chrono::milliseconds duration);
    boost::asio::awaitable<Status> check_not_reset(const std::vector<arm::ServoTarget>& group);
    std::uint16_t expected_us(const ChannelPlan& plan, Clock::time_point at) const;
    bool agrees(const ChannelPlan& plan, std::uint8_t read, Clock::time_point asked, Clock::time_point answered) const;
    void check_readback(const std::array<std::uint8_t, channel_count>& read, bool done, Clock::time_point asked,
                        Clock::time_point answered);
    boost::asio::awaitable<void> correct(std::vector<int> channels);
    boost::asio::awaitable<Result<std::array<std::uint8_t, channel_count>>> read_pulses();
    boost::asio::awaitable<Status> hold_where_read();
    boost::asio::awaitable<Status> stop_every_channel();

    BoardUrl url_;
    bool running_ = false;
    std::uint64_t generation_ = 0;
    std::shared_ptr<Session> session_;
    boost::asio::steady_timer backoff_timer_;
    bool line_busy_ = false;
    std::deque<std::shared_ptr<Pending<Ok>>> line_waiters_;
    std::array<ChannelPlan, channel_count> plans_{};
    std::array<std::uint16_t, channel_count> read_us_{};  // each pulse as the latest poll read it
    Clock::time_point live_read_at_{};  // the latest poll whose pulses did not read as a reset
    int zero_polls_ = 0;  // polls in a row that read as a reset (reads_as_reset)
    int discard_ir_reads_ = 0;                     // first reads of an input after it switched to analog
    std::vector<int> to_correct_;
};

// Holds the line from its take_line to the end of the scope (a coroutine's too).
class Ssc32uCore::LineTurn {
public:
    explicit LineTurn(Ssc32uCore& core) : core_(core) {}
    ~LineTurn() { core_.release_line(); }
    LineTurn(const LineTurn&) = delete;
    LineTurn& operator=(const LineTurn&) = delete;

private:
    Ssc32uCore& core_;
};

}  // namespace armd::device
