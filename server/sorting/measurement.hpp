#pragma once
// One reading of the IR sensor from a still arm: several samples reduced to one robust value.
// Pure: the samples come in, the reading goes out.
#include <cstdint>
#include <span>
#include <vector>

#include "device/ir_ring.hpp"
#include "sensor/sensor_config.hpp"
#include "sorting/sort_settings.hpp"

namespace armd::sorting {

struct Reading {
    std::vector<int> raw;             // every sample, in order, outliers included
    std::uint32_t first_ms = 0;       // board time of the first and last sample
    std::uint32_t last_ms = 0;
    double volts = 0.0;               // median of the samples kept
    sensor::DistanceReading distance{};  // the median voltage on the sensor's far branch
    double spread_m = 0.0;            // robust spread (1.4826 x MAD) of the kept samples' distances
    int kept = 0;                     // samples left after outlier rejection
    double confidence = 0.0;          // 0..1: share kept, lowered as the spread nears the limit

    // The reading cannot be taken at its far-branch value: the surface may be on the near branch.
    bool ambiguous() const {
        return distance.range == sensor::Range::near_ambiguous || distance.range == sensor::Range::above_peak;
    }
};

// Median of the raw values, samples further than outlier_mad_k scaled MADs from it dropped (the
// MAD floored at one ADC step, since quiet samples often share one value), the rest's median
// voltage through the sensor's curve.
Reading summarize(std::span<const device::IrSample> samples, const sensor::SensorModel& sensor,
                  const MeasurementSettings& settings);

bool trustworthy(const Reading& reading, const MeasurementSettings& settings);

}  // namespace armd::sorting
