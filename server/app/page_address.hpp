#pragma once
// The page's address as `armd serve` prints it when it listens and `armd token` prints it again:
// the listen address, and the token in the fragment. A browser never sends the fragment, so the
// token stays out of every server's and proxy's request log; the page takes it from there.
#include <cstdint>
#include <string>
#include <string_view>

namespace armd::app {

// "http://HOST:PORT/" ("https://" for a server with TLS; an IPv6 host in brackets), then
// "#token=TOKEN" when a token is given.
std::string page_address(std::string_view host, std::uint16_t port, bool https,
                         std::string_view token = {});

}  // namespace armd::app
