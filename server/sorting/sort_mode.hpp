#pragma once
// The paper's three autonomous programs, named for the procedures; their numbers and destinations
// are the store's table (store/sort_modes.hpp).
#include <optional>
#include <string_view>

#include "store/records.hpp"
#include "store/sort_modes.hpp"

namespace armd::sorting {

enum class SortMode {
    bucket = 1,      // No. 1: every object into the one bucket
    by_bucket = 2,   // No. 2: short into the left bucket, tall into the right
    by_area = 3,     // No. 3: each object at the next free slot of its class's placement area
};

std::optional<SortMode> sort_mode_from_int(int mode);
inline int to_int(SortMode mode) { return static_cast<int>(mode); }
const store::SortModeInfo& info(SortMode mode);

}  // namespace armd::sorting
