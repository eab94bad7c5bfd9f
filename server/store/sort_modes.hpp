#pragma once
// The sort modes, in one table: each one's number (as stored in jobs and objects), name, and where
// it sends an object of each height class. The store validates numbers against it, the sorting
// service finds destinations through it, and GET /api/modes hands it to the page. Adding a mode
// is one entry here and its procedure in sorting/ (plus a migration: the tables CHECK the number).
#include <array>
#include <string>
#include <string_view>

#include "store/records.hpp"

namespace armd::store {

enum class Placement {
    drop,  // released over the destination's taught pose (a bucket)
    slot,  // set down at the next free slot of a placement area taught at its slot 0
};

struct SortModeInfo {
    int number;
    std::string_view name;
    std::string_view summary;
    // Taught pose names (docs/sorting.md); an object of unknown class is flagged and left in place.
    std::string_view short_destination;
    std::string_view tall_destination;
    Placement placement;
};

inline constexpr std::array<SortModeInfo, 3> kSortModes{{
    {1, "bucket", "every object into the one bucket", "bucket", "bucket", Placement::drop},
    {2, "by_bucket", "short objects into the left bucket, tall into the right", "bucket_left", "bucket_right",
     Placement::drop},
    {3, "by_area", "each object at the next free slot of its class's placement area", "area_short", "area_tall",
     Placement::slot},
}};

// nullptr for a number that is no mode.
const SortModeInfo* find_sort_mode(int number);
// "1, 2 or 3": for error messages.
std::string sort_mode_numbers();
std::string_view destination_for(const SortModeInfo& mode, HeightClass height_class);
std::string_view to_string(Placement placement);

}  // namespace armd::store
