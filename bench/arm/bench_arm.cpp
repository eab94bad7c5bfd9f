// Times forward kinematics, our closed-form IK and KDL's Levenberg–Marquardt IK on the same
// reachable targets, then prints the speed ratio and the accuracy each reached. Exits 1 when FK
// misses its goal (< 100 ns of CPU time).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <map>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "arm/config_loader.hpp"
#include "arm/inverse_kinematics.hpp"
#include "arm/kinematics.hpp"
#include "kdl_reference.hpp"

namespace {

using namespace armd::arm;

constexpr int kTargets = 1024;
constexpr double kKdlEps = 1e-12;   // tight enough that KDL aims for our accuracy
constexpr int kKdlMaxIterations = 500;
// Equal weight on position (m) and rotation (rad): KDL's default 0.01 on rotation stops it at
// about 1e-8 in orientation, short of the 1e-9 both solvers are held to here.
const Eigen::Matrix<double, 6, 1> kKdlWeights = Eigen::Matrix<double, 6, 1>::Ones();

struct Fixture {
    ArmConfig arm;
    KDL::Chain chain;
    std::vector<JointVector> configurations;
    std::vector<Pose> targets;
    std::vector<Eigen::Isometry3d> target_frames;
    JointVector current;
};

const Fixture& fixture() {
    static const Fixture f = [] {
        Fixture out;
        auto loaded = load_arm_config(ARMD_CONFIG_FILE);
        if (!loaded.ok()) throw std::runtime_error(loaded.error().message);
        out.arm = loaded.value();
        out.chain = armd::arm::testing::kdl_chain(out.arm, 0.0);
        out.current << 0.0, std::numbers::pi / 2, -std::numbers::pi / 2, 0.0, 0.0;
        std::mt19937_64 rng(42);
        while (static_cast<int>(out.targets.size()) < kTargets) {
            JointVector q;
            for (int i = 0; i < kJointCount; ++i) {
                const JointLimits& l = out.arm.joints[i].limits;
                q[i] = std::uniform_real_distribution<double>(l.min_rad, l.max_rad)(rng);
            }
            const Eigen::Isometry3d frame = grip_frame(out.arm.geometry, q);
            if (!solve_ik(out.arm, pose_from_frame(frame), out.current).ok()) continue;
            out.configurations.push_back(q);
            out.target_frames.push_back(frame);
            out.targets.push_back(pose_from_frame(frame));
        }
        return out;
    }();
    return f;
}

void BM_GripFrame(benchmark::State& state) {
    const Fixture& f = fixture();
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(grip_frame(f.arm.geometry, f.configurations[i]));
        i = (i + 1) % f.configurations.size();
    }
}
BENCHMARK(BM_GripFrame);

void BM_LinkFrames(benchmark::State& state) {
    const Fixture& f = fixture();
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(link_frames(f.arm.geometry, f.configurations[i]));
        i = (i + 1) % f.configurations.size();
    }
}
BENCHMARK(BM_LinkFrames);

void BM_KdlForward(benchmark::State& state) {
    const Fixture& f = fixture();
    KDL::ChainFkSolverPos_recursive solver(f.chain);
    KDL::Frame out;
    std::size_t i = 0;
    for (auto _ : state) {
        solver.JntToCart(armd::arm::testing::to_kdl(f.configurations[i]), out);
        benchmark::DoNotOptimize(out);
        i = (i + 1) % f.configurations.size();
    }
}
BENCHMARK(BM_KdlForward);

void BM_OurIk(benchmark::State& state) {
    const Fixture& f = fixture();
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(solve_ik(f.arm, f.targets[i], f.current));
        i = (i + 1) % f.targets.size();
    }
}
BENCHMARK(BM_OurIk);

void BM_KdlLmaIk(benchmark::State& state) {
    const Fixture& f = fixture();
    KDL::ChainIkSolverPos_LMA solver(f.chain, kKdlWeights, kKdlEps, kKdlMaxIterations);
    const KDL::JntArray seed = armd::arm::testing::to_kdl(f.current);
    KDL::JntArray out(kJointCount);
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(
            solver.CartToJnt(seed, armd::arm::testing::to_kdl(f.target_frames[i]), out));
        i = (i + 1) % f.target_frames.size();
    }
}
BENCHMARK(BM_KdlLmaIk);

struct Accuracy {
    std::vector<double> position_m;   // per target
    std::vector<double> rotation;     // largest rotation-matrix entry error, per target
    int converged = 0;                // the solver reported success

    void record(bool ok, const Eigen::Isometry3d& reached, const Eigen::Isometry3d& target) {
        if (ok) ++converged;
        position_m.push_back((reached.translation() - target.translation()).norm());
        rotation.push_back((reached.linear() - target.linear()).cwiseAbs().maxCoeff());
    }
};

double quantile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

void print_row(const char* name, const Accuracy& a) {
    int within = 0;
    for (std::size_t i = 0; i < a.position_m.size(); ++i) {
        if (a.position_m[i] <= 1e-9 && a.rotation[i] <= 1e-9) ++within;
    }
    const double n = static_cast<double>(a.position_m.size());
    std::printf("  %-8s position median %.2g m, worst %.2g m; rotation median %.2g, worst %.2g; "
                "within 1e-9: %.1f%%; reported solved: %.1f%%\n",
                name, quantile(a.position_m, 0.5), quantile(a.position_m, 1.0),
                quantile(a.rotation, 0.5), quantile(a.rotation, 1.0), 100.0 * within / n,
                100.0 * a.converged / n);
}

void print_accuracy() {
    const Fixture& f = fixture();
    KDL::ChainIkSolverPos_LMA solver(f.chain, kKdlWeights, kKdlEps, kKdlMaxIterations);
    const KDL::JntArray seed = armd::arm::testing::to_kdl(f.current);
    Accuracy ours, kdl;
    for (std::size_t i = 0; i < f.targets.size(); ++i) {
        const auto q = solve_ik(f.arm, f.targets[i], f.current);
        ours.record(q.ok(), grip_frame(f.arm.geometry, q.value()), f.target_frames[i]);
        KDL::JntArray out(kJointCount);
        const int status =
            solver.CartToJnt(seed, armd::arm::testing::to_kdl(f.target_frames[i]), out);
        kdl.record(status >= 0, grip_frame(f.arm.geometry, armd::arm::testing::from_kdl(out)),
                   f.target_frames[i]);
    }
    std::printf("accuracy over %zu reachable targets, both seeded at the ready pose:\n",
                f.targets.size());
    print_row("ours", ours);
    print_row("KDL LMA", kdl);
}

// Keeps each benchmark's CPU time per iteration for the ratio: on a shared machine wall time
// measures the neighbours.
class RecordingReporter : public benchmark::ConsoleReporter {
public:
    std::map<std::string, double> ns_per_iteration;

    void ReportRuns(const std::vector<Run>& runs) override {
        for (const Run& run : runs) {
            ns_per_iteration[run.benchmark_name()] = run.GetAdjustedCPUTime();
        }
        ConsoleReporter::ReportRuns(runs);
    }
};

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    RecordingReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    const auto& t = reporter.ns_per_iteration;
    bool met = true;
    if (t.contains("BM_OurIk") && t.contains("BM_KdlLmaIk")) {
        std::printf("IK CPU time: ours %.1f ns, KDL LMA %.1f ns: %.0fx faster\n", t.at("BM_OurIk"),
                    t.at("BM_KdlLmaIk"), t.at("BM_KdlLmaIk") / t.at("BM_OurIk"));
    }
    if (t.contains("BM_GripFrame")) {
        met = t.at("BM_GripFrame") < 100;
        std::printf("FK (grip frame) CPU time: %.1f ns (goal < 100 ns: %s)\n", t.at("BM_GripFrame"),
                    met ? "met" : "NOT met");
    }
    print_accuracy();
    benchmark::Shutdown();
    return met ? 0 : 1;
}
