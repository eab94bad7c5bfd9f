#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/redirect_error.hpp>
#include <boost/asio/this_coro.hpp>
#include <boost/asio/use_awaitable.hpp>

#include "device/transport.hpp"

namespace armd::device {

boost::asio::awaitable<Result<std::unique_ptr<ByteStream>>> open_tcp(const std::string& url) {
    namespace asio = boost::asio;
    using asio::ip::tcp;
    const std::string authority = url.substr(6);
    const auto colon = authority.rfind(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == authority.size())
        co_return make_error("bad_url", url + ": expected tcp://host:port");
    const auto executor = co_await asio::this_coro::executor;
    boost::system::error_code ec;
    tcp::resolver resolver(executor);
    const auto endpoints = co_await resolver.async_resolve(authority.substr(0, colon), authority.substr(colon + 1),
                                                           asio::redirect_error(asio::use_awaitable, ec));
    if (ec) co_return make_error("connect_failed", url + ": " + ec.message());
    tcp::socket socket(executor);
    co_await asio::async_connect(socket, endpoints, asio::redirect_error(asio::use_awaitable, ec));
    if (ec) co_return make_error("connect_failed", url + ": " + ec.message());
    socket.set_option(tcp::no_delay(true));
    co_return std::unique_ptr<ByteStream>(std::make_unique<AsioByteStream<tcp::socket>>(std::move(socket), url));
}

}  // namespace armd::device
