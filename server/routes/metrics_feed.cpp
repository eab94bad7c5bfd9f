#include "routes/metrics_feed.hpp"

#include <array>
#include <string>

namespace armd::routes {
namespace {

using device::LinkCounters;
using sorting::JobState;
using store::HeightClass;
using store::Outcome;

// Upper bounds in seconds around the planned cycle of the shipped arm (1.3 s of motion, plus the
// readings and a slower arm's or a slot's longer way).
const std::vector<double> kCycleSeconds{1, 1.5, 2, 2.5, 3, 4, 5, 6, 8, 10, 15, 20, 30, 60};

constexpr std::array kLinkFaults{
    std::pair{"bad_crc", &LinkCounters::bad_crc},
    std::pair{"timeout", &LinkCounters::timeouts},
    std::pair{"firmware_error", &LinkCounters::firmware_errors},
    std::pair{"resend", &LinkCounters::resends},
    std::pair{"disconnect", &LinkCounters::disconnects},
};

constexpr std::array kJobStates{JobState::running, JobState::pausing,   JobState::paused,
                                JobState::stopping, JobState::completed, JobState::stopped,
                                JobState::aborted,  JobState::error,     JobState::interrupted};
constexpr std::array kClasses{HeightClass::short_object, HeightClass::tall_object, HeightClass::unknown};
constexpr std::array kOutcomes{Outcome::placed, Outcome::dropped, Outcome::flagged};

std::map<JobState, api::Counter*> job_counters(api::Metrics& metrics) {
    std::map<JobState, api::Counter*> counters;
    for (const JobState state : kJobStates) {
        if (!sorting::is_final(state)) continue;
        counters[state] = &metrics.counter("armd_jobs_total", "Jobs ended, by final status",
                                           {{"status", std::string(sorting::to_string(state))}});
    }
    return counters;
}

std::map<std::pair<HeightClass, Outcome>, api::Counter*> object_counters(api::Metrics& metrics) {
    std::map<std::pair<HeightClass, Outcome>, api::Counter*> counters;
    for (const HeightClass height_class : kClasses) {
        for (const Outcome outcome : kOutcomes) {
            counters[{height_class, outcome}] =
                &metrics.counter("armd_objects_sorted_total", "Objects sorted, by class and outcome",
                                 {{"class", std::string(store::to_string(height_class))},
                                  {"outcome", std::string(store::to_string(outcome))}});
        }
    }
    return counters;
}

}  // namespace

MetricsFeed::MetricsFeed(api::Metrics& metrics, Domain& domain)
    : d_(domain),
      link_up_(metrics.gauge("armd_link_up", "1 while the link to the board is ready")),
      job_running_(metrics.gauge("armd_job_running", "1 while a sorting job runs")),
      cycle_time_(metrics.histogram("armd_sort_cycle_seconds",
                                    "A placed object's cycle, first reading to the arm back at the measure pose, "
                                    "by the board's clock",
                                    kCycleSeconds)),
      device_counts_(device_counts(metrics)),
      jobs_ended_(job_counters(metrics)),
      objects_sorted_(object_counters(metrics)) {}

std::vector<MetricsFeed::DeviceCount> MetricsFeed::device_counts(api::Metrics& metrics) {
    std::vector<DeviceCount> counts;
    for (const auto& [kind, field] : kLinkFaults) {
        counts.push_back(
            {field, &metrics.counter("armd_serial_errors_total", "Serial link faults by kind", {{"kind", kind}})});
    }
    counts.push_back(
        {&LinkCounters::ir_samples, &metrics.counter("armd_ir_samples_total", "IR distance samples received")});
    return counts;
}

void MetricsFeed::bind() {
    for (auto& count : device_counts_) count.seen = d_.device->state().counters.*count.field;
    device_ = d_.device->subscribe([this](const device::DeviceState& s, const device::DeviceEvent&) { on_device(s); });
    jobs_ = d_.sorting->subscribe_jobs([this](const sorting::JobSnapshot& job) { on_job(job); });
    objects_ = d_.sorting->subscribe_objects([this](const store::SortedObject& object) { on_object(object); });
    cycles_ = d_.sorting->subscribe_cycles(
        [this](const sorting::CycleTimeEvent& cycle) { cycle_time_.observe(cycle.cycle_time_s); });
}

// The device counts from its start; the counters here add what is new since the last look.
void MetricsFeed::on_device(const device::DeviceState& s) {
    link_up_.set(s.link == device::LinkState::ready ? 1 : 0);
    for (auto& count : device_counts_) {
        const std::uint64_t now = s.counters.*count.field;
        if (now > count.seen) count.counter->inc(static_cast<double>(now - count.seen));
        count.seen = now;
    }
}

void MetricsFeed::on_job(const sorting::JobSnapshot& job) {
    const bool ended = sorting::is_final(job.state);
    job_running_.set(ended ? 0 : 1);
    if (ended) jobs_ended_.at(job.state)->inc();
}

void MetricsFeed::on_object(const store::SortedObject& object) {
    objects_sorted_.at({object.height_class, object.outcome})->inc();
}

}  // namespace armd::routes
