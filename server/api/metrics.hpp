#pragma once
// A tiny metrics registry with Prometheus text exposition (format 0.0.4). Counters and gauges
// with fixed label sets; a metric is looked up once and then updated through its reference.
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

class Metrics {
public:
    // The same name and labels return the same metric. Throws std::invalid_argument on a name
    // that is not a Prometheus name, or one already registered with the other type: both are
    // programming errors.
    Counter& counter(const std::string& name, const std::string& help, const Labels& labels = {});
    Gauge& gauge(const std::string& name, const std::string& help, const Labels& labels = {});

    std::string exposition() const;

private:
    enum class Type { counter, gauge };
    struct Family {
        Type type;
        std::string help;
        std::map<std::string, std::unique_ptr<Counter>> counters;  // by rendered label set
        std::map<std::string, std::unique_ptr<Gauge>> gauges;
    };

    Family& family(const std::string& name, const std::string& help, Type type);

    std::map<std::string, Family> families_;
};

}  // namespace armd::api
