#include "sorting/sort_settings.hpp"

#include <cmath>

#include "sorting/config_fields.hpp"

namespace armd::sorting {
namespace {

using fields::integer;
using fields::number;

// Millimetre fields: read in mm, kept in metres.
Result<double> mm(const nlohmann::json& j, const std::string& path, const char* key, double fallback_m, double min_mm,
                  double max_mm) {
    auto v = number(j, path, key, fallback_m * 1000, min_mm, max_mm);
    if (!v) return v.error();
    return *v / 1000;
}

#define ARMD_TRY_SET(target, expr)        \
    do {                                  \
        auto armd_value = (expr);         \
        if (!armd_value) return armd_value.error(); \
        (target) = *armd_value;           \
    } while (false)

Result<Thresholds> parse_thresholds(const nlohmann::json& j) {
    const std::string p = "sorting.thresholds";
    if (auto keys = fields::only_keys(j, p, {"baseline_mm", "tall_below_mm", "empty_margin_mm"}); !keys)
        return keys.error();
    Thresholds t;
    ARMD_TRY_SET(t.baseline_m, mm(j, p, "baseline_mm", t.baseline_m, 100, 800));
    ARMD_TRY_SET(t.tall_below_m, mm(j, p, "tall_below_mm", t.tall_below_m, 10, 800));
    ARMD_TRY_SET(t.empty_margin_m, mm(j, p, "empty_margin_mm", t.empty_margin_m, 1, 50));
    if (t.tall_below_m >= t.baseline_m - t.empty_margin_m)
        return fields::invalid(p + ".tall_below_mm", "must be closer than the baseline less the empty margin");
    return t;
}

Result<MeasurementSettings> parse_measurement(const nlohmann::json& j) {
    const std::string p = "sorting.measurement";
    if (auto keys = fields::only_keys(j, p, {"samples", "settle_samples", "outlier_mad_k", "min_confidence",
                                             "max_spread_mm", "attempts", "raise_mm", "consistency_v", "stuck_window"});
        !keys)
        return keys.error();
    MeasurementSettings m;
    ARMD_TRY_SET(m.samples, integer(j, p, "samples", m.samples, 3, 64));
    ARMD_TRY_SET(m.settle_samples, integer(j, p, "settle_samples", m.settle_samples, 0, 16));
    ARMD_TRY_SET(m.outlier_mad_k, number(j, p, "outlier_mad_k", m.outlier_mad_k, 1, 20));
    ARMD_TRY_SET(m.min_confidence, number(j, p, "min_confidence", m.min_confidence, 0, 1));
    ARMD_TRY_SET(m.max_spread_m, mm(j, p, "max_spread_mm", m.max_spread_m, 0.1, 100));
    ARMD_TRY_SET(m.attempts, integer(j, p, "attempts", m.attempts, 1, 10));
    ARMD_TRY_SET(m.raise_m, mm(j, p, "raise_mm", m.raise_m, 10, 300));
    ARMD_TRY_SET(m.consistency_v, number(j, p, "consistency_v", m.consistency_v, 0.01, 1));
    ARMD_TRY_SET(m.stuck_window, integer(j, p, "stuck_window", m.stuck_window, 4, 200));
    return m;
}

Result<Clearances> parse_clearances(const nlohmann::json& j) {
    const std::string p = "sorting.clearances";
    if (auto keys = fields::only_keys(j, p, {"approach_mm", "place_mm", "release_lift_mm", "grasp_fraction",
                                             "min_grasp_height_mm", "grip_width_mm"});
        !keys)
        return keys.error();
    Clearances c;
    ARMD_TRY_SET(c.approach_m, mm(j, p, "approach_mm", c.approach_m, 5, 200));
    ARMD_TRY_SET(c.place_m, mm(j, p, "place_mm", c.place_m, 0, 200));
    ARMD_TRY_SET(c.release_lift_m, mm(j, p, "release_lift_mm", c.release_lift_m, 0, 50));
    ARMD_TRY_SET(c.grasp_fraction, number(j, p, "grasp_fraction", c.grasp_fraction, 0.1, 1));
    ARMD_TRY_SET(c.min_grasp_height_m, mm(j, p, "min_grasp_height_mm", c.min_grasp_height_m, 0, 100));
    ARMD_TRY_SET(c.grip_width_m, mm(j, p, "grip_width_mm", c.grip_width_m, 0, 100));
    return c;
}

#undef ARMD_TRY_SET

const nlohmann::json& sub(const nlohmann::json& j, const char* key) {
    static const nlohmann::json empty = nlohmann::json::object();
    return j.contains(key) ? j.at(key) : empty;
}

}  // namespace

Result<SortingSettings> parse_sorting_settings(const nlohmann::json& section) {
    if (auto keys = fields::only_keys(section, "sorting", {"thresholds", "measurement", "clearances", "grasp_attempts"});
        !keys)
        return keys.error();
    SortingSettings s;
    auto t = parse_thresholds(sub(section, "thresholds"));
    if (!t) return t.error();
    auto m = parse_measurement(sub(section, "measurement"));
    if (!m) return m.error();
    auto c = parse_clearances(sub(section, "clearances"));
    if (!c) return c.error();
    auto attempts = integer(section, "sorting", "grasp_attempts", s.grasp_attempts, 1, 10);
    if (!attempts) return attempts.error();
    s.thresholds = *t;
    s.measurement = *m;
    s.clearances = *c;
    s.grasp_attempts = *attempts;
    return s;
}

nlohmann::ordered_json sorting_settings_to_json(const SortingSettings& s) {
    const auto mm = [](double m) { return std::round(m * 1e5) / 100; };
    const auto& t = s.thresholds;
    const auto& m = s.measurement;
    const auto& c = s.clearances;
    return {{"thresholds",
             {{"baseline_mm", mm(t.baseline_m)}, {"tall_below_mm", mm(t.tall_below_m)},
              {"empty_margin_mm", mm(t.empty_margin_m)}}},
            {"measurement",
             {{"samples", m.samples}, {"settle_samples", m.settle_samples}, {"outlier_mad_k", m.outlier_mad_k},
              {"min_confidence", m.min_confidence}, {"max_spread_mm", mm(m.max_spread_m)}, {"attempts", m.attempts},
              {"raise_mm", mm(m.raise_m)}, {"consistency_v", m.consistency_v}, {"stuck_window", m.stuck_window}}},
            {"clearances",
             {{"approach_mm", mm(c.approach_m)}, {"place_mm", mm(c.place_m)}, {"release_lift_mm", mm(c.release_lift_m)},
              {"grasp_fraction", c.grasp_fraction}, {"min_grasp_height_mm", mm(c.min_grasp_height_m)},
              {"grip_width_mm", mm(c.grip_width_m)}}},
            {"grasp_attempts", s.grasp_attempts}};
}

}  // namespace armd::sorting
