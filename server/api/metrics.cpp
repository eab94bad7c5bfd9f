#include "api/metrics.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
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

std::string render_value(double value) {
    if (std::isnan(value)) return "NaN";
    if (std::isinf(value)) return value > 0 ? "+Inf" : "-Inf";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", value);
    return buf;
}

template <typename Metric>
Metric& find_or_add(std::map<std::string, std::unique_ptr<Metric>>& metrics, const Labels& labels) {
    auto& slot = metrics[render_labels(labels)];
    if (!slot) slot = std::make_unique<Metric>();
    return *slot;
}

template <typename Metric>
void append_samples(std::string& out, const std::string& name,
                    const std::map<std::string, std::unique_ptr<Metric>>& metrics) {
    for (const auto& [labels, metric] : metrics) {
        out += name + labels + ' ' + render_value(metric->value()) + '\n';
    }
}

}  // namespace

Metrics::Family& Metrics::family(const std::string& name, const std::string& help, Type type) {
    if (!valid_name(name, true)) throw std::invalid_argument("bad metric name: " + name);
    auto [it, inserted] = families_.try_emplace(name, Family{type, help, {}, {}});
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

std::string Metrics::exposition() const {
    std::string out;
    for (const auto& [name, fam] : families_) {
        out += "# HELP " + name + ' ' + escape(fam.help, false) + '\n';
        out += "# TYPE " + name + (fam.type == Type::counter ? " counter\n" : " gauge\n");
        append_samples(out, name, fam.counters);
        append_samples(out, name, fam.gauges);
    }
    return out;
}

}  // namespace armd::api
