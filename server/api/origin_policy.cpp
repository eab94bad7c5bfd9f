#include "api/origin_policy.hpp"

#include <algorithm>
#include <cctype>

namespace armd::api {
namespace {

// Scheme and host compare case-insensitively (RFC 6454); a trailing slash is not part of an
// origin but some clients send one.
std::string normalise(std::string_view origin) {
    std::string out(origin);
    if (!out.empty() && out.back() == '/') out.pop_back();
    std::ranges::transform(out, out.begin(), [](unsigned char c) { return std::tolower(c); });
    return out;
}

}  // namespace

bool is_state_changing(std::string_view method) {
    return method == "POST" || method == "PUT" || method == "PATCH" || method == "DELETE";
}

bool origin_allowed(std::optional<std::string_view> origin, std::string_view host, bool secure,
                    const std::vector<std::string>& allowed_origins) {
    if (!origin) return true;
    const std::string presented = normalise(*origin);
    const std::string own = (secure ? "https://" : "http://") + std::string(host);
    if (!host.empty() && presented == normalise(own)) return true;
    return std::ranges::any_of(allowed_origins, [&](const std::string& allowed) {
        return normalise(allowed) == presented;
    });
}

}  // namespace armd::api
