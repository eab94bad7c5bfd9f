#pragma once
// How a motion, and the job around it, is told to stop waiting: every wait of a motion (a plan's
// moving flags, a reading, a job's pause) sleeps on the token's wakeup, which device events and
// the controls notify; a cancel is seen at the next wakeup, however long the wait was meant to be.
#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/awaitable.hpp>
#include <boost/asio/steady_timer.hpp>
#include <chrono>
#include <optional>

#include "common/result.hpp"

namespace armd::sorting {

class CancelToken {
public:
    explicit CancelToken(boost::asio::any_io_executor executor) : timer_(executor) {}

    // Resumes after a notify() (one that came while nobody waited counts too) or at the deadline:
    // false at the deadline. Callers re-check their condition either way.
    boost::asio::awaitable<bool> wait(std::chrono::steady_clock::time_point deadline);
    void notify();

    // The first reason wins.
    void cancel(Error why);
    const std::optional<Error>& cancelled() const { return cancelled_; }

private:
    boost::asio::steady_timer timer_;
    bool pending_ = false;
    bool waiting_ = false;
    std::optional<Error> cancelled_;
};

}  // namespace armd::sorting
