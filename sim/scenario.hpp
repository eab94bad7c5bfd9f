#pragma once
// A simulator scenario (config/scenarios/*.json): the table layout and the objects fed onto the
// sorting area. Millimetres in the file, metres here.
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "common/result.hpp"

namespace armd::sim {

enum class Shape { cylinder, box };

struct ObjectSpec {
    std::string name;
    Shape shape = Shape::cylinder;
    double size_x_m = 0.0;  // a cylinder's diameter
    double size_y_m = 0.0;
    double height_m = 0.0;

    // What the gripper's jaws close on.
    double width_m() const { return std::min(size_x_m, size_y_m); }
};

struct Circle {
    Eigen::Vector2d center_m = Eigen::Vector2d::Zero();
    double radius_m = 0.0;
    bool contains(const Eigen::Vector2d& p) const { return (p - center_m).norm() <= radius_m; }
};

struct Bin {
    std::string name;
    Eigen::Vector2d center_m = Eigen::Vector2d::Zero();
    Eigen::Vector2d size_m = Eigen::Vector2d::Zero();  // footprint, axis-aligned
    bool contains(const Eigen::Vector2d& p) const {
        return ((p - center_m).cwiseAbs().array() <= size_m.array() / 2).all();
    }
};

// A grid of slots where objects are set down (the paper's operation No. 3).
struct PlacementArea {
    std::string name;
    Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();  // centre of slot 0
    int rows = 1;
    int cols = 1;
    Eigen::Vector2d pitch_m = Eigen::Vector2d::Zero();  // x between columns, y between rows
    double tolerance_m = 0.015;

    Eigen::Vector2d slot_center(int slot) const;
    // The slot whose centre is within tolerance of p, or -1.
    int slot_at(const Eigen::Vector2d& p) const;
};

enum class FeedMode { order, random };

struct Feed {
    FeedMode mode = FeedMode::order;
    int count = 0;  // random mode: how many; order mode: the list once
    unsigned seed = 1;
    double delay_s = 1.0;  // the area stays empty this long before the next object comes
};

struct GraspTolerance {
    double position_m = 0.012;  // grip point to the object's axis, horizontally
    double height_m = 0.015;    // grip point to the grasp height
    // The play the jaws need around the object: they straddle only an object narrower than their
    // full opening by this much, and let go once they stand this much wider than it again. So an
    // object they could close on they can always open clear of, as rigid jaws and objects do.
    double width_m = 0.0005;
};

struct Scenario {
    std::string name;
    Circle sorting_area;
    std::vector<Bin> bins;
    std::vector<PlacementArea> placement_areas;
    std::vector<ObjectSpec> objects;
    Feed feed;
    GraspTolerance grasp;
};

// Error codes: "scenario_unreadable", "invalid_scenario" (the message names the field).
Result<Scenario> parse_scenario(std::string_view json_text);
Result<Scenario> load_scenario(const std::filesystem::path& file);

}  // namespace armd::sim
