#include "sim/pty_port.hpp"

#include <boost/asio/write.hpp>
#include <cerrno>
#include <fcntl.h>
#include <poll.h>
#include <system_error>
#include <termios.h>
#include <unistd.h>

namespace armd::sim {
namespace {

constexpr auto kWatchPeriod = std::chrono::milliseconds(5);

[[noreturn]] void fail(const char* what) { throw std::system_error(errno, std::generic_category(), what); }

// Raw from the start: a client that has not yet set its own mode must not echo our banner back.
// HUPCL on, as on a real serial port: DTR falls at the last close unless a client clears it.
void make_raw(const std::string& slave) {
    const int fd = ::open(slave.c_str(), O_RDWR | O_NOCTTY);
    if (fd < 0) fail("open pty slave");
    termios tio{};
    ::tcgetattr(fd, &tio);
    ::cfmakeraw(&tio);
    ::cfsetspeed(&tio, B115200);
    tio.c_cflag |= HUPCL;
    ::tcsetattr(fd, TCSANOW, &tio);
    ::close(fd);
}

bool slave_held(int master) {
    pollfd p{master, POLLIN, 0};
    return ::poll(&p, 1, 0) >= 0 && !(p.revents & POLLHUP);
}

// On Linux the master's termios calls act on the slave's settings, which outlive its close.
bool hangs_up_on_close(int master) {
    termios tio{};
    return ::tcgetattr(master, &tio) != 0 || (tio.c_cflag & HUPCL) != 0;
}

struct Speed {
    speed_t code;
    std::uint32_t baud;
};
constexpr Speed kSpeeds[] = {{B1200, 1200},     {B2400, 2400},     {B4800, 4800},     {B9600, 9600},
                             {B19200, 19200},   {B38400, 38400},   {B57600, 57600},   {B115200, 115200},
                             {B230400, 230400}, {B460800, 460800}, {B500000, 500000}, {B921600, 921600},
                             {B1000000, 1000000}};

}  // namespace

std::optional<std::uint32_t> PtyPort::client_baud() const {
    termios tio{};
    if (master_fd_ < 0 || ::tcgetattr(master_fd_, &tio) != 0) return std::nullopt;
    const speed_t code = ::cfgetospeed(&tio);
    for (const Speed& s : kSpeeds) {
        if (s.code == code) return s.baud;
    }
    return std::nullopt;
}

PtyPort::PtyPort(boost::asio::io_context& io, std::optional<std::filesystem::path> link)
    : io_(io), link_(std::move(link)), watch_timer_(io) {
    create();
}

PtyPort::~PtyPort() {
    destroy();
    if (link_) {
        std::error_code ignored;
        std::filesystem::remove(*link_, ignored);
    }
}

void PtyPort::create() {
    const int master = ::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
    if (master < 0) fail("posix_openpt");
    if (::grantpt(master) != 0 || ::unlockpt(master) != 0) fail("grantpt/unlockpt");
    slave_path_ = ::ptsname(master);
    make_raw(slave_path_);
    master_.emplace(io_, master);
    master_fd_ = master;
    master_->non_blocking(true);
    dtr_ = false;
    ++generation_;
    if (link_) {
        std::error_code ignored;
        std::filesystem::remove(*link_, ignored);
        std::filesystem::create_symlink(slave_path_, *link_);
    }
    watch();
}

void PtyPort::destroy() {
    watch_timer_.cancel();
    ++generation_;
    writes_.clear();
    writing_ = false;
    if (master_) {
        boost::system::error_code ignored;
        master_->close(ignored);
        master_.reset();
        master_fd_ = -1;
    }
    if (open_) client_left();
}

void PtyPort::watch() {
    watch_timer_.expires_after(kWatchPeriod);
    watch_timer_.async_wait([this, generation = generation_](boost::system::error_code ec) {
        if (ec || generation != generation_) return;
        if (!open_ && slave_held(master_->native_handle())) {
            open_ = true;
            if (!dtr_ && handlers_.reset_pulse) handlers_.reset_pulse();
            dtr_ = true;
            start_read();
        } else if (open_ && !slave_held(master_->native_handle())) {
            client_left();
        }
        watch();
    });
}

void PtyPort::start_read() {
    master_->async_read_some(boost::asio::buffer(buffer_), [this, generation = generation_](auto ec, std::size_t n) {
        if (generation != generation_ || !open_) return;
        if (ec) {
            // EIO: the last slave descriptor closed.
            client_left();
            return;
        }
        if (handlers_.received) handlers_.received({buffer_.data(), n});
        start_read();
    });
}

void PtyPort::client_left() {
    open_ = false;
    if (master_ && hangs_up_on_close(master_->native_handle())) dtr_ = false;
    // The line being written stays until its handler runs: the write still reads from it.
    writes_.erase(writing_ ? std::next(writes_.begin()) : writes_.begin(), writes_.end());
    if (handlers_.closed) handlers_.closed();
}

void PtyPort::send(std::string_view bytes) {
    if (!open_ || bytes.empty()) return;
    writes_.emplace_back(bytes);
    pump_writes();
}

void PtyPort::pump_writes() {
    if (writing_ || writes_.empty()) return;
    writing_ = true;
    boost::asio::async_write(*master_, boost::asio::buffer(writes_.front()),
                             [this, generation = generation_](auto ec, std::size_t) {
                                 if (generation != generation_) return;
                                 writing_ = false;
                                 if (!writes_.empty()) writes_.pop_front();
                                 if (!ec) pump_writes();
                             });
}

void PtyPort::set_unplugged(bool unplugged) {
    if (unplugged == unplugged_) return;
    unplugged_ = unplugged;
    if (unplugged) {
        destroy();
        if (link_) {
            std::error_code ignored;
            std::filesystem::remove(*link_, ignored);
        }
    } else {
        create();
    }
}

}  // namespace armd::sim
