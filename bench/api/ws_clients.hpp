#pragma once
// N WebSocket clients subscribed to the IR stream without throttling. Each push's `t` is the
// hub's Unix time at publish (docs/api.md); client and server share the host's CLOCK_REALTIME,
// so receive time minus `t` is the publish-to-delivery latency itself, not an inter-arrival
// estimate. A clock step during the run would show as an outlier.
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace bench {

struct WsResult {
    int requested = 0;
    int subscribed = 0;              // clients that got auth_ok and subscribed
    std::vector<double> latency_ms;  // one per IR message received, all clients
};

WsResult run_ws_clients(std::uint16_t port, const std::string& token, int clients, std::chrono::seconds duration);

}  // namespace bench
