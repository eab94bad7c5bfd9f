// The appliance's orderly end on SIGINT/SIGTERM.
#include <boost/asio/experimental/awaitable_operators.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/use_awaitable.hpp>

#include "app/appliance.hpp"
#include "common/log.hpp"
#include "routes/domain_json.hpp"

namespace armd::app {

using boost::asio::awaitable;
using namespace boost::asio::experimental::awaitable_operators;

namespace {

// A stop ends the job at its next safe point (the object in hand is put down first); one that
// has not ended by then is aborted, which holds the arm at once.
constexpr std::chrono::seconds kStopGrace{20};

awaitable<void> stop_job(sorting::SortingService& sorting) {
    if (!sorting.busy()) co_return;
    if (auto stopping = sorting.stop(); !stopping) log::warn("shutdown.stop_refused", {{"code", stopping.error().code}});
    boost::asio::steady_timer grace(co_await boost::asio::this_coro::executor, kStopGrace);
    auto ended = co_await (sorting.wait_until_idle() || grace.async_wait(boost::asio::use_awaitable));
    if (ended.index() == 1) {
        log::warn("shutdown.job_abort", {{"after_s", static_cast<long long>(kStopGrace.count())}});
        (void)co_await sorting.abort();
    }
}

}  // namespace

awaitable<void> Appliance::shutdown() {
    log::info("shutdown.begin");
    co_await stop_job(*sorting_);
    // A program's steps are short and need no putting down: it is aborted, which holds the arm.
    if (const auto run = programs_->current(); run && !sorting::is_final(run->state)) (void)co_await programs_->abort();
    if (const auto job = domain_.sorting->current_job())
        log::info("shutdown.job", {{"id", static_cast<long long>(job->id)}, {"status", std::string(sorting::to_string(job->state))}});
    if (domain_.device->state().link == device::LinkState::ready) {
        if (auto held = co_await sorting_->motion().stop(); !held) log::warn("shutdown.hold_failed", {{"code", held.error().code}});
    }
    // After the job's last transition has gone out: `online` is set offline as armd leaves.
    domain_.mqtt_state = nullptr;
    mqtt_.reset();
    server_->stop();
    domain_.device->stop();
    log::info("shutdown.done");
}

}  // namespace armd::app
