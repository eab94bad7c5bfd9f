#pragma once
// Holding the history against the simulator's ground truth after a kill (see reconcile() for the
// invariant), and the one world state a crash can leave that no sort job recovers from.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "history.hpp"

namespace armd::reliability {

// An object the simulator has in a bin: placed, as far as the world is concerned.
struct BinObject {
    int id = 0;  // the feeder numbers objects in the order it puts them down, and they are sorted in that order
    double height_mm = 0;
    std::string bin;
};

// The truth's objects in a bin, by id.
std::vector<BinObject> bin_objects(const nlohmann::json& truth);

struct Reconciliation {
    std::vector<int> unrecorded;          // placed objects without a row
    std::vector<std::int64_t> unmatched;  // placed rows with no placed object left to be theirs
};

// Matches the `placed` rows of one world's jobs (mode 2, by id) to the objects in its bins, in
// order: each row to the first object after the previous row's that lies in the bin the row's
// destination names (bucket_left: bin left) with the row's height within kHeightToleranceMm.
Reconciliation reconcile(const std::vector<ObjectRow>& placed_rows, const std::vector<BinObject>& placed);

// Half the smallest height gap between two objects of the scenario that go into the same bin
// (25 and 30 mm), so a row can only match its own object; measured heights are off by < 1 mm.
inline constexpr double kHeightToleranceMm = 2.5;

// True when an object lies on the sorting area away from its centre: the sensor looks at the
// centre only, so it may read an empty area, while the feeder sees an occupied one and never
// feeds again. A held object is put back at the centre by the next job.
bool world_is_stuck(const nlohmann::json& truth, const nlohmann::json& scenario);

}  // namespace armd::reliability
