#pragma once
// Keep-out zones: boxes no part of the arm may enter, and the table no link may come down to.
// The arm's body is a capsule around each link's centre line, kept a margin away from both.
// Poses and single-joint sweeps here; whole plans in keep_out_path.hpp (docs/motion.md,
// "Keep-out zones").
#include <Eigen/Core>
#include <array>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "arm/arm_config.hpp"
#include "arm/joint.hpp"
#include "common/result.hpp"

namespace armd::motion {

// A box in base coordinates, its faces parallel to the base frame's planes.
struct KeepOutZone {
    std::string name;
    Eigen::Vector3d min_m = Eigen::Vector3d::Zero();
    Eigen::Vector3d max_m = Eigen::Vector3d::Zero();
};

// How far the arm's body reaches around each link's centre line.
struct BodyRadii {
    double base_m = 0.050;       // the base and its bearing, from the table to the shoulder axis
    double upper_arm_m = 0.018;  // shoulder axis to elbow axis, the elbow servo included
    double forearm_m = 0.015;    // elbow axis to wrist axis, the wrist servo included
    double hand_m = 0.022;       // wrist axis to the grip point: the jaws, open, and the IR sensor
};

struct KeepOut {
    double margin_m = 0.010;  // kept clear around the body, on top of its radii
    bool table = true;        // whether the links are kept off the table
    BodyRadii body;
    std::vector<KeepOutZone> zones;
};

enum class Link { base, upper_arm, forearm, hand };
std::string_view to_string(Link link);

struct Capsule {
    Link link;
    Eigen::Vector3d a;
    Eigen::Vector3d b;
    double radius_m = 0.0;
};

// The arm's body at joint angles q: base, upper arm, forearm, hand.
std::array<Capsule, 4> body_capsules(const arm::Geometry& geometry, const BodyRadii& body, const arm::JointVector& q);

// The shortest distance from the segment a–b to the box (0 when they meet).
double segment_box_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& box_min,
                            const Eigen::Vector3d& box_max);

// Error code "invalid_keep_out": a zone without a name or with one used twice, an empty or
// inverted box, a margin or radius out of range, a zone that holds the arm's base (nothing could
// move).
Status validate_keep_out(const arm::Geometry& geometry, const KeepOut& keep_out);

// How far the body at q is from the nearest zone or the table, beyond its radius and the margin
// (negative: it is in), with the link and the zone ("table"). Zones farther than `enough` count
// as `enough` away: what is past it is not measured. The table's own figure is kept apart as
// well, since turning the base moves nothing nearer the table.
struct Clearance {
    double m;
    Link link;
    std::string zone;
    double zones_m = std::numeric_limits<double>::infinity();   // the nearest zone alone
    double table_m = std::numeric_limits<double>::infinity();   // the table alone
};
Clearance clearance(const arm::Geometry& geometry, const KeepOut& keep_out, const arm::JointVector& q, double enough);

// Error code "keep_out" with context zone ("table" for the table) and link.
Status check_pose(const arm::Geometry& geometry, const KeepOut& keep_out, const arm::JointVector& q);

// The furthest angle towards target_rad that joint (chain order) may turn to alone from q, every
// configuration on the way clear: target_rad itself when nothing is in the way. Error code
// "keep_out" when q's first step that way already enters a zone.
Result<double> clear_until(const arm::Geometry& geometry, const KeepOut& keep_out, const arm::JointVector& q,
                           int joint, double target_rad);

// How far any point of the arm can move per radian of each joint: the bound the sampling rests on.
std::array<double, arm::kJointCount> lever_arms(const arm::Geometry& geometry, const BodyRadii& body);

}  // namespace armd::motion
