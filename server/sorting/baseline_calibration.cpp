#include "sorting/baseline_calibration.hpp"

#include "sorting/sensor_reading.hpp"

namespace armd::sorting {

boost::asio::awaitable<Result<double>> measure_baseline(SortContext context) {
    SortCycle cycle(context);
    if (auto at = co_await cycle.go_to_measure_pose(); !at) co_return at.error();
    const auto& settings = context.config.settings;
    auto reading = co_await take_reading(context.device, context.claim.token, context.sensor, settings.measurement);
    if (!reading) co_return reading.error();
    if (reading->distance.range != sensor::Range::in_range)
        co_return make_error("baseline_out_of_range",
                             "the empty area must read on the sensor's far branch, within its table; is the area "
                             "clear and the measure pose over it?");
    const double baseline = reading->distance.distance_m;
    if (settings.thresholds.tall_below_m >= baseline - settings.thresholds.empty_margin_m)
        co_return make_error("baseline_too_close", "a baseline of " + std::to_string(baseline * 1000).substr(0, 5) +
                                                       " mm leaves no room for short objects under the tall threshold");
    co_return baseline;
}

boost::asio::awaitable<Result<ObjectReading>> measure_gauge(SortContext context) {
    SortCycle cycle(context);
    if (auto at = co_await cycle.go_to_measure_pose(); !at) co_return at.error();
    auto look = co_await cycle.look();
    if (!look) co_return look.error();
    if (!look->object)
        co_return make_error("gauge_not_seen", "the area reads empty: place the gauge block under the sensor, on the "
                                               "middle of the sorting area");
    if (!look->object->flagged.empty()) co_return make_error("gauge_untrusted", look->object->flagged);
    co_return *look->object;
}

}  // namespace armd::sorting
