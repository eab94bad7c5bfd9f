#pragma once
// Timestamps at the JSON boundary: ISO 8601 in UTC with milliseconds, the form JavaScript's
// Date.toISOString() writes, so the page's filters round-trip.
#include <optional>
#include <string>
#include <string_view>

#include "store/records.hpp"

namespace armd::routes {

std::string iso_text(store::Timestamp t);
// "2024-05-01T12:00:00Z", with optional fractional seconds; nullopt for anything else.
std::optional<store::Timestamp> parse_iso(std::string_view text);

}  // namespace armd::routes
