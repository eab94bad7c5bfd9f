#pragma once
// Timestamps at the JSON boundary: ISO 8601 in UTC with milliseconds, the form JavaScript's
// Date.toISOString() writes, so the page's filters round-trip.
#include <chrono>
#include <optional>
#include <string>
#include <string_view>

namespace armd {

// The store's timestamps are this type too.
using UtcTime = std::chrono::sys_time<std::chrono::microseconds>;

inline UtcTime utc_now() { return std::chrono::time_point_cast<std::chrono::microseconds>(std::chrono::system_clock::now()); }

std::string iso_text(UtcTime t);
// "2024-05-01T12:00:00Z", with optional fractional seconds; nullopt for anything else.
std::optional<UtcTime> parse_iso(std::string_view text);

}  // namespace armd
