#include "api/metrics.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace armd::api {
namespace {

bool valid_name(const std::string& name, bool allow_colon) {
    if (name.empty() || std::isdigit(static_cast<unsigned char>(name.front()))) return false;
    for (unsigned char c : name) {
        if (!(std::isalnum(c) || c == '_' || (allow_colon && c == ':'))) return false;
    }
    return true;
}

std::string escape(const std::string& text, bool quote_too) {
    std::string out;
    for (char c : text) {
        if (c == '\\') {
            out += "\\\\";
        } else if (c == '\n') {
            out += "\\n";
        } else if (quote_too && c == '"') {
            out += "\\\"";
        } else {
            out += c;
        }
    }
    return out;
}

std::string render_labels(const Labels& labels) {
    if (labels.empty()) return {};
    std::string out = "{";
    for (const auto& [key, value] : labels) {
        if (!valid_name(key, false)) throw std::invalid_argument("bad metric label name: " + key);
        if (out.size() > 1) out += ',';
        out += key + "=\"" + escape(value, true) + '"';
    }
    return out + '}';
}

// The shortest text that reads back as the same double, in %g's style: what Prometheus's Go
// client writes. A bucket's `le` is matched as text in PromQL, so 0.1 must read "0.1" (not
// 0.10000000000000001) and 0.0005 "0.0005" (not 5e-04), as on every other scraped target.
std::string render_value(double value) {
    if (std::isnan(value)) return "NaN";
    if (std::isinf(value)) return value > 0 ? "+Inf" : "-Inf";
    char buf[32];
    const auto end = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general).ptr;
    return std::string(buf, end);
}

// `labels` as render_labels gave them, with one more pair at the end.
std::string with_label(const std::string& labels, const std::string& key, const std::string& value) {
    const std::string pair = key + "=\"" + value + '"';
    return labels.empty() ? '{' + pair + '}' : labels.substr(0, labels.size() - 1) + ',' + pair + '}';
}

void check_bounds(const std::vector<double>& bounds) {
    const bool finite = std::ranges::all_of(bounds, [](double b) { return std::isfinite(b); });
    if (!finite || std::ranges::adjacent_find(bounds, std::greater_equal<>()) != bounds.end())
        throw std::invalid_argument("histogram bounds must be finite and strictly ascending");
}

template <typename Metric, typename... Args>
Metric& find_or_add(std::map<std::string, std::unique_ptr<Metric>>& metrics, const Labels& labels,
                    const Args&... args) {
    auto& slot = metrics[render_labels(labels)];
    if (!slot) slot = std::make_unique<Metric>(args...);
    return *slot;
}

template <typename Metric>
void append_samples(std::string& out, const std::string& name,
                    const std::map<std::string, std::unique_ptr<Metric>>& metrics) {
    for (const auto& [labels, metric] : metrics) {
        out += name + labels + ' ' + render_value(metric->value()) + '\n';
    }
}

void append_histograms(std::string& out, const std::string& name,
                       const std::map<std::string, std::unique_ptr<Histogram>>& histograms) {
    for (const auto& [labels, histogram] : histograms) {
        const auto buckets = histogram->cumulative();
        const auto& bounds = histogram->bounds();
        for (std::size_t i = 0; i < buckets.size(); ++i) {
            const double le = i < bounds.size() ? bounds[i] : std::numeric_limits<double>::infinity();
            out += name + "_bucket" + with_label(labels, "le", render_value(le)) + ' ' +
                   std::to_string(buckets[i]) + '\n';
        }
        out += name + "_sum" + labels + ' ' + render_value(histogram->sum()) + '\n';
        out += name + "_count" + labels + ' ' + std::to_string(histogram->count()) + '\n';
    }
}

// In the order of Metrics::Type.
constexpr const char* kTypeNames[] = {"counter", "gauge", "histogram"};

}  // namespace

Histogram::Histogram(std::vector<double> bounds) : bounds_(std::move(bounds)), counts_(bounds_.size() + 1, 0) {}

void Histogram::observe(double value) {
    const auto bucket = std::ranges::find_if(bounds_, [value](double bound) { return value <= bound; });
    ++counts_[static_cast<std::size_t>(bucket - bounds_.begin())];
    sum_ += value;
}

std::vector<std::uint64_t> Histogram::cumulative() const {
    std::vector<std::uint64_t> out(counts_.size());
    std::partial_sum(counts_.begin(), counts_.end(), out.begin());
    return out;
}

std::uint64_t Histogram::count() const { return std::accumulate(counts_.begin(), counts_.end(), std::uint64_t{0}); }

Metrics::Family& Metrics::family(const std::string& name, const std::string& help, Type type) {
    if (!valid_name(name, true)) throw std::invalid_argument("bad metric name: " + name);
    auto [it, inserted] = families_.try_emplace(name, Family{type, help, {}, {}, {}, {}});
    if (!inserted && it->second.type != type) {
        throw std::invalid_argument("metric " + name + " is registered with another type");
    }
    return it->second;
}

Counter& Metrics::counter(const std::string& name, const std::string& help, const Labels& labels) {
    return find_or_add(family(name, help, Type::counter).counters, labels);
}

Gauge& Metrics::gauge(const std::string& name, const std::string& help, const Labels& labels) {
    return find_or_add(family(name, help, Type::gauge).gauges, labels);
}

Histogram& Metrics::histogram(const std::string& name, const std::string& help, const std::vector<double>& bounds,
                              const Labels& labels) {
    check_bounds(bounds);
    if (std::ranges::any_of(labels, [](const auto& label) { return label.first == "le"; }))
        throw std::invalid_argument("metric " + name + ": `le` is the histogram's own label");
    Family& fam = family(name, help, Type::histogram);
    if (fam.histograms.empty()) fam.bounds = bounds;
    if (fam.bounds != bounds) throw std::invalid_argument("metric " + name + " is registered with other buckets");
    return find_or_add(fam.histograms, labels, fam.bounds);
}

void Metrics::on_collect(std::function<void()> refresh) { collectors_.push_back(std::move(refresh)); }

std::string Metrics::exposition() {
    for (const auto& refresh : collectors_) refresh();
    std::string out;
    for (const auto& [name, fam] : families_) {
        out += "# HELP " + name + ' ' + escape(fam.help, false) + '\n';
        out += "# TYPE " + name + ' ' + kTypeNames[static_cast<int>(fam.type)] + '\n';
        append_samples(out, name, fam.counters);
        append_samples(out, name, fam.gauges);
        append_histograms(out, name, fam.histograms);
    }
    return out;
}

}  // namespace armd::api
