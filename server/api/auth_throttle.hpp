#pragma once
// Slows down token guessing per client address: the server answers repeated bad tokens later and
// later, then with 429. Only new guesses count: a page left open with a stale token repeats the
// same one on every poll, and must not lock everyone behind its address (a proxy, localhost) out.
// Pure bookkeeping with the time passed in; the session does the waiting on a timer so the
// io_context never blocks.
#include <array>
#include <chrono>
#include <string>
#include <string_view>
#include <unordered_map>

#include "api/config.hpp"

namespace armd::api {

class AuthThrottle {
public:
    using Clock = std::chrono::steady_clock;

    explicit AuthThrottle(AuthThrottleConfig config) : config_(config) {}

    // True once the address has failed `block_after` times (after decay): answer 429.
    bool blocked(const std::string& address, Clock::time_point now);
    // Counts a bad token, unless it is one of the address's last few, and returns how long to
    // wait before answering 401 (none for a repeat: it teaches the guesser nothing).
    milliseconds record_failure(const std::string& address, std::string_view token, Clock::time_point now);
    void record_success(const std::string& address) { failures_.erase(address); }

    // Failures currently charged to the address, after decay.
    std::size_t failures(const std::string& address, Clock::time_point now);

private:
    struct Entry {
        std::size_t failures = 0;
        Clock::time_point last_decay;
        std::array<std::string, 4> recent;  // the last bad tokens, oldest overwritten first
        std::size_t remembered = 0;  // how many bad tokens `recent` has seen, at most its size kept
    };

    static bool repeats(const Entry& entry, std::string_view token);
    static void remember(Entry& entry, std::string_view token);

    void decay(Entry& entry, Clock::time_point now) const;
    // Forgets fully decayed addresses so a scan from many addresses cannot grow the table forever.
    void prune(Clock::time_point now);

    AuthThrottleConfig config_;
    std::unordered_map<std::string, Entry> failures_;
};

}  // namespace armd::api
