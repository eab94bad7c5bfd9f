#pragma once
// One operator at a time. A client takes the lease and receives its id; requests carrying the id
// (X-Lease-Id) or messages on the WebSocket it is bound to keep it alive. It ends on release, on
// that WebSocket's disconnect, or after `timeout` without activity. Pure bookkeeping with the time
// passed in; the server arms a timer to notice expiry.
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "common/result.hpp"

namespace armd::api {

class ControlLease {
public:
    using Clock = std::chrono::steady_clock;

    struct Holder {
        std::string id;      // the secret the holder presents
        std::string label;   // who, for others to see: a name and the client address
        Clock::time_point expires;
        std::optional<std::uint64_t> ws_session;
    };

    enum class Verdict { granted, required, held_by_other };

    explicit ControlLease(std::chrono::milliseconds timeout) : timeout_(timeout) {}

    // Takes a free lease, or renews it if `current_id` is the holder's. Error lease_held otherwise.
    Result<Holder> take(std::string label, std::optional<std::uint64_t> ws_session,
                        std::optional<std::string_view> current_id, Clock::time_point now);
    // True if `id` held the lease (which is now free).
    bool release(std::string_view id, Clock::time_point now);
    // Activity by the holder pushes the expiry out; false if `id` does not hold the lease.
    bool renew(std::string_view id, Clock::time_point now);
    bool renew_ws(std::uint64_t session, Clock::time_point now);
    void ws_closed(std::uint64_t session, Clock::time_point now);

    Verdict check(std::optional<std::string_view> id, Clock::time_point now);
    // The holder, after expiring a lease whose time is up.
    const std::optional<Holder>& current(Clock::time_point now);
    std::chrono::milliseconds timeout() const { return timeout_; }

    // Called after every take, release and expiry (not on renewals) with the new holder, so
    // the server can publish lease state.
    void on_change(std::function<void(const std::optional<Holder>&)> callback) {
        on_change_ = std::move(callback);
    }

private:
    void expire_if_due(Clock::time_point now);
    void clear();

    std::chrono::milliseconds timeout_;
    std::optional<Holder> holder_;
    std::function<void(const std::optional<Holder>&)> on_change_;
};

}  // namespace armd::api
