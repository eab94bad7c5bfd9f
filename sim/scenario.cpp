#include "sim/scenario.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace armd::sim {
namespace {

using nlohmann::json;

// A refusal that names where in the file it was found.
struct Refusal {
    std::string field;
    std::string why;
};

double mm(const json& j, const std::string& key, const std::string& where) {
    if (!j.contains(key) || !j.at(key).is_number()) throw Refusal{where + "." + key, "must be a number (mm)"};
    return j.at(key).get<double>() / 1000.0;
}

Eigen::Vector2d mm2(const json& j, const std::string& key, const std::string& where) {
    const auto& v = j.contains(key) ? j.at(key) : json();
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
        throw Refusal{where + "." + key, "must be [x, y] in mm"};
    return {v[0].get<double>() / 1000.0, v[1].get<double>() / 1000.0};
}

std::string text(const json& j, const std::string& key, const std::string& fallback) {
    return j.contains(key) && j.at(key).is_string() ? j.at(key).get<std::string>() : fallback;
}

ObjectSpec parse_object(const json& j, const std::string& where) {
    ObjectSpec o;
    o.name = text(j, "name", where);
    const auto shape = text(j, "shape", "cylinder");
    if (shape == "cylinder") {
        o.shape = Shape::cylinder;
        o.size_x_m = o.size_y_m = mm(j, "diameter_mm", where);
    } else if (shape == "box") {
        o.shape = Shape::box;
        const auto size = mm2(j, "footprint_mm", where);
        o.size_x_m = size.x();
        o.size_y_m = size.y();
    } else {
        throw Refusal{where + ".shape", "must be \"cylinder\" or \"box\""};
    }
    o.height_m = mm(j, "height_mm", where);
    if (o.size_x_m <= 0 || o.size_y_m <= 0 || o.height_m <= 0) throw Refusal{where, "sizes must be > 0"};
    return o;
}

PlacementArea parse_area(const json& j, const std::string& where) {
    PlacementArea a;
    a.name = text(j, "name", where);
    a.origin_m = mm2(j, "origin_mm", where);
    a.rows = j.value("rows", 1);
    a.cols = j.value("cols", 1);
    a.pitch_m = mm2(j, "pitch_mm", where);
    if (j.contains("tolerance_mm")) a.tolerance_m = mm(j, "tolerance_mm", where);
    if (a.rows < 1 || a.cols < 1) throw Refusal{where, "rows and cols must be >= 1"};
    return a;
}

Feed parse_feed(const json& j) {
    Feed f;
    const auto mode = text(j, "mode", "order");
    if (mode == "order") f.mode = FeedMode::order;
    else if (mode == "random") f.mode = FeedMode::random;
    else throw Refusal{"feed.mode", "must be \"order\" or \"random\""};
    f.count = j.value("count", 0);
    f.seed = j.value("seed", 1u);
    f.delay_s = j.value("delay_ms", 1000.0) / 1000.0;
    if (f.count < 0 || f.delay_s < 0) throw Refusal{"feed", "count and delay_ms must be >= 0"};
    return f;
}

Scenario parse(const json& doc) {
    Scenario s;
    s.name = text(doc, "name", "unnamed");
    if (!doc.contains("table")) throw Refusal{"table", "missing"};
    const auto& table = doc.at("table");
    if (!table.contains("sorting_area")) throw Refusal{"table.sorting_area", "missing"};
    s.sorting_area.center_m = mm2(table.at("sorting_area"), "center_mm", "table.sorting_area");
    s.sorting_area.radius_m = mm(table.at("sorting_area"), "radius_mm", "table.sorting_area");
    for (std::size_t i = 0; table.contains("bins") && i < table.at("bins").size(); ++i) {
        const auto where = "table.bins[" + std::to_string(i) + "]";
        const auto& b = table.at("bins")[i];
        s.bins.push_back({text(b, "name", where), mm2(b, "center_mm", where), mm2(b, "size_mm", where)});
    }
    for (std::size_t i = 0; table.contains("placement_areas") && i < table.at("placement_areas").size(); ++i)
        s.placement_areas.push_back(parse_area(table.at("placement_areas")[i],
                                               "table.placement_areas[" + std::to_string(i) + "]"));
    if (!doc.contains("objects") || !doc.at("objects").is_array() || doc.at("objects").empty())
        throw Refusal{"objects", "must be a non-empty array"};
    for (std::size_t i = 0; i < doc.at("objects").size(); ++i)
        s.objects.push_back(parse_object(doc.at("objects")[i], "objects[" + std::to_string(i) + "]"));
    if (doc.contains("feed")) s.feed = parse_feed(doc.at("feed"));
    if (doc.contains("grasp")) {
        const auto& g = doc.at("grasp");
        if (g.contains("position_tolerance_mm")) s.grasp.position_m = mm(g, "position_tolerance_mm", "grasp");
        if (g.contains("height_tolerance_mm")) s.grasp.height_m = mm(g, "height_tolerance_mm", "grasp");
        if (g.contains("width_tolerance_mm")) s.grasp.width_m = mm(g, "width_tolerance_mm", "grasp");
    }
    return s;
}

}  // namespace

Eigen::Vector2d PlacementArea::slot_center(int slot) const {
    return origin_m + Eigen::Vector2d((slot % cols) * pitch_m.x(), (slot / cols) * pitch_m.y());
}

int PlacementArea::slot_at(const Eigen::Vector2d& p) const {
    for (int slot = 0; slot < rows * cols; ++slot) {
        if ((p - slot_center(slot)).norm() <= tolerance_m) return slot;
    }
    return -1;
}

Result<Scenario> parse_scenario(std::string_view json_text) {
    try {
        return parse(json::parse(json_text));
    } catch (const json::exception& e) {
        return make_error("invalid_scenario", e.what());
    } catch (const Refusal& r) {
        return make_error("invalid_scenario", r.field + ": " + r.why);
    }
}

Result<Scenario> load_scenario(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) return make_error("scenario_unreadable", file.string() + ": cannot open");
    std::stringstream text;
    text << in.rdbuf();
    return parse_scenario(text.str());
}

}  // namespace armd::sim
