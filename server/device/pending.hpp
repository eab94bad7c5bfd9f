#pragma once
// A value that arrives later, awaited by one coroutine on the same (single-threaded) executor:
// the device completes it from a read handler, the caller co_awaits it. A steady_timer parked at
// the deadline is the wake-up: completing cancels the wait.
#include <boost/asio/redirect_error.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/use_awaitable.hpp>
#include <optional>

namespace armd::device {

template <typename T>
class Pending {
public:
    explicit Pending(boost::asio::any_io_executor executor) : timer_(std::move(executor)) {}

    // The first value wins; later ones are ignored.
    void complete(T value) {
        if (value_) return;
        value_ = std::move(value);
        timer_.cancel();
    }
    // The value, or nothing if the deadline passed first.
    boost::asio::awaitable<std::optional<T>> wait(std::chrono::steady_clock::time_point deadline) {
        if (!value_) {
            timer_.expires_at(deadline);
            boost::system::error_code ec;
            co_await timer_.async_wait(boost::asio::redirect_error(boost::asio::use_awaitable, ec));
        }
        co_return value_;
    }

private:
    boost::asio::steady_timer timer_;
    std::optional<T> value_;
};

}  // namespace armd::device
