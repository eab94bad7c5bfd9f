#pragma once
// One job from start to end: the loop of the paper's programs (look, pick, check, place, come
// back, record) with the job's state machine around it (job.hpp). Pauses and stops take effect at
// safe points (the arm at the measure pose, nothing held); an abort at the next wakeup. The object
// in the jaws is kept in the store's carry record from the pick to the end of its release, and its
// placed row is written at the release point before the jaws open, so a job cut off anywhere
// leaves a record the next job finishes (docs/sorting.md, "An object in the jaws").
#include <boost/asio/awaitable.hpp>
#include <functional>
#include <optional>

#include "common/result.hpp"
#include "sorting/carried_fate.hpp"
#include "sorting/destinations.hpp"
#include "sorting/job.hpp"
#include "sorting/sort_cycle.hpp"
#include "store/store.hpp"

namespace armd::sorting {

// An object an earlier job left in the jaws, found when a job starts, and what this job does with it.
struct CarriedObjectEvent {
    std::int64_t job_id = 0;       // the job that found it
    std::int64_t from_job_id = 0;  // the job that picked it
    store::CarryPhase phase = store::CarryPhase::picked;
    CarriedFate fate = CarriedFate::forget;
    std::optional<std::int64_t> object_id;  // its placed row, once one was written
    double height_m = 0.0;                  // as measured before the pick
};

// A placed object's whole cycle, from its first reading to the arm back at the measure pose, by
// the board's clock: the cycle_time_s its row ends with. Its placed row was published before.
struct CycleTimeEvent {
    std::int64_t job_id = 0;
    std::int64_t object_id = 0;
    double cycle_time_s = 0;
};

struct JobEvents {
    std::function<void(const JobSnapshot&)> transition;
    std::function<void(const store::SortedObject&)> object;
    std::function<void(const CarriedObjectEvent&)> carried;
    std::function<void(const CycleTimeEvent&)> cycle;
};

class JobRunner {
public:
    // The job already exists in the store (snapshot.id); run() ends it there.
    JobRunner(SortContext context, store::Store& store, JobSnapshot snapshot, JobEvents events);

    boost::asio::awaitable<void> run();

    // Error code "invalid_transition" when the state does not allow it.
    Status pause() { return control(JobControl::pause); }
    Status resume() { return control(JobControl::resume); }
    Status stop() { return control(JobControl::stop); }
    void abort(Error why);

    const JobSnapshot& snapshot() const { return snapshot_; }

private:
    Status control(JobControl control);
    // The loop; its Status is how the job ended when it did not end by itself.
    boost::asio::awaitable<Status> sort_objects();
    // One object from its reading to its row; false when the object is still on the area.
    boost::asio::awaitable<Result<bool>> sort_one(const ObjectReading& object, std::uint32_t started_ms);
    // From the carry to its end at the destination; the placed row's id.
    boost::asio::awaitable<Result<std::int64_t>> place(const Destination& destination, store::SortedObject row);
    boost::asio::awaitable<Status> safe_point();
    // An object's row as this job records it; cycle time up to now.
    store::SortedObject row_of(const ObjectReading& object, const std::string& destination, store::Outcome outcome,
                               std::uint32_t started_ms) const;
    // The row written, its id, and the published event.
    Result<std::int64_t> record(const ObjectReading& object, const std::string& destination, store::Outcome outcome,
                                std::uint32_t started_ms);
    void published(store::SortedObject row, std::int64_t id);
    // Before the first look: what an earlier job left in the jaws (job_recovery.cpp).
    boost::asio::awaitable<Status> finish_carried();
    boost::asio::awaitable<Status> place_carried(const store::CarriedObject& carried);
    boost::asio::awaitable<Status> release_carried(const store::CarriedObject& carried);
    boost::asio::awaitable<Status> put_back_carried(const store::CarriedObject& carried);
    Status record_lost(const store::CarriedObject& carried);
    store::SortedObject carried_row(const store::CarriedObject& carried, std::string destination,
                                    store::Outcome outcome) const;
    double seconds_since(std::uint32_t started_ms) const;
    void set_state(JobState state);
    void set_phase(JobPhase phase);
    void finish(JobState state, std::string message);
    bool done_counting() const;

    SortContext ctx_;
    store::Store& store_;
    JobSnapshot snapshot_;
    JobEvents events_;
    SortCycle cycle_;
    Destinations destinations_;
    int failed_grasps_ = 0;
    std::optional<std::string> completed_;  // set when the job reached its end by itself
};

}  // namespace armd::sorting
