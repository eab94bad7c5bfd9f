#pragma once
// Hands the plant view on to its outputs (the terminal, the JSON lines, the page's topic) at most
// once per interval, and only when it differs from what they were handed last. A change within
// the interval goes out when the interval has passed, so none is lost, and the view is looked at
// once per interval even without a message, because objects leave the rate's window by
// themselves.
#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/steady_timer.hpp>

#include <chrono>
#include <functional>
#include <optional>

#include "fleet/fleet_json.hpp"

namespace armd::fleet {

class SnapshotPacer {
public:
    using Clock = std::chrono::steady_clock;
    using Take = std::function<Snapshot(Clock::time_point now)>;
    using Emit = std::function<void(const Snapshot&)>;

    SnapshotPacer(boost::asio::any_io_executor executor, Clock::duration interval, Take take, Emit emit);

    // Something may have changed: handed on now if the interval allows, else once it has passed.
    void poke();

private:
    void look();
    void wake_at(Clock::time_point at);

    boost::asio::steady_timer timer_;
    Clock::duration interval_;
    Take take_;
    Emit emit_;
    std::optional<Snapshot> last_;
    Clock::time_point next_{};  // the earliest the next hand-over may be
};

}  // namespace armd::fleet
