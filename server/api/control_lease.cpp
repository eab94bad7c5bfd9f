#include "api/control_lease.hpp"

#include "api/api_token.hpp"

namespace armd::api {
namespace {

// 128 random bits are plenty for a capability that lives seconds to minutes.
constexpr std::size_t kLeaseIdHexDigits = 32;

}  // namespace

void ControlLease::clear() {
    holder_.reset();
    if (on_change_) on_change_(holder_);
}

void ControlLease::expire_if_due(Clock::time_point now) {
    if (holder_ && now >= holder_->expires) clear();
}

Result<ControlLease::Holder> ControlLease::take(std::string label,
                                                std::optional<std::uint64_t> ws_session,
                                                std::optional<std::string_view> current_id,
                                                Clock::time_point now) {
    expire_if_due(now);
    if (holder_) {
        if (current_id && token_equals(*current_id, holder_->id)) {
            holder_->expires = now + timeout_;
            return *holder_;
        }
        return make_error("lease_held", "another client holds the control lease");
    }
    auto id = generate_token();
    if (!id) return id.error();
    holder_ = Holder{id.value().substr(0, kLeaseIdHexDigits), std::move(label), now + timeout_,
                     ws_session};
    if (on_change_) on_change_(holder_);
    return *holder_;
}

bool ControlLease::release(std::string_view id, Clock::time_point now) {
    expire_if_due(now);
    if (!holder_ || !token_equals(id, holder_->id)) return false;
    clear();
    return true;
}

bool ControlLease::renew(std::string_view id, Clock::time_point now) {
    expire_if_due(now);
    if (!holder_ || !token_equals(id, holder_->id)) return false;
    holder_->expires = now + timeout_;
    return true;
}

bool ControlLease::renew_ws(std::uint64_t session, Clock::time_point now) {
    expire_if_due(now);
    if (!holder_ || holder_->ws_session != session) return false;
    holder_->expires = now + timeout_;
    return true;
}

void ControlLease::ws_closed(std::uint64_t session, Clock::time_point now) {
    expire_if_due(now);
    if (holder_ && holder_->ws_session == session) clear();
}

ControlLease::Verdict ControlLease::check(std::optional<std::string_view> id,
                                          Clock::time_point now) {
    expire_if_due(now);
    if (!holder_) return Verdict::required;
    return id && token_equals(*id, holder_->id) ? Verdict::granted : Verdict::held_by_other;
}

const std::optional<ControlLease::Holder>& ControlLease::current(Clock::time_point now) {
    expire_if_due(now);
    return holder_;
}

}  // namespace armd::api
