#pragma once
// The benches' table of figures against goals, in Markdown. A figure with a goal that is not met
// prints NOT and makes the run fail: a bench that misses a goal must not exit 0.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace bench {

class GoalTable {
public:
    // Widths of the figure, measured and goal columns.
    GoalTable(int figure, int measured, int goal) : figure_(figure), measured_(measured), goal_(goal) {
        std::printf("| %-*s | %-*s | %-*s | %-4s |\n", figure_, "figure", measured_, "measured", goal_, "goal", "");
        std::printf("|%s|%s|%s|%s|\n", dashes(figure_).c_str(), dashes(measured_).c_str(), dashes(goal_).c_str(),
                    dashes(4).c_str());
    }

    // A figure without a goal is context for the others: its verdict column stays empty.
    void row(const std::string& figure, const std::string& value, const char* goal = "", bool met = true) {
        const char* verdict = *goal == '\0' ? "" : met ? "met" : "NOT";
        std::printf("| %-*s | %-*s | %-*s | %-4s |\n", figure_, figure.c_str(), measured_, value.c_str(), goal_, goal,
                    verdict);
        failed_ = failed_ || !met;
    }
    bool failed() const { return failed_; }

private:
    static std::string dashes(int width) { return std::string(static_cast<std::size_t>(width) + 2, '-'); }

    int figure_;
    int measured_;
    int goal_;
    bool failed_ = false;
};

// The q-quantile of the samples (nearest rank below), -1 when there are none.
inline double percentile(std::vector<double> v, double q) {
    if (v.empty()) return -1;
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

// v with `digits` decimals, for the table's measured column.
inline std::string fixed(double v, int digits) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

}  // namespace bench
