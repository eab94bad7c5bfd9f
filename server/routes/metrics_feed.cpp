#include "routes/metrics_feed.hpp"

namespace armd::routes {

MetricsFeed::MetricsFeed(api::Metrics& metrics, Domain& domain)
    : metrics_(metrics),
      d_(domain),
      link_up_(metrics.gauge("armd_link_up", "1 while the link to the board is ready")),
      job_running_(metrics.gauge("armd_job_running", "1 while a sorting job runs")) {}

void MetricsFeed::bind() {
    seen_ = d_.device->state().counters;
    device_ = d_.device->subscribe([this](const device::DeviceState& s, const device::DeviceEvent&) { on_device(s); });
    jobs_ = d_.sorting->subscribe_jobs([this](const sorting::JobSnapshot& job) { on_job(job); });
    objects_ = d_.sorting->subscribe_objects([this](const store::SortedObject& object) {
        metrics_
            .counter("armd_objects_sorted_total", "Objects sorted, by class and outcome",
                     {{"class", std::string(store::to_string(object.height_class))},
                      {"outcome", std::string(store::to_string(object.outcome))}})
            .inc();
    });
}

// The device counts from its start; the counters here add what is new since the last look.
void MetricsFeed::on_device(const device::DeviceState& s) {
    link_up_.set(s.link == device::LinkState::ready ? 1 : 0);
    const auto add = [this](const char* kind, std::uint64_t now, std::uint64_t& before) {
        if (now > before)
            metrics_.counter("armd_serial_errors_total", "Serial link errors by kind", {{"kind", kind}})
                .inc(static_cast<double>(now - before));
        before = now;
    };
    add("bad_crc", s.counters.bad_crc, seen_.bad_crc);
    add("timeout", s.counters.timeouts, seen_.timeouts);
    add("firmware_error", s.counters.firmware_errors, seen_.firmware_errors);
    add("resend", s.counters.resends, seen_.resends);
    add("disconnect", s.counters.disconnects, seen_.disconnects);
}

void MetricsFeed::on_job(const sorting::JobSnapshot& job) {
    job_running_.set(sorting::is_final(job.state) ? 0 : 1);
    if (sorting::is_final(job.state))
        metrics_.counter("armd_jobs_total", "Jobs ended, by final status", {{"status", std::string(sorting::to_string(job.state))}})
            .inc();
}

}  // namespace armd::routes
