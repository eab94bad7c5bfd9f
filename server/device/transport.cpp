#include "device/transport.hpp"

#include <boost/asio/this_coro.hpp>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <termios.h>

namespace armd::device {
namespace {

// Linux's Unix98 pty slaves (/dev/pts/N) have majors 136..143.
bool is_pty_slave(const std::string& path) {
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0 || !S_ISCHR(info.st_mode)) return false;
    const auto major_number = major(info.st_rdev);
    return major_number >= 136 && major_number <= 143;
}

}  // namespace

bool keep_dtr_on_close(int fd) {
    termios tio{};
    if (::tcgetattr(fd, &tio) != 0) return false;
    tio.c_cflag &= ~static_cast<tcflag_t>(HUPCL);
    return ::tcsetattr(fd, TCSANOW, &tio) == 0;
}

TransportKind transport_kind(const std::string& url) {
    if (url.starts_with("tcp://")) return TransportKind::tcp;
    return is_pty_slave(url) ? TransportKind::pty : TransportKind::serial;
}

boost::asio::awaitable<Result<std::unique_ptr<ByteStream>>> open_transport(const std::string& url,
                                                                          std::uint32_t baud) {
    const auto executor = co_await boost::asio::this_coro::executor;
    switch (transport_kind(url)) {
        case TransportKind::tcp: co_return co_await open_tcp(url);
        case TransportKind::pty: co_return open_pty(executor, url, baud);
        case TransportKind::serial: break;
    }
    co_return open_serial(executor, url, baud);
}

}  // namespace armd::device
