#pragma once
// Slows down token guessing per client address: the server answers repeated bad tokens later and
// later, then with 429. Pure bookkeeping with the time passed in; the session does the waiting
// on a timer so the io_context never blocks.
#include <chrono>
#include <string>
#include <unordered_map>

#include "api/config.hpp"

namespace armd::api {

class AuthThrottle {
public:
    using Clock = std::chrono::steady_clock;

    explicit AuthThrottle(AuthThrottleConfig config) : config_(config) {}

    // True once the address has failed `block_after` times (after decay): answer 429.
    bool blocked(const std::string& address, Clock::time_point now);
    // Counts a bad token and returns how long to wait before answering 401.
    milliseconds record_failure(const std::string& address, Clock::time_point now);
    void record_success(const std::string& address) { failures_.erase(address); }

    // Failures currently charged to the address, after decay.
    std::size_t failures(const std::string& address, Clock::time_point now);

private:
    struct Entry {
        std::size_t failures = 0;
        Clock::time_point last_decay;
    };

    void decay(Entry& entry, Clock::time_point now) const;
    // Forgets fully decayed addresses so a scan from many addresses cannot grow the table forever.
    void prune(Clock::time_point now);

    AuthThrottleConfig config_;
    std::unordered_map<std::string, Entry> failures_;
};

}  // namespace armd::api
