#pragma once
// How a SortedObject maps onto a row of the objects table.
#include <string>
#include <string_view>
#include <vector>

#include "store/database.hpp"
#include "store/records.hpp"

namespace armd::store {

// The columns read_object expects, in its order.
inline constexpr std::string_view object_columns =
    "id, job_id, time_us, mode, raw_samples, distance_mm, height_mm, class, confidence, "
    "destination, cycle_time_s, outcome";

SortedObject read_object(const Statement& row);

std::string samples_to_json(const std::vector<int>& samples);

}  // namespace armd::store
