#include <boost/asio/posix/stream_descriptor.hpp>
#include <cerrno>
#include <cstring>
#include <optional>
#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include "device/transport.hpp"

namespace armd::device {
namespace {

std::optional<speed_t> speed_constant(std::uint32_t baud) {
    switch (baud) {
        case 9600: return B9600;
        case 19200: return B19200;
        case 38400: return B38400;
        case 57600: return B57600;
        case 115200: return B115200;
        default: return std::nullopt;
    }
}

}  // namespace

Result<std::unique_ptr<ByteStream>> open_pty(boost::asio::any_io_executor executor, const std::string& path,
                                             std::uint32_t baud) {
    const auto speed = speed_constant(baud);
    if (!speed) return make_error("bad_baud", path + ": no termios speed for " + std::to_string(baud) + " baud");
    const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return make_error("open_failed", path + ": " + std::strerror(errno));
    // Raw, so that no byte is echoed, translated or held for a line editor.
    termios tio{};
    if (::tcgetattr(fd, &tio) != 0) {
        const int err = errno;
        ::close(fd);
        return make_error("open_failed", path + ": " + std::strerror(err));
    }
    ::cfmakeraw(&tio);
    ::cfsetspeed(&tio, *speed);
    ::tcsetattr(fd, TCSANOW, &tio);
    keep_dtr_on_close(fd);
    using Stream = boost::asio::posix::stream_descriptor;
    return std::unique_ptr<ByteStream>(std::make_unique<AsioByteStream<Stream>>(Stream(executor, fd), path));
}

}  // namespace armd::device
