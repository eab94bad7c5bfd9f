#pragma once
// Where the grip point can go: a Monte Carlo sample of the joint space inside the limits.
#include <cstdint>
#include <ostream>
#include <vector>

#include "arm/arm_config.hpp"
#include "arm/joint.hpp"

namespace armd::arm {

struct WorkspacePoint {
    JointVector q;
    Eigen::Vector3d grip_m;
};

// The side view of the reachable region: within each height band, the horizontal distances from
// the base axis the grip point was seen at (the region is a solid of revolution within the base's
// range, so this profile is its envelope).
struct EnvelopeBand {
    double z_min_m = 0.0;
    double z_max_m = 0.0;
    double radius_min_m = 0.0;
    double radius_max_m = 0.0;
    int points = 0;
};

struct WorkspaceReport {
    int samples = 0;
    int kept = 0;                 // samples whose elbow, wrist and grip point clear the table
    double max_radius_m = 0.0;    // horizontal reach from the base axis
    double max_reach_m = 0.0;     // straight-line distance from the shoulder axis
    double z_min_m = 0.0;
    double z_max_m = 0.0;
    std::vector<EnvelopeBand> envelope;
    std::vector<WorkspacePoint> points;   // the kept samples
};

// Deterministic for a given seed. Samples that put the elbow, wrist or grip point below the work
// surface are dropped. samples must be > 0, bands > 0.
WorkspaceReport sample_workspace(const ArmConfig& arm, int samples, std::uint64_t seed,
                                 int bands = 16);

// CSV with a header: angles in degrees, grip point in millimetres.
void write_cloud_csv(std::ostream& out, const std::vector<WorkspacePoint>& points);

}  // namespace armd::arm
