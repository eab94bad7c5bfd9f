#pragma once
// N read-only WebSocket viewers, as the operator page would be: authenticated, subscribed to
// every live topic at the page's rate, reading until stop(). They run on one thread of their
// own. A viewer counts as lost when the server closes or drops it before stop(), and as
// starved when the longest silence between two of its messages exceeds the limit: IR samples
// alone come ~26 times a second, so a quiet viewer is one the server stopped serving.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace bench {

struct ViewerStats {
    bool subscribed = false;
    bool lost = false;     // closed or failed before stop()
    long messages = 0;
    double max_gap_s = 0;  // the longest silence after subscribing, up to stop()
    std::string error;     // why it was lost or never subscribed
};

class ViewerPool {
public:
    ViewerPool(std::uint16_t port, std::string token, int viewers);
    ~ViewerPool();
    ViewerPool(const ViewerPool&) = delete;
    ViewerPool& operator=(const ViewerPool&) = delete;

    // True once every viewer subscribed; false when the deadline came first.
    bool wait_subscribed(std::chrono::seconds deadline) const;
    // Closes every viewer and returns what each saw; only the first call has stats.
    std::vector<ViewerStats> stop();

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
    std::thread thread_;
};

}  // namespace bench
