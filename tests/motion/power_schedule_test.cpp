// The power-aware schedule against an exhaustive search and a replayed current timeline, and the
// two references the bench compares it with.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

#include "motion/power_schedule.hpp"

namespace armd::motion {
namespace {

// The draw at every instant a job starts (the draw only rises there), from the schedule alone.
int peak_draw_ma(const Schedule& s) {
    int peak = 0;
    for (const ScheduledJob& at : s) {
        int draw = 0;
        for (const ScheduledJob& j : s) {
            if (j.start_ms <= at.start_ms && at.start_ms < j.finish_ms()) draw += j.job.current_ma;
        }
        peak = std::max(peak, draw);
    }
    return peak;
}

bool fits(const std::vector<ScheduledJob>& placed, const ServoJob& job, int start, int budget) {
    std::vector<ScheduledJob> trial = placed;
    trial.push_back({job, start});
    return peak_draw_ma(trial) <= budget;
}

// Every active schedule, built in order of start time: a job starts at 0 or as an earlier-started
// one finishes. A shortest schedule can always be shifted left into one of these.
int brute_force_optimum(const std::vector<ServoJob>& jobs, int budget) {
    int best = std::numeric_limits<int>::max();
    std::vector<ScheduledJob> placed;
    std::vector<bool> used(jobs.size(), false);
    std::function<void(int)> extend = [&](int last_start) {
        if (placed.size() == jobs.size()) {
            best = std::min(best, makespan_ms(placed));
            return;
        }
        std::vector<int> starts{0};
        for (const ScheduledJob& p : placed) starts.push_back(p.finish_ms());
        std::sort(starts.begin(), starts.end());
        starts.erase(std::unique(starts.begin(), starts.end()), starts.end());
        for (std::size_t i = 0; i < jobs.size(); ++i) {
            if (used[i]) continue;
            for (int t : starts) {
                if (t < last_start || !fits(placed, jobs[i], t, budget)) continue;
                used[i] = true;
                placed.push_back({jobs[i], t});
                extend(t);
                placed.pop_back();
                used[i] = false;
            }
        }
    };
    extend(0);
    return best;
}

// The other classic list scheduler: at each instant, start every waiting job that fits, in
// priority order. Its best over all orders can never beat the optimum.
int parallel_list_makespan(std::vector<ServoJob> order, int budget) {
    std::vector<ScheduledJob> placed;
    int t = 0;
    while (!order.empty()) {
        for (auto it = order.begin(); it != order.end();) {
            if (fits(placed, *it, t, budget)) {
                placed.push_back({*it, t});
                it = order.erase(it);
            } else {
                ++it;
            }
        }
        int next = std::numeric_limits<int>::max();
        for (const ScheduledJob& p : placed) {
            if (p.finish_ms() > t) next = std::min(next, p.finish_ms());
        }
        if (!order.empty()) t = next;
    }
    return makespan_ms(placed);
}

struct Instance {
    std::vector<ServoJob> jobs;
    int budget_ma = 0;
};

Instance random_instance(std::mt19937_64& rng) {
    std::vector<int> channels{0, 1, 2, 3, 4, 5};
    std::shuffle(channels.begin(), channels.end(), rng);
    const int n = std::uniform_int_distribution<int>(1, 6)(rng);
    Instance inst;
    int largest = 0, total = 0;
    for (int i = 0; i < n; ++i) {
        const int frames = std::uniform_int_distribution<int>(1, 30)(rng);
        const int current = std::uniform_int_distribution<int>(100, 900)(rng);
        inst.jobs.push_back({channels[static_cast<std::size_t>(i)], frames * 20, current});
        largest = std::max(largest, current);
        total += current;
    }
    inst.budget_ma = std::uniform_int_distribution<int>(largest, total + 100)(rng);
    return inst;
}

TEST(PowerSchedule, IsAsShortAsTheBestPossibleScheduleAndNeverOverBudget) {
    std::mt19937_64 rng(5);
    for (int trial = 0; trial < 60; ++trial) {
        const Instance inst = random_instance(rng);
        const auto s = schedule_jobs(inst.jobs, inst.budget_ma, Strategy::power_aware);
        ASSERT_TRUE(s.ok()) << s.error().message;
        EXPECT_LE(peak_draw_ma(s.value()), inst.budget_ma);
        EXPECT_EQ(makespan_ms(s.value()), brute_force_optimum(inst.jobs, inst.budget_ma))
            << "trial " << trial;
        EXPECT_EQ(s->size(), inst.jobs.size());
    }
}

TEST(PowerSchedule, IsNoLongerThanAnyListScheduleOfEitherKind) {
    std::mt19937_64 rng(11);
    for (int trial = 0; trial < 40; ++trial) {
        Instance inst = random_instance(rng);
        const auto s = schedule_jobs(inst.jobs, inst.budget_ma, Strategy::power_aware);
        ASSERT_TRUE(s.ok());
        std::vector<int> index(inst.jobs.size());
        std::iota(index.begin(), index.end(), 0);
        do {
            std::vector<ServoJob> order;
            for (int i : index) order.push_back(inst.jobs[static_cast<std::size_t>(i)]);
            EXPECT_LE(makespan_ms(s.value()), parallel_list_makespan(order, inst.budget_ma));
            EXPECT_LE(makespan_ms(s.value()), makespan_ms(list_schedule(order, inst.budget_ma)));
        } while (std::next_permutation(index.begin(), index.end()));
    }
}

TEST(PowerSchedule, LiesBetweenTheSpeedOnlyBoundAndOneServoAtATime) {
    std::mt19937_64 rng(17);
    for (int trial = 0; trial < 100; ++trial) {
        const Instance inst = random_instance(rng);
        const auto aware = schedule_jobs(inst.jobs, inst.budget_ma, Strategy::power_aware);
        const auto serial = schedule_jobs(inst.jobs, inst.budget_ma, Strategy::one_at_a_time);
        const auto bound = schedule_jobs(inst.jobs, inst.budget_ma, Strategy::unbounded);
        ASSERT_TRUE(aware.ok() && serial.ok() && bound.ok());
        int sum = 0, longest = 0;
        for (const ServoJob& j : inst.jobs) {
            sum += j.duration_ms;
            longest = std::max(longest, j.duration_ms);
        }
        EXPECT_EQ(makespan_ms(serial.value()), sum);
        EXPECT_EQ(makespan_ms(bound.value()), longest);
        EXPECT_EQ(peak_draw_ma(serial.value()), std::max_element(inst.jobs.begin(), inst.jobs.end(),
                                                                 [](auto& a, auto& b) {
                                                                     return a.current_ma <
                                                                            b.current_ma;
                                                                 })->current_ma);
        EXPECT_LE(makespan_ms(bound.value()), makespan_ms(aware.value()));
        EXPECT_LE(makespan_ms(aware.value()), makespan_ms(serial.value()));
    }
}

TEST(PowerSchedule, KeepsThePapersSixServosOffTheAdapterLimitYetMovesFiveAtOnce) {
    // 180 + 830 + 285 + 450 + 180 + 340 = 2265 mA against 2250 mA.
    const std::vector<ServoJob> jobs{{0, 300, 180}, {1, 300, 830}, {2, 300, 285},
                                     {3, 300, 450}, {4, 300, 180}, {5, 300, 340}};
    const auto s = schedule_jobs(jobs, 2250, Strategy::power_aware);
    ASSERT_TRUE(s.ok());
    EXPECT_LE(peak_draw_ma(s.value()), 2250);
    EXPECT_EQ(makespan_ms(s.value()), 600);
    const auto starting_first = std::count_if(s->begin(), s->end(),
                                              [](const ScheduledJob& j) { return j.start_ms == 0; });
    EXPECT_EQ(starting_first, 5);
}

TEST(PowerSchedule, RefusesAServoThatAloneDrawsMoreThanTheBudget) {
    const std::vector<ServoJob> jobs{{0, 100, 180}, {1, 100, 830}};
    for (Strategy strategy : {Strategy::power_aware, Strategy::one_at_a_time}) {
        const auto s = schedule_jobs(jobs, 829, strategy);
        ASSERT_FALSE(s.ok());
        EXPECT_EQ(s.error().code, "over_budget");
    }
    EXPECT_TRUE(schedule_jobs(jobs, 829, Strategy::unbounded).ok());
}

TEST(PowerSchedule, RefusesRandomBudgetsBelowTheLargestServo) {
    std::mt19937_64 rng(23);
    for (int trial = 0; trial < 20; ++trial) {
        Instance inst = random_instance(rng);
        int largest = 0;
        for (const ServoJob& j : inst.jobs) largest = std::max(largest, j.current_ma);
        const auto s = schedule_jobs(inst.jobs, largest - 1, Strategy::power_aware);
        ASSERT_FALSE(s.ok());
        EXPECT_EQ(s.error().code, "over_budget");
    }
}

TEST(PowerSchedule, IssuesInOrderOfStart) {
    const std::vector<ServoJob> jobs{{0, 200, 900}, {1, 100, 900}, {2, 300, 900}};
    const auto s = schedule_jobs(jobs, 1800, Strategy::power_aware);
    ASSERT_TRUE(s.ok());
    EXPECT_TRUE(std::is_sorted(s->begin(), s->end(), [](const ScheduledJob& a,
                                                        const ScheduledJob& b) {
        return a.start_ms < b.start_ms;
    }));
    EXPECT_EQ(makespan_ms(s.value()), 300);
}

}  // namespace
}  // namespace armd::motion
