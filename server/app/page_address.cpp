#include "app/page_address.hpp"

#include <unistd.h>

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

std::vector<std::string> machine_names() {
    char name[256] = {};
    if (::gethostname(name, sizeof name - 1) != 0 || name[0] == '\0') return {};
    std::string host(name);
    std::vector<std::string> names{host};
    if (const auto dot = host.find('.'); dot != std::string::npos) names.push_back(host.substr(0, dot));
    names.push_back(names.back() + ".local");
    return names;
}

std::string host_name() {
    const auto names = machine_names();
    return names.empty() ? "localhost" : names.front().substr(0, names.front().find('.'));
}

}  // namespace armd::app
