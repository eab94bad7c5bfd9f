#include "sim/tcp_port.hpp"

#include <boost/asio/write.hpp>

namespace armd::sim {

namespace asio = boost::asio;
using asio::ip::tcp;

TcpPort::TcpPort(asio::io_context& io, std::uint16_t port)
    : acceptor_(io, tcp::endpoint(asio::ip::make_address("127.0.0.1"), port)),
      port_(acceptor_.local_endpoint().port()) {
    accept();
}

void TcpPort::accept() {
    acceptor_.async_accept([this](boost::system::error_code ec, tcp::socket socket) {
        if (ec == asio::error::operation_aborted) return;
        if (!ec && !client_ && !unplugged_) {
            socket.set_option(tcp::no_delay(true));
            client_.emplace(std::move(socket));
            ++generation_;
            if (handlers_.reset_pulse) handlers_.reset_pulse();
            start_read();
        }
        accept();
    });
}

void TcpPort::start_read() {
    client_->async_read_some(asio::buffer(buffer_), [this, generation = generation_](auto ec, std::size_t n) {
        if (generation != generation_ || !client_) return;
        if (ec) {
            drop_client();
            return;
        }
        if (handlers_.received) handlers_.received({buffer_.data(), n});
        start_read();
    });
}

void TcpPort::drop_client() {
    if (!client_) return;
    ++generation_;
    boost::system::error_code ignored;
    client_->shutdown(tcp::socket::shutdown_both, ignored);
    client_->close(ignored);
    client_.reset();
    writes_.clear();
    writing_ = false;
    if (handlers_.closed) handlers_.closed();
}

void TcpPort::send(std::string_view bytes) {
    if (!client_ || bytes.empty()) return;
    writes_.emplace_back(bytes);
    pump_writes();
}

void TcpPort::pump_writes() {
    if (writing_ || writes_.empty()) return;
    writing_ = true;
    asio::async_write(*client_, asio::buffer(writes_.front()), [this, generation = generation_](auto ec, std::size_t) {
        if (generation != generation_) return;
        writing_ = false;
        writes_.pop_front();
        if (!ec) pump_writes();
    });
}

void TcpPort::set_unplugged(bool unplugged) {
    unplugged_ = unplugged;
    if (unplugged) drop_client();
}

}  // namespace armd::sim
