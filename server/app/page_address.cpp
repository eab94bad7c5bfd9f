#include "app/page_address.hpp"

namespace armd::app {

std::string page_address(std::string_view host, std::uint16_t port, bool https,
                         std::string_view token) {
    const bool ipv6 = host.find(':') != std::string_view::npos;
    std::string address = https ? "https://" : "http://";
    address += ipv6 ? "[" + std::string(host) + "]" : std::string(host);
    address += ":" + std::to_string(port) + "/";
    if (!token.empty()) address += "#token=" + std::string(token);
    return address;
}

}  // namespace armd::app
