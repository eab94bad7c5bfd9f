#pragma once
// A real Server on an ephemeral port, its io_context on a background thread, with a few demo
// routes standing in for the domain. Everything touching the server runs on that thread via
// on_io().
#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>

#include <functional>
#include <future>
#include <memory>
#include <thread>

#include "api/server.hpp"

namespace armd::api::test {

inline constexpr const char* kToken = "0123456789abcdef0123456789abcdef0123456789abcdef0123456789abcdef";

// Short timeouts so tests of them finish quickly; generous limits elsewhere.
ServerConfig test_config();

class TestServer {
public:
    explicit TestServer(ServerConfig config = test_config(),
                        const std::function<void(Server&)>& extra_setup = {});
    ~TestServer();

    std::uint16_t port() const { return port_; }
    Server& server() { return *server_; }

    // Runs `f` on the server's thread and returns its result.
    template <typename F>
    auto on_io(F f) -> decltype(f()) {
        std::packaged_task<decltype(f())()> task(std::move(f));
        auto result = task.get_future();
        post(std::function<void()>([&task] { task(); }));
        // If run() returned before the task ran, nobody else touches the server: run it here.
        while (result.wait_for(std::chrono::milliseconds(20)) != std::future_status::ready) {
            if (finished_future_.wait_for(std::chrono::seconds(0)) == std::future_status::ready &&
                result.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
                task();
            }
        }
        return result.get();
    }

    void stop();
    // True once io_context::run() has returned (after stop, when every session ended).
    bool io_finished_within(std::chrono::milliseconds timeout);

    // GET /api/slow parks until release_slow(); `slow_entered` fires when it is parked.
    std::future<void> slow_entered();
    void release_slow();

private:
    void post(std::function<void()> f);
    void add_demo_routes();

    boost::asio::io_context io_;
    std::unique_ptr<Server> server_;
    std::uint16_t port_ = 0;
    std::thread thread_;
    std::promise<void> finished_;
    std::shared_future<void> finished_future_;
    std::unique_ptr<boost::asio::steady_timer> slow_gate_;
    std::promise<void> slow_entered_;
};

}  // namespace armd::api::test
