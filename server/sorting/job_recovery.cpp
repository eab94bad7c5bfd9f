// The start of every job: an object an earlier job left in the jaws is dealt with before anything
// else moves, so that it ends where its record says, and its record says where it ended. What the
// job found, and what it does with it, is published before anything moves.
#include "common/log.hpp"
#include "sorting/carried_fate.hpp"
#include "sorting/job_runner.hpp"
#include "sorting/plan_runner.hpp"

namespace armd::sorting {
namespace {

using boost::asio::awaitable;

bool is_slot(const std::string& destination) { return destination.find('#') != std::string::npos; }

}  // namespace

awaitable<Status> JobRunner::finish_carried() {
    auto carried = store_.carried_object();
    if (!carried) co_return carried.error();
    if (!*carried) co_return Ok{};
    if (auto fault = device_fault(ctx_.device.state())) co_return *fault;
    const auto fate = carried_fate(**carried, ctx_.device.state(), ctx_.model.arm.gripper.calibration.open_width_m);
    log::info("job.carried_object", {{"job", snapshot_.id},
                                     {"from_job", (*carried)->measured.job_id},
                                     {"phase", to_string((*carried)->phase)},
                                     {"fate", to_string(fate)}});
    events_.carried({snapshot_.id, (*carried)->measured.job_id, (*carried)->phase, fate, (*carried)->placed_id,
                     (*carried)->measured.height_m});
    switch (fate) {
        case CarriedFate::forget: co_return store_.end_carry();
        case CarriedFate::lost: co_return record_lost(**carried);
        case CarriedFate::place: co_return co_await place_carried(**carried);
        case CarriedFate::release_here: co_return co_await release_carried(**carried);
        case CarriedFate::put_back: co_return co_await put_back_carried(**carried);
        case CarriedFate::moved:
            co_return make_error("carried_object_moved",
                                 "the jaws hold an object recorded as placed (row " +
                                     std::to_string((*carried)->placed_id.value_or(0)) +
                                     ") whose arm has left the release point: jog it back, or take the object "
                                     "to where that row says by hand, then open the gripper and start again");
    }
    co_return Ok{};
}

// Back where it was picked from, to be measured again: never known to have come away.
awaitable<Status> JobRunner::put_back_carried(const store::CarriedObject& carried) {
    if (auto synced = cycle_.sync_with_device(); !synced) co_return synced;
    set_phase(JobPhase::placing);
    const Destination area = cycle_.sorting_area();
    if (auto down = co_await cycle_.lower(area, carried.measured.height_m); !down) co_return down;
    if (auto open = co_await cycle_.let_go(area, carried.measured.height_m); !open) co_return open;
    co_return store_.end_carry();
}

// The carried object's row as this job records it.
store::SortedObject JobRunner::carried_row(const store::CarriedObject& carried, std::string destination,
                                           store::Outcome outcome) const {
    store::SortedObject row = carried.measured;
    row.job_id = snapshot_.id;
    row.mode = to_int(snapshot_.params.mode);
    row.time = store::timestamp_now();
    row.destination = std::move(destination);
    row.outcome = outcome;
    row.cycle_time_s = 0;
    return row;
}

// Where this job puts an object of its class, recorded under this job, which is the one placing it.
awaitable<Status> JobRunner::place_carried(const store::CarriedObject& carried) {
    if (auto synced = cycle_.sync_with_device(); !synced) co_return synced;
    auto destination = destinations_.next(carried.measured.height_class);
    if (!destination) co_return destination.error();
    set_phase(JobPhase::placing);
    auto id = co_await place(*destination, carried_row(carried, destination->name, store::Outcome::placed));
    if (!id) co_return id.error();
    co_return Ok{};
}

awaitable<Status> JobRunner::release_carried(const store::CarriedObject& carried) {
    if (auto synced = cycle_.sync_with_device(); !synced) co_return synced;
    set_phase(JobPhase::placing);
    if (auto released = co_await cycle_.release_here(is_slot(carried.placed_destination)); !released) co_return released;
    co_return store_.end_carry();
}

Status JobRunner::record_lost(const store::CarriedObject& carried) {
    const auto row = carried_row(carried, "unknown", store::Outcome::dropped);
    auto id = store_.end_carry_with(row);
    if (!id) return id.error();
    published(row, *id);
    return Ok{};
}

}  // namespace armd::sorting
