#pragma once
// Measuring the sorting area from the measure pose: empty, the baseline every height is taken
// from (the paper's 13.8 cm); with a gauge block of known height on it, the height a sort would
// record for it.
#include <boost/asio/awaitable.hpp>

#include "common/result.hpp"
#include "sorting/sort_cycle.hpp"

namespace armd::sorting {

// Goes to the measure pose and takes one reading. Error codes: "baseline_out_of_range" (the
// reading is ambiguous or beyond the sensor's table: something stands there, or the pose looks
// past the table), "baseline_too_close" (the tall threshold would not lie below the baseline less
// the empty margin), and those of the motion and the reading.
boost::asio::awaitable<Result<double>> measure_baseline(SortContext context);

// Goes to the measure pose and looks as a sort's cycle does (raised to re-measure when the
// reading may lie on the near branch). Error codes: "gauge_not_seen" (the area reads empty),
// "gauge_untrusted" (the readings do not agree: the message says how), the motion's and the
// reading's.
boost::asio::awaitable<Result<ObjectReading>> measure_gauge(SortContext context);

}  // namespace armd::sorting
