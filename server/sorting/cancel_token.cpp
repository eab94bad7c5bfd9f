#include "sorting/cancel_token.hpp"

#include <boost/asio/redirect_error.hpp>
#include <boost/asio/use_awaitable.hpp>

namespace armd::sorting {

boost::asio::awaitable<bool> CancelToken::wait(std::chrono::steady_clock::time_point deadline) {
    if (!pending_) {
        timer_.expires_at(deadline);
        waiting_ = true;
        boost::system::error_code ec;
        co_await timer_.async_wait(boost::asio::redirect_error(boost::asio::use_awaitable, ec));
        waiting_ = false;
    }
    co_return std::exchange(pending_, false);
}

void CancelToken::notify() {
    pending_ = true;
    if (waiting_) timer_.cancel();
}

void CancelToken::cancel(Error why) {
    if (!cancelled_) cancelled_ = std::move(why);
    notify();
}

}  // namespace armd::sorting
