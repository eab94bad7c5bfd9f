// The SSC-32U's line: bytes in and out, and exchanges that own it one at a time. The board's
// replies carry no framing (QP answers bare bytes), so a reply is told only by what was asked
// last: bytes that arrive while nothing is asked are stale or noise, and dropped.
#include <algorithm>
#include <cmath>
#include <utility>

#include "device/ssc32u_core.hpp"

namespace armd::device {

namespace asio = boost::asio;

asio::awaitable<void> Ssc32uCore::take_line(bool urgent) {
    if (!line_busy_) {
        line_busy_ = true;
        co_return;
    }
    auto turn = std::make_shared<Pending<Ok>>(executor_);
    // The emergency stop goes ahead of every exchange still waiting, behind the one under way.
    if (urgent) line_waiters_.push_front(turn);
    else line_waiters_.push_back(turn);
    (void)co_await turn->wait(Clock::time_point::max());
}

void Ssc32uCore::release_line() {
    if (line_waiters_.empty()) {
        line_busy_ = false;
        return;
    }
    auto next = std::move(line_waiters_.front());
    line_waiters_.pop_front();
    next->complete(Ok{});
}

void Ssc32uCore::start_read(const std::shared_ptr<Session>& session) {
    session->stream->async_read_some(
        asio::buffer(session->read_buffer), [self = self(), session](boost::system::error_code ec, std::size_t n) {
            if (session != self->session_) return;
            if (ec) {
                self->link_lost(ec == asio::error::eof ? "the board closed the link" : "read failed: " + ec.message());
                return;
            }
            self->state_.counters.bytes_received += n;
            if (session->reply) {
                session->inbox.append(session->read_buffer.data(), n);
                const bool complete = session->reply_line ? session->inbox.find('\r') != std::string::npos
                                                          : session->inbox.size() >= session->reply_bytes;
                if (complete) session->reply->complete(Ok{});
            }
            self->start_read(session);
        });
}

void Ssc32uCore::write(std::string bytes) {
    if (!session_) return;
    state_.counters.bytes_sent += bytes.size();
    session_->line_clear = std::max(session_->line_clear, Clock::now()) + wire_time(bytes.size());
    session_->writes.push_back(std::move(bytes));
    pump_writes(session_);
}

void Ssc32uCore::pump_writes(const std::shared_ptr<Session>& session) {
    if (session->writing || session->writes.empty()) return;
    session->writing = true;
    session->stream->async_write(asio::buffer(session->writes.front()), [self = self(), session](auto ec) {
        session->writing = false;
        if (!ec && session->writes.front().ends_with('\r')) self->last_line_written_ = Clock::now();
        session->writes.pop_front();
        if (session->writes.empty() && session->drained) std::exchange(session->drained, nullptr)->complete(Ok{});
        if (session != self->session_) return;
        if (ec) self->link_lost("write failed: " + ec.message());
        else self->pump_writes(session);
    });
}

asio::awaitable<Status> Ssc32uCore::drain_writes() {
    const auto session = session_;
    if (!session) co_return make_error(errors::link_down, "not connected");
    if (!session->writing && session->writes.empty()) co_return Ok{};
    session->drained = std::make_shared<Pending<Ok>>(executor_);
    const auto waiter = session->drained;
    const auto taken = co_await waiter->wait(Clock::now() + options_.command_timeout);
    if (session != session_) co_return make_error(errors::link_down, "link lost while the port took the line");
    if (!taken) co_return make_error(errors::timeout, "the port took no line within " +
                                                          std::to_string(options_.command_timeout.count()) + " ms");
    co_return Ok{};
}

std::chrono::milliseconds Ssc32uCore::wall(std::chrono::milliseconds board) const {
    return std::chrono::milliseconds(static_cast<std::int64_t>(std::ceil(static_cast<double>(board.count()) / time_factor())));
}

Clock::duration Ssc32uCore::wire_time(std::size_t bytes) const {
    const auto baud = session_ && session_->baud ? session_->baud : kSsc32uBauds.front();
    const double seconds = static_cast<double>(bytes) * 10.0 / baud / time_factor();
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

// The query's last byte leaves when everything written before it has (line_clear), the answer
// takes its own wire time after the board's reply delay (at most 5 ms, its user guide), and a busy
// host gets some room. Short, because a query the line damaged (the board ignores it and answers
// nothing) holds the poll for all of it: a late reply is told from its successor's only by being
// stale, which the read-back's two-in-a-row and the samples' outlier test absorb. A simulated
// board's faster clock shrinks the host's room too, down to a floor a loaded test machine still
// meets.
Clock::time_point Ssc32uCore::reply_deadline(std::size_t in) const {
    constexpr std::chrono::milliseconds kReplyDelay{5};
    constexpr std::chrono::milliseconds kHostRoom{40};
    constexpr std::chrono::milliseconds kHostRoomFloor{30};
    const auto room = std::min(std::max(wall(kHostRoom), kHostRoomFloor), options_.command_timeout);
    return std::max(session_->line_clear, Clock::now()) + wire_time(in) + wall(kReplyDelay) + room;
}

asio::awaitable<Result<std::string>> Ssc32uCore::exchange(std::string line, std::size_t bytes) {
    const auto keep = self();
    const auto session = session_;
    if (!session) co_return make_error(errors::link_down, "not connected");
    session->inbox.clear();
    session->reply = std::make_shared<Pending<Ok>>(executor_);
    session->reply_bytes = bytes;
    session->reply_line = bytes == 0;
    const auto waiter = session->reply;
    const auto asked = Clock::now();
    write(std::move(line));
    // A line reply (VER's) is taken as 16 bytes.
    const auto deadline = reply_deadline(bytes ? bytes : 16);
    const auto got = co_await waiter->wait(deadline);
    if (session != session_) co_return make_error(errors::link_down, "link lost during an exchange");
    session->reply.reset();
    if (!got) {
        ++state_.counters.timeouts;
        const auto waited = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - asked).count();
        co_return make_error(errors::timeout, "no reply within " + std::to_string(waited) + " ms");
    }
    session->last_reply = Clock::now();
    if (bytes == 0) co_return session->inbox.substr(0, session->inbox.find('\r'));
    co_return session->inbox.substr(0, bytes);
}

}  // namespace armd::device
