#pragma once
// The operator of the soak: sorting jobs, and continuous jogs with keepalives in between.
//
// armd refuses manual motion whenever a job exists, paused included (ManualMotion::may_move
// asks SortingService::busy(), which is true from start until the job's final state), and a
// paused job would resume from the pose its sort cycle remembers, not from where a jog left the
// arm. So the operator cannot jog *inside* a job; what one operator and a sort job can do
// together is take turns: the job sorts, is stopped (finishing the object in hand), the
// operator jogs the base back and forth, and a new job starts from wherever the arm stands
// (a job's first move goes to the start pose from anywhere). Halfway through every job the
// operator also tries to jog, once while it runs and once after pausing it, and expects the
// server's 409 job_running both times.
#include <chrono>
#include <string>
#include <vector>

#include "http_client.hpp"

namespace bench {

struct OperatorResult {
    int jobs = 0;
    int jogs = 0;
    int jogs_cut_short = 0;         // the base travelled less than half of what speed x time gives
    long keepalives_sent = 0;
    long keepalives_missed = 0;     // answered other than 200 {"active":true}, or not answered
    std::vector<double> keepalive_ms;
    int probes = 0;                 // jog attempts during a job
    int probes_refused = 0;         // ... answered 409 job_running
    std::vector<std::string> faults;  // anything that went other than planned, in order
};

// Runs jobs and jog windows in turn for `duration`, then leaves the last job stopped.
OperatorResult run_operator(HttpClient& http, std::chrono::seconds duration, double time_factor);

}  // namespace bench
