#pragma once
// The "sorting" section of the config: the classification thresholds (ERRATA: the empty area
// reads about 138 mm, a surface closer than 100 mm is tall), how a reading is taken and trusted,
// and the clearances of pick and place.
#include <nlohmann/json_fwd.hpp>

#include "common/result.hpp"

namespace armd::sorting {

struct Thresholds {
    double baseline_m = 0.138;      // sensor to the empty sorting area, from the measure pose
    double tall_below_m = 0.100;    // a surface closer than this is a tall object
    double empty_margin_m = 0.008;  // readings within this of the baseline count as empty
};

struct MeasurementSettings {
    int samples = 9;             // per reading, after the settling ones
    int settle_samples = 1;      // dropped first: the sensor's output lags one update period
    double outlier_mad_k = 3.5;  // samples further than k scaled MADs from the median are rejected
    double min_confidence = 0.6;
    double max_spread_m = 0.004;  // the robust spread above which a reading is too noisy to trust
    int attempts = 3;             // readings tried before a noisy sensor stops the job
    double raise_m = 0.030;       // the second, higher reading of an ambiguous one (the wrist
                                  // limits a vertical rise over the area to about 35 mm)
    double consistency_v = 0.10;  // the higher reading must predict the lower one's voltage this well
    int stuck_window = 16;        // samples during motion that must not all be equal
};

struct Clearances {
    double approach_m = 0.030;          // above an object's top where the descent starts
    double place_m = 0.030;             // above a slot's release point
    double release_lift_m = 0.003;      // a placed object's bottom above the surface when let go
    double grasp_fraction = 0.5;        // grip point at this fraction of the object's height
    double min_grasp_height_m = 0.008;  // never lower: the jaws would touch the surface
    double grip_width_m = 0.005;        // closing to this squeezes any object the gripper can hold
};

struct SortingSettings {
    Thresholds thresholds;
    MeasurementSettings measurement;
    Clearances clearances;
    int grasp_attempts = 2;  // picks of one object before a missing grasp stops the job
};

// Absent fields keep their defaults; unknown ones and values out of range are refused with
// error "invalid_config" naming the field ("sorting.thresholds.tall_below_mm").
Result<SortingSettings> parse_sorting_settings(const nlohmann::json& section);
nlohmann::ordered_json sorting_settings_to_json(const SortingSettings& settings);

}  // namespace armd::sorting
