#pragma once
// The appliance's own figures on /metrics, next to the server's request and WebSocket counts:
// link state, serial errors, jobs by final status, objects sorted by class.
#include "api/metrics.hpp"
#include "routes/domain.hpp"

namespace armd::routes {

class MetricsFeed {
public:
    MetricsFeed(api::Metrics& metrics, Domain& domain);
    // Subscribes to the device and the sorting service, once.
    void bind();

private:
    void on_device(const device::DeviceState& state);
    void on_job(const sorting::JobSnapshot& job);

    api::Metrics& metrics_;
    Domain& d_;
    device::Subscription device_;
    device::Subscription jobs_;
    device::Subscription objects_;
    api::Gauge& link_up_;
    api::Gauge& job_running_;
    device::LinkCounters seen_{};
};

}  // namespace armd::routes
