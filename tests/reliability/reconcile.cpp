#include "reconcile.hpp"

#include <algorithm>
#include <cmath>

namespace armd::reliability {

namespace {

// An object this close to the area's centre is still seen and picked like a freshly fed one.
constexpr double kCentredMm = 5.0;

bool row_is_object(const ObjectRow& row, const BinObject& object) {
    return row.destination == "bucket_" + object.bin &&
           std::abs(row.height_mm - object.height_mm) <= kHeightToleranceMm;
}

double distance_xy(const nlohmann::json& point, const nlohmann::json& centre) {
    return std::hypot(point[0].get<double>() - centre[0].get<double>(),
                      point[1].get<double>() - centre[1].get<double>());
}

}  // namespace

std::vector<BinObject> bin_objects(const nlohmann::json& truth) {
    std::vector<BinObject> placed;
    for (const auto& o : truth["objects"]) {
        if (o["place"] == "bin") placed.push_back({o["id"], o["height_mm"], o["location"]});
    }
    std::ranges::sort(placed, {}, &BinObject::id);
    return placed;
}

Reconciliation reconcile(const std::vector<ObjectRow>& placed_rows, const std::vector<BinObject>& placed) {
    Reconciliation out;
    auto next = placed.begin();
    for (const auto& row : placed_rows) {
        const auto own = std::find_if(next, placed.end(), [&](const BinObject& o) { return row_is_object(row, o); });
        if (own == placed.end()) {
            out.unmatched.push_back(row.id);
            continue;
        }
        for (auto skipped = next; skipped != own; ++skipped) out.unrecorded.push_back(skipped->id);
        next = own + 1;
    }
    for (; next != placed.end(); ++next) out.unrecorded.push_back(next->id);
    return out;
}

bool world_is_stuck(const nlohmann::json& truth, const nlohmann::json& scenario) {
    const auto& area = scenario["table"]["sorting_area"];
    const auto& centre = area["center_mm"];
    const auto off_centre_in_area = [&](const nlohmann::json& point) {
        const double d = distance_xy(point, centre);
        return d > kCentredMm && d <= area["radius_mm"].get<double>();
    };
    return std::ranges::any_of(truth["objects"], [&](const nlohmann::json& o) {
        return o["place"] == "sorting_area" && off_centre_in_area(o["position_mm"]);
    });
}

}  // namespace armd::reliability
