#include "motion/keep_out.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "arm/kinematics.hpp"

namespace armd::motion {
namespace {

constexpr std::array<Link, 3> kMovingLinks = {Link::upper_arm, Link::forearm, Link::hand};

double point_box_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    return (p.cwiseMax(lo).cwiseMin(hi) - p).norm();
}

// Whether the boxes around the segment and the zone, grown by `reach`, overlap: most capsules
// are far from most zones, and this settles them without the search.
bool near(const Capsule& c, const KeepOutZone& zone, double reach) {
    const Eigen::Vector3d lo = c.a.cwiseMin(c.b).array() - reach;
    const Eigen::Vector3d hi = c.a.cwiseMax(c.b).array() + reach;
    return (lo.array() <= zone.max_m.array()).all() && (hi.array() >= zone.min_m.array()).all();
}

std::string mm(double m) { return std::to_string(static_cast<long>(std::lround(m * 1000))) + " mm"; }

Error refusal(Link link, const std::string& zone, std::string message) {
    Error error = make_error("keep_out", std::move(message));
    error.context = {{"zone", zone}, {"link", std::string(to_string(link))}};
    return error;
}

// The hand keeps only its centre line above the table, by half the margin (what a path may sway
// between two samples): its jaws must reach down to what lies on the table.
double table_reach(Link link, const KeepOut& k) {
    switch (link) {
        case Link::upper_arm: return k.body.upper_arm_m + k.margin_m;
        case Link::forearm: return k.body.forearm_m + k.margin_m;
        case Link::base:
        case Link::hand: break;
    }
    return k.margin_m / 2;
}

double table_clearance(const Capsule& c, const KeepOut& k, double table_z) {
    return std::min(c.a.z(), c.b.z()) - table_z - table_reach(c.link, k);
}

Error refusal(const Clearance& worst, const KeepOut& k) {
    const std::string link(to_string(worst.link));
    if (worst.zone != "table")
        return refusal(worst.link, worst.zone, "the " + link + " would enter keep-out zone \"" + worst.zone +
                                                   "\" (its body and the " + mm(k.margin_m) + " margin)");
    return refusal(worst.link, "table", "the " + link + " would come within " + mm(table_reach(worst.link, k)) + " of the table");
}

}  // namespace

std::string_view to_string(Link link) {
    switch (link) {
        case Link::base: return "base";
        case Link::upper_arm: return "upper_arm";
        case Link::forearm: return "forearm";
        case Link::hand: return "hand";
    }
    return "base";
}

std::array<Capsule, 4> body_capsules(const arm::Geometry& g, const BodyRadii& body, const arm::JointVector& q) {
    const auto p = arm::joint_points(g, q);
    return {{{Link::base, Eigen::Vector3d::Zero(), p[0], body.base_m},
             {Link::upper_arm, p[0], p[1], body.upper_arm_m},
             {Link::forearm, p[1], p[2], body.forearm_m},
             {Link::hand, p[2], p[3], body.hand_m}}};
}

// The distance to a convex set is convex along a line, so a golden-section search finds its
// minimum; 60 rounds narrow the interval below 1e-12 of the segment.
double segment_box_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& lo,
                            const Eigen::Vector3d& hi) {
    const auto f = [&](double t) { return point_box_distance(a + t * (b - a), lo, hi); };
    constexpr double kInvPhi = 0.6180339887498949;
    double x0 = 0.0, x1 = 1.0;
    double c = x1 - kInvPhi * (x1 - x0), d = x0 + kInvPhi * (x1 - x0);
    double fc = f(c), fd = f(d);
    for (int i = 0; i < 60 && fc > 0.0 && fd > 0.0; ++i) {
        if (fc < fd) {
            x1 = d, d = c, fd = fc;
            c = x1 - kInvPhi * (x1 - x0), fc = f(c);
        } else {
            x0 = c, c = d, fc = fd;
            d = x0 + kInvPhi * (x1 - x0), fd = f(d);
        }
    }
    return std::min({fc, fd, f(0.0), f(1.0)});
}

std::array<double, arm::kJointCount> lever_arms(const arm::Geometry& g, const BodyRadii& body) {
    const double widest = std::max({body.upper_arm_m, body.forearm_m, body.hand_m});
    const double reach = g.upper_arm_m + g.forearm_m + g.tool_m + widest;
    // The wrist roll turns the hand about its own centre line: its capsule does not move.
    return {reach, reach, g.forearm_m + g.tool_m + std::max(body.forearm_m, body.hand_m), g.tool_m + body.hand_m, 0.0};
}

Status validate_keep_out(const arm::Geometry& g, const KeepOut& k) {
    const auto invalid = [](std::string why) { return make_error("invalid_keep_out", std::move(why)); };
    if (!(k.margin_m >= 0.002 && k.margin_m <= 0.1)) return invalid("the margin must be 2..100 mm");
    for (double r : {k.body.base_m, k.body.upper_arm_m, k.body.forearm_m, k.body.hand_m}) {
        if (!(r >= 0.0 && r <= 0.2)) return invalid("a body radius must be 0..200 mm");
    }
    std::set<std::string> names;
    const auto base = body_capsules(g, k.body, arm::JointVector::Zero())[0];
    for (const auto& zone : k.zones) {
        if (zone.name.empty()) return invalid("a zone needs a name");
        if (zone.name == "table") return invalid("\"table\" names the table itself: call the zone something else");
        if (!names.insert(zone.name).second) return invalid("two zones are named \"" + zone.name + "\"");
        if (!zone.min_m.allFinite() || !zone.max_m.allFinite() || !(zone.min_m.array() < zone.max_m.array()).all())
            return invalid("zone \"" + zone.name + "\": every min must be below its max");
        if (segment_box_distance(base.a, base.b, zone.min_m, zone.max_m) < base.radius_m + k.margin_m)
            return invalid("zone \"" + zone.name + "\" holds the arm's base, so nothing could move");
    }
    return Ok{};
}

Clearance clearance(const arm::Geometry& g, const KeepOut& k, const arm::JointVector& q, double enough) {
    const auto capsules = body_capsules(g, k.body, q);
    Clearance worst{std::numeric_limits<double>::infinity(), Link::hand, {}};
    const auto consider = [&](double m, Link link, const std::string& zone) {
        if (m < worst.m) worst.m = m, worst.link = link, worst.zone = zone;
    };
    for (const Link link : kMovingLinks) {
        const auto& capsule = capsules[static_cast<std::size_t>(link)];
        const double reach = capsule.radius_m + k.margin_m;
        for (const auto& zone : k.zones) {
            // Farther than `enough` is all a caller needs to know: the search is spared.
            const double m = near(capsule, zone, reach + enough)
                                 ? segment_box_distance(capsule.a, capsule.b, zone.min_m, zone.max_m) - reach
                                 : enough;
            worst.zones_m = std::min(worst.zones_m, m);
            consider(m, link, zone.name);
        }
        if (k.table) {
            const double m = table_clearance(capsule, k, g.table_z_m);
            worst.table_m = std::min(worst.table_m, m);
            consider(m, link, "table");
        }
    }
    return worst;
}

Status check_pose(const arm::Geometry& g, const KeepOut& k, const arm::JointVector& q) {
    const Clearance worst = clearance(g, k, q, 0.0);
    if (worst.m < 0.0) return refusal(worst, k);
    return Ok{};
}

Result<double> clear_until(const arm::Geometry& g, const KeepOut& k, const arm::JointVector& q, int joint,
                           double target_rad) {
    const double lever = lever_arms(g, k.body)[static_cast<std::size_t>(joint)];
    const double from = q[joint];
    const double distance = std::abs(target_rad - from);
    if (lever == 0.0 || distance == 0.0) return target_rad;
    const double step = k.margin_m / lever;
    const int samples = static_cast<int>(std::ceil(distance / step));
    double clear = from;
    arm::JointVector probe = q;
    for (int s = 1; s <= samples; ++s) {
        probe[joint] = s == samples ? target_rad : from + std::copysign(s * step, target_rad - from);
        if (auto ok = check_pose(g, k, probe); !ok) {
            if (s == 1) return ok.error();
            return clear;
        }
        clear = probe[joint];
    }
    return target_rad;
}

}  // namespace armd::motion
