#include "sim/pty_port.hpp"

#include <boost/asio/write.hpp>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <sys/inotify.h>
#include <system_error>
#include <termios.h>
#include <unistd.h>
#include <utility>

namespace armd::sim {
namespace {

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

// inotify merges an event into an identical one still unread: two opens (or closes) in one
// stall of the loop arrive as one. What the count then gets wrong, the level corrects, once it
// has disagreed for two checks with no event between.
constexpr auto kLevelCheck = std::chrono::milliseconds(5);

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
    : io_(io), link_(std::move(link)), level_timer_(io) {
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
    // Watched from after make_raw's own open: every open and close from here on is a client's.
    const int events = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
    if (events < 0) fail("inotify_init1");
    openers_.emplace(io_, events);
    if (::inotify_add_watch(events, slave_path_.c_str(), IN_OPEN | IN_CLOSE) < 0) fail("inotify_add_watch");
    dtr_ = false;
    clients_ = 0;
    ++generation_;
    if (link_) {
        std::error_code ignored;
        std::filesystem::remove(*link_, ignored);
        std::filesystem::create_symlink(slave_path_, *link_);
    }
    watch();
    check_level();
}

void PtyPort::destroy() {
    level_timer_.cancel();
    ++generation_;
    writes_.clear();
    writing_ = false;
    if (master_) {
        boost::system::error_code ignored;
        master_->close(ignored);
        master_.reset();
        master_fd_ = -1;
        openers_->close(ignored);
        openers_.reset();
    }
    reading_ = rearm_ = false;
    if (open_) client_left();
}

void PtyPort::watch() {
    openers_->async_read_some(boost::asio::buffer(events_), [this, generation = generation_](auto ec, std::size_t n) {
        if (ec || generation != generation_) return;
        for (std::size_t at = 0; at + sizeof(inotify_event) <= n;) {
            inotify_event event{};
            std::memcpy(&event, events_.data() + at, sizeof event);
            on_opener(event.mask);
            at += sizeof(inotify_event) + event.len;
        }
        watch();
    });
}

// Each open of the slave and each final close of what it opened, in order, however late this
// process gets to them: a close and a reopen in one stall of the simulator's loop are still a
// DTR fall and rise.
void PtyPort::on_opener(std::uint32_t mask) {
    level_disagrees_ = 0;
    if (mask & IN_OPEN) {
        if (++clients_ > 1) return;
        if (!dtr_ && handlers_.reset_pulse) handlers_.reset_pulse();
        client_came();
    } else if (mask & IN_CLOSE) {
        if (clients_ == 0 || --clients_ > 0) return;
        client_left();
    }
}

void PtyPort::client_came() {
    open_ = true;
    dtr_ = true;
    // A read still pending from the last client may yet end in its EIO: it starts again then.
    if (reading_) rearm_ = true;
    else start_read();
}

// A client whose open was merged into another's is found here, and comes without a reset: the
// line never went down for it.
void PtyPort::check_level() {
    level_timer_.expires_after(kLevelCheck);
    level_timer_.async_wait([this, generation = generation_](boost::system::error_code ec) {
        if (ec || generation != generation_) return;
        const bool held = slave_held(master_fd_);
        if (held == (clients_ > 0)) {
            level_disagrees_ = 0;
        } else if (++level_disagrees_ >= 2) {
            level_disagrees_ = 0;
            clients_ = held ? 1 : 0;
            if (held) client_came();
            else client_left();
        }
        check_level();
    });
}

void PtyPort::start_read() {
    if (reading_) return;
    reading_ = true;
    master_->async_read_some(boost::asio::buffer(buffer_), [this, generation = generation_](auto ec, std::size_t n) {
        if (generation != generation_) return;
        reading_ = false;
        const bool rearm = std::exchange(rearm_, false);
        // Bytes a client wrote are on the line even if it has closed since. EIO: no client
        // held the slave when this read ran; the opener watch reports its return.
        if (!ec) {
            if (handlers_.received) handlers_.received({buffer_.data(), n});
            start_read();
        } else if (rearm && open_) {
            start_read();
        }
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
