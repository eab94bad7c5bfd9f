#pragma once
// DNS-rebinding defence: a hostile page can make its own name resolve to the appliance's
// address, and the browser then sends it requests as if same-origin, but it cannot change the
// Host header from its own name. So a request naming a Host the server does not answer to is
// refused before routing.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace armd::api {

// True for a request that may be served: no Host (no browser sends none), an IP literal (a
// rebinding needs a name, and a container or a NAT shows the server under addresses it cannot
// list), localhost and its subdomains (browsers resolve them to loopback themselves), or one of
// `names` (the machine's names and --allow-host), case-insensitively, with any port.
bool host_allowed(std::optional<std::string_view> host, const std::vector<std::string>& names);

}  // namespace armd::api
