#include "soak_sorting.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace bench {

using nlohmann::json;

namespace {

constexpr double kHeightToleranceMm = 5.0;

struct Thresholds {
    double baseline_mm = 0;
    double tall_below_mm = 0;
};

json get_json(HttpClient& http, const std::string& target) {
    const auto r = http.get(target);
    if (r.status != 200) throw std::runtime_error("GET " + target + " answered " + std::to_string(r.status));
    return r.body;
}

// The server's rule (classifier): tall when the top is nearer the sensor than tall_below.
std::string true_class(double height_mm, const Thresholds& t) {
    return t.baseline_mm - height_mm < t.tall_below_mm ? "tall" : "short";
}

std::vector<json> by_id(const json& rows, const auto& keep) {
    std::vector<json> kept;
    for (const auto& row : rows)
        if (keep(row)) kept.push_back(row);
    std::ranges::sort(kept, {}, [](const json& j) { return j.at("id").get<long long>(); });
    return kept;
}

void note(SortCheck& check, const std::string& problem) {
    if (check.first_problem.empty()) check.first_problem = problem;
}

void count_outcomes(SortCheck& check, const json& rows) {
    for (const auto& row : rows) {
        const auto outcome = row.value("outcome", std::string());
        check.placed_rows += outcome == "placed";
        check.dropped_rows += outcome == "dropped";
        check.flagged_rows += outcome == "flagged";
    }
}

// One placed row against the object the truth has in its place: bin, class and height agree.
bool matches(const json& row, const json& object, const Thresholds& t, SortCheck& check) {
    const std::string cls = true_class(object.at("height_mm").get<double>(), t);
    const std::string bin = cls == "tall" ? "right" : "left";
    const std::string expected = "row " + std::to_string(row.at("id").get<long long>()) + " / object " +
                                 std::to_string(object.at("id").get<long long>()) + ": ";
    if (row.value("class", std::string()) != cls) note(check, expected + "class " + row.value("class", "") + ", truth " + cls);
    else if (row.value("destination", std::string()) != "bucket_" + bin) note(check, expected + "destination " + row.value("destination", ""));
    else if (object.value("location", std::string()) != bin) note(check, expected + "in bin " + object.value("location", ""));
    else if (std::abs(row.at("height_mm").get<double>() - object.at("height_mm").get<double>()) > kHeightToleranceMm)
        note(check, expected + "height " + row.at("height_mm").dump() + " mm, truth " + object.at("height_mm").dump());
    else return true;
    return false;
}

}  // namespace

SortCheck check_sorting(HttpClient& http) {
    SortCheck check;
    const json poses = get_json(http, "/api/poses");
    const Thresholds t{poses.at("thresholds").at("baseline_mm").get<double>(),
                       poses.at("thresholds").at("tall_below_mm").get<double>()};
    const json rows = get_json(http, "/api/objects?order=asc&limit=10000").at("rows");
    const json objects = get_json(http, "/api/sim").at("objects");
    count_outcomes(check, rows);
    const auto placed = by_id(rows, [](const json& r) { return r.value("outcome", std::string()) == "placed"; });
    const auto in_bins = by_id(objects, [](const json& o) { return o.value("place", std::string()) == "bin"; });
    check.in_bins = static_cast<int>(in_bins.size());
    for (const auto& o : objects) {
        const auto place = o.value("place", std::string());
        if (place != "bin" && place != "sorting_area") {
            ++check.misplaced;
            note(check, "object " + o.at("id").dump() + " is on the " + place);
        }
    }
    if (placed.size() != in_bins.size())
        note(check, std::to_string(placed.size()) + " placed rows, " + std::to_string(in_bins.size()) + " objects in bins");
    for (std::size_t i = 0; i < std::min(placed.size(), in_bins.size()); ++i)
        check.matched += matches(placed[i], in_bins[i], t, check);
    return check;
}

}  // namespace bench
