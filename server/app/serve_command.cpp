// armd serve: the appliance's program.
#include <boost/asio/co_spawn.hpp>
#include <boost/asio/signal_set.hpp>
#include <sys/resource.h>

#include <csignal>
#include <iostream>

#include "app/appliance.hpp"
#include "app/serve_options.hpp"
#include "app/subcommands.hpp"
#include "common/log.hpp"

namespace armd::app {

namespace {

int refuse(const Error& error, bool usage) {
    std::cerr << "armd serve: " << error.message << '\n';
    if (usage) std::cerr << '\n' << kServeUsage;
    return 2;
}

// Every connection is a descriptor, and at the connection limit the listener still accepts the
// next one to decide who stays: the soft limit (often 1024) is raised to the hard one, so a
// flood meets the server's own limits (docs/server.md "Connections") before the kernel's.
void raise_fd_limit() {
    rlimit limit{};
    if (::getrlimit(RLIMIT_NOFILE, &limit) != 0) return;
    const rlim_t soft = limit.rlim_cur;
    if (limit.rlim_cur < limit.rlim_max) {
        limit.rlim_cur = limit.rlim_max;
        if (::setrlimit(RLIMIT_NOFILE, &limit) != 0) limit.rlim_cur = soft;
    }
    log::info("serve.fd_limit", {{"soft", static_cast<std::uint64_t>(soft)},
                                 {"now", static_cast<std::uint64_t>(limit.rlim_cur)}});
}

// Runs until a signal has shut the appliance down; a second signal while shutting down ends the
// process at once, for an operator whose arm hangs.
int serve(const ServeOptions& options) {
    // Stdout may be a pipe whose reader left after the page's address (a supervisor, a test): a
    // later write there fails instead of ending the appliance. Sockets never raise it (Asio).
    std::signal(SIGPIPE, SIG_IGN);
    raise_fd_limit();
    boost::asio::io_context io;
    auto app = Appliance::create(io, options);
    if (!app) return refuse(app.error(), false);
    if (auto started = (*app)->start(); !started) return refuse(started.error(), false);
    boost::asio::signal_set signals(io, SIGINT, SIGTERM);
    signals.async_wait([&](boost::system::error_code ec, int signal) {
        if (ec) return;
        log::info("serve.signal", {{"signal", signal}});
        signals.async_wait([&](boost::system::error_code again, int) {
            if (!again) io.stop();
        });
        boost::asio::co_spawn(io, (*app)->shutdown(), [&](std::exception_ptr error) {
            if (error) log::error("shutdown.failed");
            signals.cancel();
            io.stop();
        });
    });
    io.run();
    return 0;
}

}  // namespace

int run_serve(Args args) {
    auto options = parse_serve_options(args);
    if (!options) return refuse(options.error(), true);
    if (options->help) {
        std::cout << kServeUsage;
        return 0;
    }
    log::set_level(options->log_level);
    try {
        return serve(*options);
    } catch (const std::exception& refused) {
        std::cerr << "armd serve: " << refused.what() << '\n';
        return 1;
    }
}

}  // namespace armd::app
