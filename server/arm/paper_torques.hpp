#pragma once
// The paper's torque section (Tolis & Fragulis, 3.1) recomputed from its own lengths, masses and
// formulas, for comparison with its printed results (docs/statics.md) and with our model.
#include <array>

namespace armd::arm {

// T2..T6 in the paper's numbering, kg·cm: gripper (HS-422), wrist rotate (HS-225MG), wrist pitch
// (HS-645MG), elbow (HS-755HB), shoulder (HS-805BB). The paper prints them as T1..T5.
using PaperTorques = std::array<double, 5>;

enum class PaperFormula {
    as_printed,   // exactly the printed equations
    corrected,    // T5 (elbow) without the shoulder-to-elbow length L5 the printed one adds to
                  // the wrist servo and forearm terms: those sit L4, not L4 + L5, from the elbow
};

PaperTorques paper_torques_kgcm(double payload_g, PaperFormula formula);

}  // namespace armd::arm
