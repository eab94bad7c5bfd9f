#pragma once
// When each servo of a joint-space move starts, under the supply's current budget. A servo draws
// its moving current from the start of its ramp to its end, and the firmware refuses a group if
// the currents of all channels moving after it would exceed the budget, so the sum over every
// instant must stay within it.
#include <span>
#include <vector>

#include "common/result.hpp"

namespace armd::motion {

// One servo's move at its full speed cap.
struct ServoJob {
    int channel = 0;
    int duration_ms = 0;
    int current_ma = 0;
};

struct ScheduledJob {
    ServoJob job;
    int start_ms = 0;

    int finish_ms() const { return start_ms + job.duration_ms; }
};

// Ordered by start, then channel: the order the steps are issued in.
using Schedule = std::vector<ScheduledJob>;

enum class Strategy {
    power_aware,     // as many servos at once as the budget allows, the soonest-finishing order
    one_at_a_time,   // the paper's: each servo alone, one after the other
    unbounded,       // every servo at once, ignoring the budget: the speed-only lower bound
};

// The list schedule of the jobs taken in this order: each starts at the earliest instant from
// which it fits under the budget, beside the jobs placed before it, until it finishes. Every
// job's own current must be within the budget.
Schedule list_schedule(std::span<const ServoJob> order, int budget_ma);

// The shortest list schedule over every order (ties: the smallest sum of finish times). List
// schedules over all orders are exactly the active schedules, which include a shortest one, so
// this is the minimal makespan of any schedule that moves each servo at full speed in one piece.
// Exhaustive: meant for the arm's six channels at most (720 orders).
// Error code "over_budget": some servo alone draws more than the budget.
Result<Schedule> schedule_jobs(std::span<const ServoJob> jobs, int budget_ma, Strategy strategy);

int makespan_ms(const Schedule& schedule);

}  // namespace armd::motion
