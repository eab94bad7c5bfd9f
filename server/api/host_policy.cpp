#include "api/host_policy.hpp"

#include <arpa/inet.h>

#include <algorithm>
#include <cctype>

namespace armd::api {
namespace {

std::string lower(std::string_view text) {
    std::string out(text);
    std::ranges::transform(out, out.begin(), [](unsigned char c) { return std::tolower(c); });
    return out;
}

bool is_address(const std::string& text, int family) {
    unsigned char bytes[16];
    return ::inet_pton(family, text.c_str(), bytes) == 1;
}

// The name or address without its port: "[::1]:8080" gives "[::1]", "arm.local:80" "arm.local".
std::string_view without_port(std::string_view host) {
    if (host.starts_with('[')) {
        const auto close = host.find(']');
        return close == host.npos ? host : host.substr(0, close + 1);
    }
    const auto colon = host.rfind(':');
    if (colon == host.npos) return host;
    const auto port = host.substr(colon + 1);
    const bool digits = std::ranges::all_of(port, [](unsigned char c) { return std::isdigit(c); });
    return digits ? host.substr(0, colon) : host;
}

}  // namespace

bool host_allowed(std::optional<std::string_view> host, const std::vector<std::string>& names) {
    if (!host || host->empty()) return true;
    std::string name = lower(without_port(*host));
    if (name.size() > 2 && name.front() == '[' && name.back() == ']')
        return is_address(name.substr(1, name.size() - 2), AF_INET6);
    if (is_address(name, AF_INET)) return true;
    if (name.ends_with('.')) name.pop_back();  // "localhost." is the same name, fully qualified
    if (name == "localhost" || name.ends_with(".localhost")) return true;
    return std::ranges::any_of(names, [&](const std::string& allowed) { return lower(allowed) == name; });
}

}  // namespace armd::api
