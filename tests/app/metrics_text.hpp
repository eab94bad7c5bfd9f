#pragma once
// Reading figures off a /metrics answer.
#include <optional>
#include <string>

namespace armd::app::test {

// The value of one series, named as exposed (`armd_jobs_total{status="error"}`); nullopt if the
// exposition has no such line.
inline std::optional<double> metric_sample(const std::string& exposition, const std::string& series) {
    const std::string text = '\n' + exposition;
    const auto at = text.find('\n' + series + ' ');
    if (at == std::string::npos) return std::nullopt;
    return std::stod(text.substr(at + series.size() + 2));
}

}  // namespace armd::app::test
