#include <boost/asio/posix/stream_descriptor.hpp>
#include <libserialport.h>
#include <fcntl.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include "device/transport.hpp"

namespace armd::device {
namespace {

struct PortDeleter {
    void operator()(sp_port* port) const {
        sp_close(port);
        sp_free_port(port);
    }
};
using PortHandle = std::unique_ptr<sp_port, PortDeleter>;

// libserialport configures the port and owns its descriptor; Asio reads a duplicate of it, and
// the port is closed after the descriptor so the reads end first.
class SerialStream final : public AsioByteStream<boost::asio::posix::stream_descriptor> {
public:
    SerialStream(PortHandle port, boost::asio::posix::stream_descriptor stream, std::string name)
        : AsioByteStream(std::move(stream), std::move(name)), port_(std::move(port)) {}
    ~SerialStream() override { close(); }

private:
    PortHandle port_;
};

Error sp_error(const std::string& path, const char* step) {
    char* message = sp_last_error_message();
    Error error = make_error("open_failed", path + ": " + step + ": " + (message ? message : "unknown error"));
    sp_free_error_message(message);
    return error;
}

bool configure_8n1(sp_port* port, std::uint32_t baud) {
    return sp_set_baudrate(port, static_cast<int>(baud)) == SP_OK && sp_set_bits(port, 8) == SP_OK &&
           sp_set_parity(port, SP_PARITY_NONE) == SP_OK && sp_set_stopbits(port, 1) == SP_OK &&
           sp_set_flowcontrol(port, SP_FLOWCONTROL_NONE) == SP_OK;
}

}  // namespace

Result<std::unique_ptr<ByteStream>> open_serial(boost::asio::any_io_executor executor, const std::string& path,
                                                std::uint32_t baud) {
    sp_port* raw = nullptr;
    if (sp_get_port_by_name(path.c_str(), &raw) != SP_OK) return sp_error(path, "no such port");
    if (sp_open(raw, SP_MODE_READ_WRITE) != SP_OK) {
        const Error error = sp_error(path, "open");
        sp_free_port(raw);
        return error;
    }
    PortHandle port(raw);
    if (!configure_8n1(port.get(), baud)) return sp_error(path, (std::to_string(baud) + " 8N1").c_str());
    int fd = -1;
    if (sp_get_port_handle(port.get(), &fd) != SP_OK) return sp_error(path, "handle");
    // Exclusive: a second opener (another armd, a terminal program) would steal replies.
    if (::ioctl(fd, TIOCEXCL) != 0) return make_error("open_failed", path + ": cannot get exclusive access");
    if (!keep_dtr_on_close(fd)) return make_error("open_failed", path + ": cannot clear HUPCL");
    const int duplicate = ::fcntl(fd, F_DUPFD_CLOEXEC, 0);
    if (duplicate < 0) return make_error("open_failed", path + ": dup failed");
    boost::asio::posix::stream_descriptor stream(executor, duplicate);
    return std::unique_ptr<ByteStream>(std::make_unique<SerialStream>(std::move(port), std::move(stream), path));
}

}  // namespace armd::device
