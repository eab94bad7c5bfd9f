#pragma once
// The carried_object table: the one object in the gripper, kept from the start of its pick to the
// end of its release, so that an armd killed in between knows, once restarted, what its jaws may
// hold and whether that object's row is written. Each change to it that goes with a row of the
// objects table is in the row's transaction.
#include <array>
#include <cstdint>
#include <optional>

#include "common/result.hpp"
#include "store/database.hpp"
#include "store/records.hpp"

namespace armd::store {

enum class CarryPhase { picked, carrying, releasing };

std::string_view to_string(CarryPhase phase);

struct CarriedObject {
    CarryPhase phase = CarryPhase::picked;
    // As measured: job, mode, time, samples, distance, height, class, confidence. The destination,
    // outcome and cycle time are those of whatever row it becomes.
    SortedObject measured;
    std::optional<std::int64_t> placed_id;  // set once releasing
    std::string placed_destination;         // that row's destination
    std::array<double, 5> release_joints_rad{};    // the joints at the release point, once releasing
};

// Starts a carry (phase picked), replacing one left by an earlier run. The class must be known.
Status begin_carry(Database& db, const SortedObject& measured);
// The object came away from the sorting area.
Status mark_carrying(Database& db);
// One transaction: the placed row and the phase releasing. Returns the row's id.
Result<std::int64_t> record_release(Database& db, const SortedObject& placed,
                                    const std::array<double, 5>& release_joints_rad);
// One transaction: the row the carry ends in (placed after a recovery, dropped) and the carry's end.
Result<std::int64_t> end_carry_with(Database& db, const SortedObject& row);
Status end_carry(Database& db);
Result<std::optional<CarriedObject>> carried_object(Database& db);

}  // namespace armd::store
