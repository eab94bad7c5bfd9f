#include "arm/workspace.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "arm/kinematics.hpp"
#include "common/units.hpp"

namespace armd::arm {

namespace {

JointVector random_configuration(const ArmConfig& arm, std::mt19937_64& rng) {
    JointVector q;
    for (int i = 0; i < kJointCount; ++i) {
        const JointLimits& l = arm.joints[i].limits;
        q[i] = std::uniform_real_distribution<double>(l.min_rad, l.max_rad)(rng);
    }
    return q;
}

bool clears_table(const ArmConfig& arm, const JointVector& q, const Eigen::Vector3d& grip) {
    const Geometry& g = arm.geometry;
    const double elbow_z = g.base_height_m + g.upper_arm_m * std::sin(q[1]);
    const double wrist_z = elbow_z + g.forearm_m * std::sin(q[1] + q[2]);
    return std::min({elbow_z, wrist_z, grip.z()}) >= g.table_z_m;
}

std::vector<EnvelopeBand> envelope(const std::vector<WorkspacePoint>& points, double z_min,
                                   double z_max, int bands) {
    std::vector<EnvelopeBand> out(static_cast<std::size_t>(bands));
    const double height = (z_max - z_min) / bands;
    for (int b = 0; b < bands; ++b) {
        out[b].z_min_m = z_min + b * height;
        out[b].z_max_m = z_min + (b + 1) * height;
        out[b].radius_min_m = std::numeric_limits<double>::infinity();
    }
    for (const WorkspacePoint& p : points) {
        const int b = height > 0.0
                          ? std::clamp(static_cast<int>((p.grip_m.z() - z_min) / height), 0,
                                       bands - 1)
                          : 0;
        const double r = std::hypot(p.grip_m.x(), p.grip_m.y());
        out[b].radius_min_m = std::min(out[b].radius_min_m, r);
        out[b].radius_max_m = std::max(out[b].radius_max_m, r);
        ++out[b].points;
    }
    for (EnvelopeBand& band : out) {
        if (band.points == 0) band.radius_min_m = 0.0;
    }
    return out;
}

}  // namespace

WorkspaceReport sample_workspace(const ArmConfig& arm, int samples, std::uint64_t seed,
                                 int bands) {
    std::mt19937_64 rng(seed);
    WorkspaceReport report;
    report.samples = samples;
    report.z_min_m = std::numeric_limits<double>::infinity();
    report.z_max_m = -std::numeric_limits<double>::infinity();
    const Eigen::Vector3d shoulder(0.0, 0.0, arm.geometry.base_height_m);
    for (int i = 0; i < samples; ++i) {
        const JointVector q = random_configuration(arm, rng);
        const Eigen::Vector3d grip = grip_frame(arm.geometry, q).translation();
        if (!clears_table(arm, q, grip)) continue;
        report.points.push_back({q, grip});
        report.max_radius_m = std::max(report.max_radius_m, std::hypot(grip.x(), grip.y()));
        report.max_reach_m = std::max(report.max_reach_m, (grip - shoulder).norm());
        report.z_min_m = std::min(report.z_min_m, grip.z());
        report.z_max_m = std::max(report.z_max_m, grip.z());
    }
    report.kept = static_cast<int>(report.points.size());
    if (report.kept == 0) {
        report.z_min_m = report.z_max_m = 0.0;
        return report;
    }
    report.envelope = envelope(report.points, report.z_min_m, report.z_max_m, bands);
    return report;
}

void write_cloud_csv(std::ostream& out, const std::vector<WorkspacePoint>& points) {
    out << "base_deg,shoulder_deg,elbow_deg,wrist_deg,wrist_rotate_deg,x_mm,y_mm,z_mm\n";
    for (const WorkspacePoint& p : points) {
        for (int i = 0; i < kJointCount; ++i) out << p.q[i] / kDeg << ',';
        out << p.grip_m.x() * 1000.0 << ',' << p.grip_m.y() * 1000.0 << ','
            << p.grip_m.z() * 1000.0 << '\n';
    }
}

}  // namespace armd::arm
