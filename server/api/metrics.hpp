#pragma once
// A tiny metrics registry with Prometheus text exposition (format 0.0.4). Counters, gauges and
// histograms with fixed label sets; a metric is looked up once and then updated through its
// reference. Single-threaded: every update and the exposition run on the io_context thread.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace armd::api {

using Labels = std::vector<std::pair<std::string, std::string>>;

class Counter {
public:
    void inc(double amount = 1) { value_ += amount; }
    double value() const { return value_; }

private:
    double value_ = 0;
};

class Gauge {
public:
    void set(double value) { value_ = value; }
    void add(double amount) { value_ += amount; }
    double value() const { return value_; }

private:
    double value_ = 0;
};

class Histogram {
public:
    // `bounds` are the buckets' upper bounds, ascending; the +Inf bucket is implied.
    explicit Histogram(std::vector<double> bounds);
    // A NaN lands in +Inf and makes the sum NaN, as in Prometheus's own client libraries.
    void observe(double value);

    const std::vector<double>& bounds() const { return bounds_; }
    // Observations at or below each bound, then all of them: the `_bucket` values as exposed.
    std::vector<std::uint64_t> cumulative() const;
    double sum() const { return sum_; }
    std::uint64_t count() const;

private:
    std::vector<double> bounds_;
    std::vector<std::uint64_t> counts_;  // per bucket, not cumulative; the last is +Inf's
    double sum_ = 0;
};

class Metrics {
public:
    // The same name and labels return the same metric. Throws std::invalid_argument on a name
    // that is not a Prometheus name, or one already registered with another type: both are
    // programming errors.
    Counter& counter(const std::string& name, const std::string& help, const Labels& labels = {});
    Gauge& gauge(const std::string& name, const std::string& help, const Labels& labels = {});
    // The family's buckets are fixed by its first registration. Also throws on bounds that are
    // not finite and strictly ascending, on other bounds than the family's, and on a label `le`.
    Histogram& histogram(const std::string& name, const std::string& help, const std::vector<double>& bounds,
                         const Labels& labels = {});

    // For figures that are cheaper to read than to track (a queue's depth, the process's memory):
    // `refresh` runs at the start of every exposition() and sets its gauges (or counters) from
    // their source, e.g.
    //   auto& depth = metrics.gauge("armd_mqtt_outbox_depth", "Entries waiting for the broker");
    //   metrics.on_collect([&depth, &outbox] { depth.set(outbox.size()); });
    // Register the metrics first, outside `refresh`. There is no unregistering: what `refresh`
    // captures must outlive every later exposition(), i.e. the server.
    void on_collect(std::function<void()> refresh);

    // Runs the on_collect callbacks, then renders every family sorted by name.
    std::string exposition();

private:
    enum class Type { counter, gauge, histogram };
    struct Family {
        Type type;
        std::string help;
        std::vector<double> bounds;  // a histogram's
        std::map<std::string, std::unique_ptr<Counter>> counters;  // by rendered label set
        std::map<std::string, std::unique_ptr<Gauge>> gauges;
        std::map<std::string, std::unique_ptr<Histogram>> histograms;
    };

    Family& family(const std::string& name, const std::string& help, Type type);

    std::map<std::string, Family> families_;
    std::vector<std::function<void()>> collectors_;
};

}  // namespace armd::api
