#include "flash/serial_port_access.hpp"

#include <boost/asio/steady_timer.hpp>
#include <boost/asio/this_coro.hpp>
#include <boost/asio/use_awaitable.hpp>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <grp.h>
#include <termios.h>
#include <optional>
#include <sys/stat.h>
#include <unistd.h>

namespace armd::flash {
namespace {

namespace fs = std::filesystem;

std::string group_name(gid_t gid) {
    if (const group* g = ::getgrgid(gid)) return g->gr_name;
    return std::to_string(gid);
}

std::string program_name(const fs::path& proc_dir) {
    std::ifstream comm(proc_dir / "comm");
    std::string name;
    std::getline(comm, name);
    return name.empty() ? "?" : name;
}

// Another process with a descriptor on the same device: /proc/PID/fd links name their files.
// Processes of other users are not visible to an unprivileged caller; those it cannot see pass.
std::optional<std::string> holder(dev_t device, pid_t self) {
    std::error_code ec;
    for (const auto& process : fs::directory_iterator("/proc", ec)) {
        const std::string pid = process.path().filename();
        if (pid.find_first_not_of("0123456789") != std::string::npos || pid == std::to_string(self)) continue;
        std::error_code fd_ec;
        for (const auto& fd : fs::directory_iterator(process.path() / "fd", fd_ec)) {
            struct stat st {};
            if (::stat(fd.path().c_str(), &st) == 0 && S_ISCHR(st.st_mode) && st.st_rdev == device) {
                return program_name(process.path()) + " (pid " + pid + ")";
            }
        }
    }
    return std::nullopt;
}

constexpr auto kLow = std::chrono::milliseconds(250);

boost::asio::awaitable<void> pause(std::chrono::milliseconds duration) {
    boost::asio::steady_timer timer(co_await boost::asio::this_coro::executor, duration);
    co_await timer.async_wait(boost::asio::use_awaitable);
}

}  // namespace

boost::asio::awaitable<Status> drop_dtr(const fs::path& port) {
    const int fd = ::open(port.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) co_return make_error("open_failed", port.string() + ": " + std::strerror(errno));
    termios tio{};
    bool set = ::tcgetattr(fd, &tio) == 0;
    if (set) {
        tio.c_cflag |= HUPCL;
        set = ::tcsetattr(fd, TCSANOW, &tio) == 0;
    }
    ::close(fd);
    if (!set) co_return make_error("open_failed", port.string() + ": not a serial port (its settings cannot be set)");
    co_await pause(kLow);
    co_return Ok{};
}

Status check_port_access(const fs::path& port, pid_t self) {
    struct stat st {};
    if (::stat(port.c_str(), &st) != 0) {
        return make_error("no_such_port", port.string() + ": no such port (is the board plugged in? armd serve's "
                                                          "GET /api/ports lists the ports it sees)");
    }
    if (!S_ISCHR(st.st_mode)) return make_error("no_such_port", port.string() + ": not a serial port");
    if (::access(port.c_str(), R_OK | W_OK) != 0) {
        const std::string group = group_name(st.st_gid);
        return make_error("permission_denied", port.string() + ": permission denied; join the group that owns it: "
                                                               "sudo usermod -aG " + group + " $USER, then log in again");
    }
    if (const auto other = holder(st.st_rdev, self)) {
        return make_error("port_busy", port.string() + " is open in " + *other + "; close that program first");
    }
    return Ok{};
}

}  // namespace armd::flash
