#include "sorting/plan_runner.hpp"

#include <array>
#include <optional>
#include <string>

namespace armd::sorting {
namespace {

using Clock = std::chrono::steady_clock;

// Which channels have finished their last command, from the status reports that followed it.
// A board that reset or a link that dropped since the plan began forgot every command of it:
// the reports of the fresh board say "still" too, so they must not count as finished.
class ChannelTracker {
public:
    explicit ChannelTracker(const device::DeviceState& s)
        : resets_(s.counters.resets), disconnects_(s.counters.disconnects) {}

    std::optional<Error> forgotten(const device::DeviceState& s) const {
        if (s.counters.resets != resets_)
            return make_error(device::errors::board_reset, "the board reset during the move: its servos are limp");
        if (s.counters.disconnects != disconnects_)
            return make_error(device::errors::link_down, "the link dropped during the move");
        return std::nullopt;
    }
    void issued(const arm::ChannelSet& channels, std::uint64_t reports_seen) {
        for (std::size_t c = 0; c < channels.size(); ++c) {
            if (!channels[c]) continue;
            pending_[c] = true;
            issued_at_[c] = reports_seen;
        }
    }
    void on_status(const device::DeviceState& s) {
        for (std::size_t c = 0; c < pending_.size(); ++c) {
            if (pending_[c] && s.counters.status_reports > issued_at_[c] && !s.moving[c]) pending_[c] = false;
        }
    }
    bool finished(const arm::ChannelSet& channels) const {
        for (std::size_t c = 0; c < channels.size(); ++c) {
            if (channels[c] && pending_[c]) return false;
        }
        return true;
    }
    // "channel 2 (reported moving), channel 3 (no report since its command)": what a timeout names.
    std::string unfinished(const arm::ChannelSet& channels, const device::DeviceState& s) const {
        std::string out;
        for (std::size_t c = 0; c < channels.size(); ++c) {
            if (!channels[c] || !pending_[c]) continue;
            if (!out.empty()) out += ", ";
            out += "channel " + std::to_string(c);
            out += s.counters.status_reports > issued_at_[c] ? " (reported moving)" : " (no report since its command)";
        }
        return out;
    }

private:
    std::uint64_t resets_;
    std::uint64_t disconnects_;
    std::array<bool, arm::kChannelCount> pending_{};
    std::array<std::uint64_t, arm::kChannelCount> issued_at_{};
};

// A safety net only: several times the plan, plus the link's worst reply and report latency.
// Time spent getting a line to the board is not the arm's: run_plan moves the deadline on by it,
// since a line's resends have their own limit and a noisy link must not pass for a stuck servo.
Clock::time_point deadline_for(const motion::MotionPlan& plan) {
    return Clock::now() + std::chrono::milliseconds(static_cast<long>(plan.duration_s() * 4000)) +
           std::chrono::seconds(5);
}

// Until the channels have finished, or the token is cancelled, the device fails, or the deadline.
boost::asio::awaitable<Status> wait_channels(device::Device& device, CancelToken& token, const ChannelTracker& tracker,
                                             arm::ChannelSet channels, Clock::time_point deadline) {
    for (;;) {
        if (token.cancelled()) co_return *token.cancelled();
        if (auto fault = device_fault(device.state())) co_return *fault;
        if (auto lost = tracker.forgotten(device.state())) co_return *lost;
        if (tracker.finished(channels)) co_return Ok{};
        if (!co_await token.wait(deadline) && Clock::now() >= deadline)
            co_return make_error(device::errors::timeout, "a move took far longer than planned: " +
                                                              tracker.unfinished(channels, device.state()) +
                                                              " not finished");
    }
}

}  // namespace

std::optional<Error> device_fault(const device::DeviceState& state) {
    if (state.link != device::LinkState::ready)
        return make_error(device::errors::link_down, "link " + std::string(to_string(state.link)) + ": " + state.reason);
    if (state.firmware == device::FirmwareState::estop || state.firmware == device::FirmwareState::alarm) {
        std::string why = "motion stopped: " + std::string(to_string(state.firmware));
        if (state.last_alarm) why += " (" + state.last_alarm->text + ")";
        return make_error("stopped", why);
    }
    return std::nullopt;
}

boost::asio::awaitable<Result<PlanReport>> run_plan(device::Device& device, CancelToken& token,
                                                    const motion::MotionPlan& plan) {
    ChannelTracker tracker(device.state());
    PlanReport report;
    std::uint64_t ir_seen = device.state().ir.total();
    auto subscription = device.subscribe([&](const device::DeviceState& s, const device::DeviceEvent& e) {
        if (e.kind == device::EventKind::status) tracker.on_status(s);
        if (s.ir.total() > ir_seen) {
            for (const auto& sample : s.ir.latest(static_cast<std::size_t>(s.ir.total() - ir_seen)))
                report.ir_raw.push_back(sample.raw);
            ir_seen = s.ir.total();
        }
        token.notify();
    });
    auto deadline = deadline_for(plan);
    for (const auto& step : plan.steps) {
        if (auto ready = co_await wait_channels(device, token, tracker, step.after, deadline); !ready) co_return ready.error();
        const auto sending = Clock::now();
        auto sent = co_await device.move(step.targets, std::chrono::milliseconds(step.duration_ms));
        if (!sent) co_return sent.error();
        deadline += Clock::now() - sending;
        tracker.issued(step.channels(), device.state().counters.status_reports);
    }
    if (auto done = co_await wait_channels(device, token, tracker, plan.channels(), deadline); !done) co_return done.error();
    co_return report;
}

}  // namespace armd::sorting
