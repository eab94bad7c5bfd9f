#include "api/auth_throttle.hpp"

#include <algorithm>
#include <iterator>

namespace armd::api {
namespace {

constexpr std::size_t kPruneAbove = 1024;
// Longer tokens always count as new guesses, so that remembering them stays cheap.
constexpr std::size_t kRememberUpTo = 128;

}  // namespace

void AuthThrottle::decay(Entry& entry, Clock::time_point now) const {
    if (config_.decay.count() <= 0) return;
    const auto periods = static_cast<std::size_t>((now - entry.last_decay) / config_.decay);
    if (periods == 0) return;
    entry.failures -= std::min(entry.failures, periods);
    entry.last_decay += periods * config_.decay;
}

void AuthThrottle::prune(Clock::time_point now) {
    if (failures_.size() <= kPruneAbove) return;
    for (auto it = failures_.begin(); it != failures_.end();) {
        decay(it->second, now);
        it = it->second.failures == 0 ? failures_.erase(it) : std::next(it);
    }
}

std::size_t AuthThrottle::failures(const std::string& address, Clock::time_point now) {
    const auto it = failures_.find(address);
    if (it == failures_.end()) return 0;
    decay(it->second, now);
    return it->second.failures;
}

bool AuthThrottle::blocked(const std::string& address, Clock::time_point now) {
    return failures(address, now) >= config_.block_after;
}

bool AuthThrottle::repeats(const Entry& entry, std::string_view token) {
    if (token.size() > kRememberUpTo) return false;
    const auto kept = entry.recent.begin() + static_cast<std::ptrdiff_t>(std::min(entry.remembered, entry.recent.size()));
    return std::find(entry.recent.begin(), kept, token) != kept;
}

void AuthThrottle::remember(Entry& entry, std::string_view token) {
    if (token.size() > kRememberUpTo) return;
    entry.recent[entry.remembered % entry.recent.size()] = token;
    ++entry.remembered;
}

milliseconds AuthThrottle::record_failure(const std::string& address, std::string_view token,
                                          Clock::time_point now) {
    prune(now);
    auto [it, inserted] = failures_.try_emplace(address, Entry{0, now, {}, 0});
    if (!inserted) decay(it->second, now);
    if (repeats(it->second, token)) return milliseconds{0};
    remember(it->second, token);
    const std::size_t count = ++it->second.failures;
    if (count <= config_.free_failures) return milliseconds{0};
    // Doubling per failure, computed with a capped shift so many failures cannot overflow.
    const std::size_t doublings = std::min<std::size_t>(count - config_.free_failures - 1, 20);
    const auto factor = static_cast<milliseconds::rep>(1) << doublings;
    return std::min(config_.max_delay, config_.base_delay * factor);
}

}  // namespace armd::api
