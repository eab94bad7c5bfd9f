#pragma once
// The appliance's own figures on /metrics, next to the server's request, WebSocket and process
// figures: link state and faults, IR samples, jobs by final status, objects sorted by class and
// outcome, sort-cycle times. Every labelled series is registered at zero from the start, so a
// scraper's rate() and increase() see the first event too.
#include <map>
#include <utility>
#include <vector>

#include "api/metrics.hpp"
#include "routes/domain.hpp"

namespace armd::routes {

class MetricsFeed {
public:
    MetricsFeed(api::Metrics& metrics, Domain& domain);
    // Subscribes to the device and the sorting service, once.
    void bind();

private:
    // One of the device's LinkCounters, as a counter that adds what is new since the last look.
    struct DeviceCount {
        std::uint64_t device::LinkCounters::*field;
        api::Counter* counter;
        std::uint64_t seen = 0;
    };

    static std::vector<DeviceCount> device_counts(api::Metrics& metrics);
    void on_device(const device::DeviceState& state);
    void on_job(const sorting::JobSnapshot& job);
    void on_object(const store::SortedObject& object);

    Domain& d_;
    device::Subscription device_;
    device::Subscription jobs_;
    device::Subscription objects_;
    device::Subscription cycles_;
    api::Gauge& link_up_;
    api::Gauge& job_running_;
    api::Histogram& cycle_time_;
    std::vector<DeviceCount> device_counts_;
    std::map<sorting::JobState, api::Counter*> jobs_ended_;
    std::map<std::pair<store::HeightClass, store::Outcome>, api::Counter*> objects_sorted_;
};

}  // namespace armd::routes
