#include "api/auth_throttle.hpp"

#include <algorithm>
#include <iterator>

namespace armd::api {
namespace {

constexpr std::size_t kPruneAbove = 1024;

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

milliseconds AuthThrottle::record_failure(const std::string& address, Clock::time_point now) {
    prune(now);
    auto [it, inserted] = failures_.try_emplace(address, Entry{0, now});
    if (!inserted) decay(it->second, now);
    const std::size_t count = ++it->second.failures;
    if (count <= config_.free_failures) return milliseconds{0};
    // Doubling per failure, computed with a capped shift so many failures cannot overflow.
    const std::size_t doublings = std::min<std::size_t>(count - config_.free_failures - 1, 20);
    const auto factor = static_cast<milliseconds::rep>(1) << doublings;
    return std::min(config_.max_delay, config_.base_delay * factor);
}

}  // namespace armd::api
