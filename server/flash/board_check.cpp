#include "flash/board_check.hpp"

#include <boost/asio/steady_timer.hpp>
#include <boost/asio/this_coro.hpp>
#include <boost/asio/use_awaitable.hpp>

namespace armd::flash {

namespace asio = boost::asio;
using namespace std::chrono_literals;

asio::awaitable<Result<std::string>> check_flashed_board(device::Device& device, const std::optional<std::string>& expected,
                                                         std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    asio::steady_timer pause(co_await asio::this_coro::executor);
    for (;;) {
        const auto& state = device.state();
        if (state.banner && (state.link == device::LinkState::ready || state.link == device::LinkState::fault)) {
            const std::string& version = state.banner->firmware_version;
            if (expected && version != *expected) {
                co_return make_error("version_mismatch", "the board reports firmware " + version + ", the image flashed is " + *expected);
            }
            co_return version;
        }
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
        if (left <= 0ms) break;
        pause.expires_after(std::min<std::chrono::milliseconds>(left, 50ms));
        co_await pause.async_wait(asio::use_awaitable);
    }
    co_return make_error("no_banner", "the board did not start armd's firmware within " +
                                          std::to_string(timeout.count() / 1000) + " s of the flash (no banner on the link)");
}

}  // namespace armd::flash
