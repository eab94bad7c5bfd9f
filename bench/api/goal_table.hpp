#pragma once
// The benches' table of figures against goals, in Markdown. A figure with a goal that is not met
// prints NOT and makes the run fail: a bench that misses a goal must not exit 0.
#include <cstdio>
#include <string>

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

}  // namespace bench
