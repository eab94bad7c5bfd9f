#pragma once
// The "sensor" section of the arm config (config/al5d.json): the GP2Y0A21's calibration table
// and the ADC. A missing section means the datasheet's typical curve.
#include <nlohmann/json_fwd.hpp>

#include "common/result.hpp"
#include "sensor/adc.hpp"
#include "sensor/ir_curve.hpp"

namespace armd::sensor {

struct SensorModel {
    IrCurve curve = IrCurve::gp2y0a21();
    Adc adc;
    double update_period_s = 0.0381;  // the GP2Y0A21's measurement cycle (38.3 ms +- 9.6 ms)

    // The distance a raw ADC value stands for, on the far branch.
    DistanceReading distance_from_raw(std::uint16_t raw) const { return curve.distance_at(adc.to_volts(raw)); }
};

// Reads the section itself (the object under "sensor"), naming the field it refuses.
Result<SensorModel> parse_sensor_model(const nlohmann::json& section);
// The whole config document: the "sensor" section if present, else the defaults.
Result<SensorModel> sensor_model_from_config(const nlohmann::json& config);

}  // namespace armd::sensor
