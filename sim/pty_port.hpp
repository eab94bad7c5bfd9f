#pragma once
// The simulator's pseudo-terminal. A pty master is not told when its slave is opened or closed,
// so the port watches the slave's device node with inotify, whose open and close events queue
// in order: a client that closes and reopens while the simulator is busy is still seen to go
// and come back (polling the master for POLLHUP missed exactly that on a loaded host, and with
// it the reset that enters the bootloader). It models the DTR line of a USB serial adapter, which is what resets an
// Arduino: the line rises when a client opens the port (the board resets) and falls when the
// last client closes it, unless the client cleared HUPCL in the port's termios (`stty -hupcl`),
// which the master reads as the slave's. A client that comes back to a port whose DTR stayed up
// finds the board as it was. Unplugging closes the master, so the client reads EIO at once;
// plugging back makes a new pty (DTR down) and moves the symlink to it. The client's line speed
// is read the same way; a new pty starts at 115,200 baud, as if the last program had left it so.
#include <boost/asio/io_context.hpp>
#include <boost/asio/posix/stream_descriptor.hpp>
#include <boost/asio/steady_timer.hpp>
#include <array>
#include <deque>
#include <filesystem>
#include <optional>

#include "sim/port.hpp"

namespace armd::sim {

class PtyPort final : public Port {
public:
    // Throws std::system_error when no pty can be made (refused configuration at start).
    PtyPort(boost::asio::io_context& io, std::optional<std::filesystem::path> link);
    ~PtyPort() override;

    void set_handlers(PortHandlers handlers) override { handlers_ = std::move(handlers); }
    void send(std::string_view bytes) override;
    bool is_open() const override { return open_; }
    void set_unplugged(bool unplugged) override;
    std::string address() const override { return link_ ? link_->string() : slave_path_; }
    const std::string& slave_path() const { return slave_path_; }
    std::optional<std::uint32_t> client_baud() const override;

private:
    void create();
    void destroy();
    void watch();
    void on_opener(std::uint32_t mask);
    void client_came();
    void check_level();
    void start_read();
    void client_left();
    void pump_writes();

    boost::asio::io_context& io_;
    std::optional<std::filesystem::path> link_;
    std::optional<boost::asio::posix::stream_descriptor> master_;
    int master_fd_ = -1;  // master_'s, for reading the line's settings from const members
    std::optional<boost::asio::posix::stream_descriptor> openers_;  // inotify on the slave
    alignas(4) std::array<char, 1024> events_{};
    boost::asio::steady_timer level_timer_;
    int level_disagrees_ = 0;
    std::string slave_path_;
    PortHandlers handlers_;
    std::array<char, 512> buffer_{};
    std::deque<std::string> writes_;
    bool writing_ = false;
    bool open_ = false;
    bool reading_ = false;
    bool rearm_ = false;
    int clients_ = 0;  // open descriptions of the slave
    bool unplugged_ = false;
    bool dtr_ = false;
    std::uint64_t generation_ = 0;  // handlers of a destroyed master are stale
};

}  // namespace armd::sim
