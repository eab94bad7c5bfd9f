#include "sorting/sensor_reading.hpp"

#include <cmath>

namespace armd::sorting {
namespace {

std::string mm(double m) { return std::to_string(static_cast<int>(std::lround(m * 1000))) + " mm"; }

}  // namespace

boost::asio::awaitable<Result<Reading>> take_reading(device::Device& device, CancelToken& token,
                                                     const sensor::SensorModel& sensor,
                                                     const MeasurementSettings& settings) {
    const auto count = static_cast<std::size_t>(settings.settle_samples + settings.samples);
    // Generous: the sensor updates every ~38 ms, slower only when the link is failing.
    const auto timeout = std::chrono::milliseconds(2000 + 200 * static_cast<long>(count));
    Reading last;
    for (int attempt = 0; attempt < settings.attempts; ++attempt) {
        auto samples = co_await device.wait_ir_samples(count, timeout);
        if (token.cancelled()) co_return *token.cancelled();
        if (!samples) co_return samples.error();
        const auto kept = std::span(*samples).subspan(static_cast<std::size_t>(settings.settle_samples));
        last = summarize(kept, sensor, settings);
        if (trustworthy(last, settings)) co_return last;
    }
    co_return make_error("sensor_noisy", "the IR sensor is too noisy to trust: spread " + mm(last.spread_m) +
                                             " (limit " + mm(settings.max_spread_m) + "), confidence " +
                                             std::to_string(last.confidence).substr(0, 4) + " after " +
                                             std::to_string(settings.attempts) + " readings");
}

}  // namespace armd::sorting
