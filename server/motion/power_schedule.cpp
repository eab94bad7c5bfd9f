#include "motion/power_schedule.hpp"

#include <algorithm>
#include <numeric>
#include <string>

namespace armd::motion {

namespace {

int current_at(const Schedule& placed, int t_ms) {
    int total = 0;
    for (const ScheduledJob& p : placed) {
        if (p.start_ms <= t_ms && t_ms < p.finish_ms()) total += p.job.current_ma;
    }
    return total;
}

// The draw only rises where a job starts, so checking the job's own start and every start inside
// its span covers every instant of it.
bool fits(const Schedule& placed, const ServoJob& job, int start_ms, int budget_ma) {
    const int end_ms = start_ms + job.duration_ms;
    if (current_at(placed, start_ms) + job.current_ma > budget_ma) return false;
    return std::all_of(placed.begin(), placed.end(), [&](const ScheduledJob& p) {
        return p.start_ms <= start_ms || p.start_ms >= end_ms ||
               current_at(placed, p.start_ms) + job.current_ma <= budget_ma;
    });
}

int earliest_start(const Schedule& placed, const ServoJob& job, int budget_ma) {
    std::vector<int> candidates{0};
    for (const ScheduledJob& p : placed) candidates.push_back(p.finish_ms());
    std::sort(candidates.begin(), candidates.end());
    for (int t : candidates) {
        if (fits(placed, job, t, budget_ma)) return t;
    }
    // Past every finish nothing else moves, and the job alone fits by precondition.
    return candidates.back();
}

void sort_by_start(Schedule& schedule) {
    std::sort(schedule.begin(), schedule.end(), [](const ScheduledJob& a, const ScheduledJob& b) {
        return a.start_ms != b.start_ms ? a.start_ms < b.start_ms : a.job.channel < b.job.channel;
    });
}

long long sum_of_finishes(const Schedule& schedule) {
    return std::accumulate(schedule.begin(), schedule.end(), 0LL,
                           [](long long s, const ScheduledJob& j) { return s + j.finish_ms(); });
}

bool shorter(const Schedule& a, const Schedule& b) {
    const int ma = makespan_ms(a), mb = makespan_ms(b);
    return ma != mb ? ma < mb : sum_of_finishes(a) < sum_of_finishes(b);
}

Schedule shortest_list_schedule(std::span<const ServoJob> jobs, int budget_ma) {
    std::vector<ServoJob> order(jobs.begin(), jobs.end());
    const auto by_channel = [](const ServoJob& a, const ServoJob& b) {
        return a.channel < b.channel;
    };
    std::sort(order.begin(), order.end(), by_channel);
    Schedule best = list_schedule(order, budget_ma);
    while (std::next_permutation(order.begin(), order.end(), by_channel)) {
        Schedule candidate = list_schedule(order, budget_ma);
        if (shorter(candidate, best)) best = std::move(candidate);
    }
    return best;
}

Schedule one_after_another(std::span<const ServoJob> jobs) {
    Schedule schedule;
    int t_ms = 0;
    for (const ServoJob& j : jobs) {
        schedule.push_back({j, t_ms});
        t_ms += j.duration_ms;
    }
    return schedule;
}

Schedule all_at_once(std::span<const ServoJob> jobs) {
    Schedule schedule;
    for (const ServoJob& j : jobs) schedule.push_back({j, 0});
    return schedule;
}

}  // namespace

Schedule list_schedule(std::span<const ServoJob> order, int budget_ma) {
    Schedule placed;
    for (const ServoJob& job : order) {
        placed.push_back({job, earliest_start(placed, job, budget_ma)});
    }
    sort_by_start(placed);
    return placed;
}

Result<Schedule> schedule_jobs(std::span<const ServoJob> jobs, int budget_ma, Strategy strategy) {
    if (strategy == Strategy::unbounded) return all_at_once(jobs);
    for (const ServoJob& j : jobs) {
        if (j.current_ma > budget_ma) {
            return make_error("over_budget", "channel " + std::to_string(j.channel) + " draws " +
                                                 std::to_string(j.current_ma) +
                                                 " mA moving, more than the " +
                                                 std::to_string(budget_ma) + " mA budget");
        }
    }
    if (strategy == Strategy::one_at_a_time) return one_after_another(jobs);
    return shortest_list_schedule(jobs, budget_ma);
}

int makespan_ms(const Schedule& schedule) {
    int end_ms = 0;
    for (const ScheduledJob& j : schedule) end_ms = std::max(end_ms, j.finish_ms());
    return end_ms;
}

}  // namespace armd::motion
