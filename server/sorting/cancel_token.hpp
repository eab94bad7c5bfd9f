#pragma once
// How a running job is told to stop waiting: every wait of the job's procedures (a plan's moving
// flags, a pause) sleeps on the signal's wakeup, which device events and the controls notify;
// an abort is seen at the next wakeup, however long the wait was meant to be.
#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/awaitable.hpp>
#include <boost/asio/steady_timer.hpp>
#include <chrono>
#include <optional>

#include "common/result.hpp"

namespace armd::sorting {

class JobSignal {
public:
    explicit JobSignal(boost::asio::any_io_executor executor) : timer_(executor) {}

    // Resumes after a notify() (one that came while nobody waited counts too) or at the deadline:
    // false at the deadline. Callers re-check their condition either way.
    boost::asio::awaitable<bool> wait(std::chrono::steady_clock::time_point deadline);
    void notify();

    void abort(Error why);
    const std::optional<Error>& aborted() const { return aborted_; }

private:
    boost::asio::steady_timer timer_;
    bool pending_ = false;
    bool waiting_ = false;
    std::optional<Error> aborted_;
};

}  // namespace armd::sorting
