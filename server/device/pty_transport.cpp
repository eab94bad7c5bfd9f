#include <boost/asio/posix/stream_descriptor.hpp>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include "device/transport.hpp"

namespace armd::device {

Result<std::unique_ptr<ByteStream>> open_pty(boost::asio::any_io_executor executor, const std::string& path) {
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
    ::cfsetspeed(&tio, B115200);
    ::tcsetattr(fd, TCSANOW, &tio);
    keep_dtr_on_close(fd);
    using Stream = boost::asio::posix::stream_descriptor;
    return std::unique_ptr<ByteStream>(std::make_unique<AsioByteStream<Stream>>(Stream(executor, fd), path));
}

}  // namespace armd::device
