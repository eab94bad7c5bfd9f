#include "arm/paper_torques.hpp"

namespace armd::arm {

namespace {

// The paper's inputs, in its units (cm, g). L1..L3 run from the grip point back to the wrist,
// L4 is the forearm, L5 the upper arm.
constexpr double L1 = 2.8, L2 = 2.8, L3 = 2.85, L4 = 18.73, L5 = 14.6;
constexpr double W1 = 15.7, W2 = 10.0, W3 = 9.0, W4 = 24.0, W5 = 31.0;
constexpr double A2 = 45.5, A3 = 31.0, A4 = 62.2, A5 = 123.0;
constexpr double kGramCmPerKgCm = 1000.0;

// Moment of the parts outboard of the wrist pitch servo's horn, about a point `arm` cm further
// in: each term is (distance from the wrist + arm) * mass.
double wrist_group(double a1, double arm) {
    return (L1 + L2 + L3 + arm) * a1 + (0.5 * L1 + L2 + L3 + arm) * W1 + (L2 + L3 + arm) * A2 +
           (0.5 * L2 + L3 + arm) * W2 + (L3 + arm) * A3 + (0.5 * L3 + arm) * W3;
}

}  // namespace

PaperTorques paper_torques_kgcm(double payload_g, PaperFormula formula) {
    const double a1 = payload_g;   // the paper calls the load A1
    const double t2 = L1 * a1 + 0.5 * L1 * W1;
    const double t3 = (L1 + L2) * a1 + (0.5 * L1 + L2) * W1 + L2 * A2 + 0.5 * L2 * W2;
    const double t4 = wrist_group(a1, 0.0);
    const double forearm_arm = formula == PaperFormula::as_printed ? L4 + L5 : L4;
    const double t5 = wrist_group(a1, L4) + forearm_arm * A4 + (forearm_arm - 0.5 * L4) * W4;
    const double t6 =
        wrist_group(a1, L4 + L5) + (L4 + L5) * A4 + (0.5 * L4 + L5) * W4 + L5 * A5 + 0.5 * L5 * W5;
    return {t2 / kGramCmPerKgCm, t3 / kGramCmPerKgCm, t4 / kGramCmPerKgCm, t5 / kGramCmPerKgCm,
            t6 / kGramCmPerKgCm};
}

}  // namespace armd::arm
