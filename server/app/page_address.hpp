#pragma once
// The page's address as `armd serve` prints it when it listens and `armd token` prints it again:
// the listen address, and the token in the fragment. A browser never sends the fragment, so the
// token stays out of every server's and proxy's request log; the page takes it from there.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace armd::app {

// "http://HOST:PORT/" ("https://" for a server with TLS; an IPv6 host in brackets), then
// "#token=TOKEN" when a token is given.
std::string page_address(std::string_view host, std::uint16_t port, bool https,
                         std::string_view token = {});

// What a browser on the LAN calls this machine: its host name, the name without its domain, and
// the name mDNS gives it, the host name first; empty when the host has no name.
std::vector<std::string> machine_names();
// The host name without its domain; "localhost" when the host has no name.
std::string host_name();

}  // namespace armd::app
