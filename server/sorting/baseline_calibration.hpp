#pragma once
// Measuring the empty sorting area from the measure pose: the baseline every height is taken
// from (the paper's 13.8 cm).
#include <boost/asio/awaitable.hpp>

#include "common/result.hpp"
#include "sorting/sort_cycle.hpp"

namespace armd::sorting {

// Goes to the measure pose and takes one reading. Error codes: "baseline_out_of_range" (the
// reading is ambiguous or beyond the sensor's table: something stands there, or the pose looks
// past the table), "baseline_too_close" (the tall threshold would not lie below the baseline less
// the empty margin), and those of the motion and the reading.
boost::asio::awaitable<Result<double>> measure_baseline(SortContext context);

}  // namespace armd::sorting
