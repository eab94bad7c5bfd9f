#include "soak_operator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <thread>

namespace bench {

using nlohmann::json;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

namespace {

// A job sorts this long between jog windows: long enough for a dozen objects at time factor 1,
// short enough for ten or so windows in ten minutes.
constexpr auto kJobPhase = 40s;
// Each jog of a window: 3 s at 10 deg/s of wall time is 30 degrees, well inside the base's
// +-90, so the ramp never reaches the limit and a stop by the dead-man shows as short travel.
constexpr auto kJogTime = 3s;
constexpr double kJogDegPerWallS = 10;
constexpr auto kKeepalivePeriod = 100ms;
// What a job needs to reach a state: a stop or pause waits for the object in hand.
constexpr auto kJobStateDeadline = 60s;
constexpr auto kJobPoll = 200ms;
// Polled during a job with the lease id, which also renews the lease (10 s without activity).
constexpr auto kLeasePoll = 1s;

class Operator {
public:
    Operator(HttpClient& http, double time_factor) : http_(http), time_factor_(time_factor) {}

    void run(std::chrono::seconds duration);
    OperatorResult result;

private:
    void fault(std::string what) { result.faults.push_back(std::move(what)); }
    bool take_lease();
    std::int64_t start_job();
    std::string job_status(std::int64_t id);
    bool wait_for_status(std::int64_t id, const std::string& wanted);
    bool sort_for(std::int64_t id, Clock::duration length);
    void probe(std::int64_t id);
    void probe_jog(const char* when);
    bool control(std::int64_t id, const std::string& action);
    void jog_window(int direction);
    void jog(int direction);
    std::optional<double> base_angle();
    bool keep_alive_for(Clock::duration length);

    HttpClient& http_;
    double time_factor_;
};

std::string job_target(std::int64_t id) { return "/api/jobs/" + std::to_string(id); }

bool is_final(const std::string& status) {
    return status == "completed" || status == "stopped" || status == "aborted" || status == "error" ||
           status == "interrupted";
}

std::string describe(const HttpReply& r) {
    if (r.status == 0) return "no answer";
    return std::to_string(r.status) + (r.error_code().empty() ? "" : " " + r.error_code());
}

bool Operator::take_lease() {
    const auto r = http_.post("/api/lease", json{{"holder", "armd_soak operator"}});
    if (r.status != 200) {
        fault("POST /api/lease: " + describe(r));
        return false;
    }
    http_.set_lease(r.body.at("lease_id").get<std::string>());
    return true;
}

std::int64_t Operator::start_job() {
    const auto r = http_.post("/api/jobs", json{{"mode", 2}});
    if (r.status != 201) {
        fault("POST /api/jobs: " + describe(r));
        return 0;
    }
    ++result.jobs;
    return r.body.at("id").get<std::int64_t>();
}

std::string Operator::job_status(std::int64_t id) {
    const auto r = http_.get(job_target(id));
    if (r.status != 200) return "unknown (" + describe(r) + ")";
    return r.body.value("status", std::string("unknown"));
}

bool Operator::wait_for_status(std::int64_t id, const std::string& wanted) {
    const auto deadline = Clock::now() + kJobStateDeadline;
    std::string status;
    while (Clock::now() < deadline) {
        status = job_status(id);
        if (status == wanted) return true;
        if (is_final(status)) break;
        std::this_thread::sleep_for(kJobPoll);
    }
    fault("job " + std::to_string(id) + " did not become " + wanted + ": " + status);
    return false;
}

bool Operator::control(std::int64_t id, const std::string& action) {
    const auto r = http_.post(job_target(id) + "/" + action);
    if (r.status == 200) return true;
    fault("POST " + job_target(id) + "/" + action + ": " + describe(r));
    return false;
}

// A job that ends by itself (error, interrupted) is a failure of the soak: nothing here ends one.
bool Operator::sort_for(std::int64_t id, Clock::duration length) {
    const auto start = Clock::now();
    bool probed = false;
    while (Clock::now() - start < length) {
        std::this_thread::sleep_for(std::min<Clock::duration>(kLeasePoll, length - (Clock::now() - start)));
        const std::string status = job_status(id);
        if (is_final(status)) {
            fault("job " + std::to_string(id) + " ended by itself: " + status);
            return false;
        }
        if (!probed && Clock::now() - start >= length / 2) {
            probe(id);
            probed = true;
        }
    }
    return true;
}

void Operator::probe_jog(const char* when) {
    ++result.probes;
    const auto r = http_.post("/api/jog/continuous", json{{"joint", "base"}, {"direction", 1}});
    if (r.status == 409 && r.error_code() == "job_running") {
        ++result.probes_refused;
        return;
    }
    fault(std::string("jog ") + when + " answered " + describe(r));
    if (r.status == 200) http_.post("/api/jog/stop");
}

void Operator::probe(std::int64_t id) {
    probe_jog("while the job runs");
    if (!control(id, "pause") || !wait_for_status(id, "paused")) return;
    probe_jog("while the job is paused");
    control(id, "resume");
}

std::optional<double> Operator::base_angle() {
    const auto r = http_.get("/api/status");
    if (r.status != 200) return std::nullopt;
    return r.body.at("joints").at(0).at("angle_deg").get<double>();
}

// One keepalive per period on a fixed schedule; the first one refused ends the jog, since the
// server has then stopped it (no_jog) and every later one would be refused for the same reason.
bool Operator::keep_alive_for(Clock::duration length) {
    const auto end = Clock::now() + length;
    for (auto next = Clock::now() + kKeepalivePeriod; next < end; next += kKeepalivePeriod) {
        std::this_thread::sleep_until(next);
        const auto r = http_.post("/api/jog/keepalive");
        ++result.keepalives_sent;
        if (r.status == 200 && r.body.value("active", false)) {
            result.keepalive_ms.push_back(r.ms);
            continue;
        }
        ++result.keepalives_missed;
        fault("keepalive answered " + describe(r));
        return false;
    }
    return true;
}

void Operator::jog(int direction) {
    const auto before = base_angle();
    // speed_deg_s is in board time, which runs time_factor times faster than the wall's.
    const json request{{"joint", "base"}, {"direction", direction}, {"speed_deg_s", kJogDegPerWallS / time_factor_}};
    const auto started = http_.post("/api/jog/continuous", request);
    if (started.status != 200) {
        fault("POST /api/jog/continuous: " + describe(started));
        return;
    }
    ++result.jogs;
    const bool kept = keep_alive_for(kJogTime);
    const auto stopped = http_.post("/api/jog/stop");
    if (stopped.status != 200 || !before) {
        fault("POST /api/jog/stop: " + describe(stopped));
        return;
    }
    const double travel = std::abs(stopped.body.at("joints").at(0).at("angle_deg").get<double>() - *before);
    const double expected = kJogDegPerWallS * std::chrono::duration<double>(kJogTime).count();
    if (!kept || travel < expected / 2) {
        ++result.jogs_cut_short;
        fault("jog travelled " + std::to_string(travel) + " deg of " + std::to_string(expected));
    }
}

// Back and forth, so the base ends about where it started.
void Operator::jog_window(int direction) {
    jog(direction);
    jog(-direction);
}

void Operator::run(std::chrono::seconds duration) {
    const auto end = Clock::now() + duration;
    if (!take_lease()) return;
    // Room for the stop and a window after a job; less than that left, the last job just sorts.
    const auto window = 2 * kJogTime + 5s;
    for (int direction = 1; Clock::now() < end; direction = -direction) {
        const std::int64_t id = start_job();
        if (id == 0) return;
        const auto left = end - Clock::now();
        const bool running = sort_for(id, left < kJobPhase + window ? left : Clock::duration(kJobPhase));
        // A job that ended by itself is already a fault; the soak goes on with the next one.
        if (running && (!control(id, "stop") || !wait_for_status(id, "stopped"))) return;
        if (end - Clock::now() < window) return;
        jog_window(direction);
    }
}

}  // namespace

OperatorResult run_operator(HttpClient& http, std::chrono::seconds duration, double time_factor) {
    Operator op(http, time_factor);
    op.run(duration);
    return std::move(op.result);
}

}  // namespace bench
