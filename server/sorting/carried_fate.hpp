#pragma once
// What became of the object a job had in its jaws when it was cut off (killed armd, lost link,
// board reset), judged from the carry record and the board as it is now, before anything moves.
// The board keeps its servos powered across a reconnect (armd holds DTR up), so closed jaws
// still hold the object; a board that reset went limp and dropped it where the arm stood.
#include "device/device_state.hpp"
#include "store/carried.hpp"

namespace armd::sorting {

enum class CarriedFate {
    forget,        // nothing left to do: never grasped, or let go at its release point (row written)
    lost,          // it fell, or was let go, on the way: record it dropped, destination unknown
    put_back,      // held, never known to have come away: set it down on the sorting area again
    place,         // held on its way: place it as this job places its class, and record it then
    release_here,  // held at its release point, its row written: open the jaws there
    moved,         // held with its row written, but away from its release point: an operator must act
};

std::string_view to_string(CarriedFate fate);

// open_width_m: the gripper's open calibration; jaws within 1 mm of it hold nothing.
CarriedFate carried_fate(const store::CarriedObject& carried, const device::DeviceState& board, double open_width_m);

}  // namespace armd::sorting
