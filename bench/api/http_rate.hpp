#pragma once
// Requests per second with wrk, for armd's /api/status and for nginx serving a static file of
// the same size: the same client, connections and duration, so the ratio compares the servers.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace bench {

struct WrkRun {
    int threads = 1;
    int connections = 32;
    int seconds = 10;
};

// wrk's "Requests/sec", or nothing if wrk failed or reported socket errors / non-2xx answers.
std::optional<double> wrk_rate(const std::string& url, const std::string& header, const WrkRun& run);

// The body of one authenticated GET over a fresh connection; nothing unless 200.
std::optional<std::string> http_get_body(std::uint16_t port, const std::string& target, const std::string& token);

// nginx on a free loopback port serving `bytes` bytes as /status.json from a temp dir; its
// wrk rate is measured and nginx stopped before returning.
std::optional<double> nginx_rate(std::size_t bytes, const WrkRun& run);

}  // namespace bench
