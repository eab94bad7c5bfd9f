#pragma once
// The store's records. SI units inside (metres, seconds); the database and CSV carry mm and
// microseconds, and their column names say so.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace armd::store {

// Microseconds since the Unix epoch, UTC: the database's resolution, so values round-trip.
using Timestamp = std::chrono::sys_time<std::chrono::microseconds>;

inline Timestamp timestamp_now() {
    return std::chrono::time_point_cast<std::chrono::microseconds>(std::chrono::system_clock::now());
}

enum class JobStatus { running, completed, stopped, aborted, error, interrupted };
enum class HeightClass { short_object, tall_object, unknown };
enum class Outcome { placed, dropped, flagged };

// The database and API spellings: "running", "short", "tall", "unknown", "placed", ...
std::string_view to_string(JobStatus status);
std::string_view to_string(HeightClass height_class);
std::string_view to_string(Outcome outcome);
std::optional<JobStatus> parse_job_status(std::string_view text);
std::optional<HeightClass> parse_height_class(std::string_view text);
std::optional<Outcome> parse_outcome(std::string_view text);

// Placed objects count under their class (a placed object of unknown class as flagged), flagged
// and dropped ones apart: a dropped object was measured but never sorted.
struct JobCounts {
    std::int64_t short_placed = 0;
    std::int64_t tall_placed = 0;
    std::int64_t flagged = 0;
    std::int64_t dropped = 0;

    friend bool operator==(const JobCounts&, const JobCounts&) = default;

    // One more object, under the rule above (the jobs table's count columns follow it too).
    void add(Outcome outcome, HeightClass height_class);
};

struct Job {
    std::int64_t id = 0;
    int mode = 1;                  // 1, 2 or 3: the paper's autonomous programs
    std::string parameters_json;   // the job's start parameters as given, a JSON document
    Timestamp started_at;
    std::optional<Timestamp> ended_at;
    JobStatus status = JobStatus::running;
    std::string message;
    JobCounts counts;
};

struct SortedObject {
    std::int64_t id = 0;  // assigned by record_object
    std::int64_t job_id = 0;
    Timestamp time;
    int mode = 1;
    std::vector<int> raw_samples;  // the sensor's 10-bit ADC readings, in order
    double distance_m = 0;
    double height_m = 0;
    HeightClass height_class = HeightClass::unknown;
    double confidence = 0;         // 0..1
    std::string destination;       // "bucket", "bucket_left", "bucket_right", "area_short#3", ...
    double cycle_time_s = 0;
    Outcome outcome = Outcome::placed;
};

}  // namespace armd::store
