#pragma once
// The simulator on 127.0.0.1:<port>, one client at a time (a second is turned away, as a
// serial port opened twice would be). A connection is a port open: the board resets.
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <array>
#include <deque>
#include <optional>

#include "sim/port.hpp"

namespace armd::sim {

class TcpPort final : public Port {
public:
    // port 0 picks a free one; port() tells which.
    TcpPort(boost::asio::io_context& io, std::uint16_t port);

    void set_handlers(PortHandlers handlers) override { handlers_ = std::move(handlers); }
    void send(std::string_view bytes) override;
    bool is_open() const override { return client_.has_value(); }
    void set_unplugged(bool unplugged) override;
    std::string address() const override { return "tcp://127.0.0.1:" + std::to_string(port_); }
    std::optional<std::uint32_t> client_baud() const override { return std::nullopt; }
    std::uint16_t port() const { return port_; }

private:
    void accept();
    void start_read();
    void drop_client();
    void pump_writes();

    boost::asio::ip::tcp::acceptor acceptor_;
    std::uint16_t port_;
    std::optional<boost::asio::ip::tcp::socket> client_;
    PortHandlers handlers_;
    std::array<char, 512> buffer_{};
    std::deque<std::string> writes_;
    bool writing_ = false;
    bool unplugged_ = false;
    std::uint64_t generation_ = 0;
};

}  // namespace armd::sim
