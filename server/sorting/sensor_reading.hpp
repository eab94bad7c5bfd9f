#pragma once
// Taking a reading from the device: the next samples once the arm is still, retried while they
// are too noisy to trust, and refused when the sensor stays that way.
#include <boost/asio/awaitable.hpp>

#include "common/result.hpp"
#include "device/device.hpp"
#include "sensor/sensor_config.hpp"
#include "sorting/cancel_token.hpp"
#include "sorting/measurement.hpp"

namespace armd::sorting {

// Error codes: "sensor_noisy" (no trustworthy reading in settings.attempts tries; the message
// gives the spread), "aborted", those of Device::wait_ir_samples.
boost::asio::awaitable<Result<Reading>> take_reading(device::Device& device, CancelToken& token,
                                                     const sensor::SensorModel& sensor,
                                                     const MeasurementSettings& settings);

}  // namespace armd::sorting
