// Bytes in and out of the session, and what each checked line does to the state.
#include <algorithm>

#include "device/firmware_core.hpp"

namespace armd::device {

namespace asio = boost::asio;

void FirmwareCore::start_read(const std::shared_ptr<Session>& session) {
    session->stream->async_read_some(asio::buffer(session->read_buffer),
                                     [self = self(), session](auto ec, std::size_t n) {
                                         self->on_read(session, ec, n);
                                     });
}

void FirmwareCore::on_read(const std::shared_ptr<Session>& session, boost::system::error_code ec, std::size_t n) {
    if (session != session_) return;
    if (ec) {
        link_lost(ec == asio::error::eof ? "the board closed the link" : "read failed: " + ec.message());
        return;
    }
    state_.counters.bytes_received += n;
    for (const auto& line : session->splitter.feed({session->read_buffer.data(), n})) {
        handle_line(line);
        if (session != session_) return;
    }
    start_read(session);
}

void FirmwareCore::write(std::string bytes, bool urgent) {
    if (!session_) return;
    auto& writes = session_->writes;
    state_.counters.bytes_sent += bytes.size();
    // Real-time bytes overtake queued lines, but never split the line being written.
    const auto at = urgent ? std::next(writes.begin(), session_->writing ? 1 : 0) : writes.end();
    writes.insert(at, std::move(bytes));
    pump_writes(session_);
}

void FirmwareCore::pump_writes(const std::shared_ptr<Session>& session) {
    if (session->writing || session->writes.empty()) return;
    session->writing = true;
    session->stream->async_write(asio::buffer(session->writes.front()), [self = self(), session](auto ec) {
        session->writing = false;
        // Real-time bytes go alone; a line ends with its terminator.
        if (!ec && session->writes.front().ends_with('\n')) self->last_line_written_ = Clock::now();
        session->writes.pop_front();
        if (session != self->session_) return;
        if (ec) self->link_lost("write failed: " + ec.message());
        else self->pump_writes(session);
    });
}

namespace {

// A board that resets in the middle of a line leaves its start in front of the banner.
std::optional<std::string_view> checked_body_or_banner(std::string_view line) {
    if (auto body = checked_body(line)) return body;
    const auto banner = line.find("ARMFW ");
    if (banner == std::string_view::npos || banner == 0) return std::nullopt;
    return checked_body(line.substr(banner));
}

}  // namespace

void FirmwareCore::handle_line(const std::string& line) {
    const auto body = checked_body_or_banner(line);
    if (!body) {
        ++state_.counters.bad_crc;
        changed(EventKind::counters, "bad_crc");
        return;
    }
    session_->last_line = Clock::now();
    std::visit(
        [this](const auto& parsed) {
            using T = std::decay_t<decltype(parsed)>;
            if constexpr (std::is_same_v<T, ReplyLine>) on_reply(parsed);
            else if constexpr (std::is_same_v<T, BannerLine>) on_banner(parsed);
            else if constexpr (std::is_same_v<T, StatusLine>) on_status(parsed);
            else if constexpr (std::is_same_v<T, IrLine>) on_ir(parsed);
            else if constexpr (std::is_same_v<T, AlarmLine>) on_alarm(parsed);
            else if (in_flight_) in_flight_->output.push_back(parsed.text);
        },
        parse_device_line(*body));
}

void FirmwareCore::on_reply(const ReplyLine& reply) {
    // A reply for an earlier, timed-out command is late, not ours. A reply without a number
    // (the board could not read the line's) belongs to the one line in flight.
    if (!in_flight_ || (reply.seq && *reply.seq != in_flight_->seq)) return;
    if (reply.ok) {
        finish_in_flight(CommandReply{std::move(in_flight_->output)});
        return;
    }
    ++state_.counters.firmware_errors;
    // A garbled byte, or a lost terminator that ran two lines together.
    if (errors::firmware_error_kind(reply.code).garbled && resend_in_flight()) return;
    finish_in_flight(errors::firmware_error(reply.code, reply.text));
    changed(EventKind::counters, "firmware_error");
}

void FirmwareCore::on_banner(const BannerLine& banner) {
    state_.banner = banner;
    // Answers to the handshake's $I (a resend's too) come from a board that kept running.
    if (!session_->banner_asked) {
        ++session_->banners;
        ++state_.counters.resets;
        state_.pulses_us = {};
        state_.moving = {};
        state_.firmware = FirmwareState::idle;
        update_joint_angles();
    }
    if (session_->banner) {
        session_->banner->complete(banner);
        changed(EventKind::link, "banner");
        return;
    }
    // Unasked: the board restarted (power dip, watchdog, someone pressed reset). Whatever was
    // in flight died with it; the session resynchronises.
    fail_requests(make_error(errors::board_reset, "the board reset (" + banner.reset_cause + ")"));
    changed(EventKind::board_reset, banner.reset_cause);
    if (session_->interrupt) session_->interrupt->complete(Interrupt::board_reset);
}

void FirmwareCore::on_status(const StatusLine& status) {
    state_.firmware = status.state;
    state_.pulses_us = status.pulses_us;
    state_.moving = status.moving;
    state_.board_time_ms = status.now_ms;
    ++state_.counters.status_reports;
    update_joint_angles();
    changed(EventKind::status);
}

void FirmwareCore::on_ir(const IrLine& ir) {
    const double volts = sensor_.adc.to_volts(ir.raw);
    const double step = sensor_.adc.to_volts(1) - sensor_.adc.to_volts(0);
    state_.ir.push({Clock::now(), ir.time_ms, ir.raw, volts, step, sensor_.curve.distance_at(volts)});
    ++state_.counters.ir_samples;
    changed(EventKind::ir_sample);
}

void FirmwareCore::on_alarm(const AlarmLine& alarm) {
    state_.firmware = alarm.code == FW_ALARM_ESTOP ? FirmwareState::estop : FirmwareState::alarm;
    state_.last_alarm = alarm;
    changed(EventKind::alarm, "ALARM:" + std::to_string(alarm.code) + " " + alarm.text);
}

}  // namespace armd::device
