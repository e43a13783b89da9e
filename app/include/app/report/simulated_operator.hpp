#pragma once
// The simulated operator of `report menus` (issue 13 §4, thesis §4.4 tables
// 4.2-4.4, docs/MENUS.md "Timing study"): how a hand moves a laparoscopic
// tool's tip to a target it sees on the screen. Pure: no renderer, no tracker.
//  - reaction times are lognormal (a positive, right-skewed latency);
//  - a reach is a minimum-jerk movement of the tip in 3-D (Flash & Hogan 1985)
//    whose duration follows Fitts' law on the image, MT = a + b·log2(D/W + 1),
//    its endpoint scattered about the aim point with σ = W / 4.133 (the
//    effective-width convention: 96 % of the endpoints inside W);
//  - physiological tremor is band-limited noise (8-12 Hz), a sum of sinusoids
//    per axis with random frequencies and phases, scaled to an RMS per axis.
// The constants are assumptions of the model, not fitted to the thesis.
#include <Eigen/Core>
#include <array>
#include <random>
#include <vector>

#include "app/sim/motion_script.hpp"

namespace ts::report {

struct OperatorParams {
  double reactionMedianS = 0.40;   // "Go" to the onset of the reach
  double feedbackMedianS = 0.25;   // seeing the screen change (highlight, augmented view) to acting on it
  double buttonMedianS = 0.25;     // seeing the target highlighted to the switch pressed
  double reactionLogSigma = 0.25;  // σ of ln(latency), all three latencies
  double fittsAS = 0.25;           // Fitts intercept, s
  double fittsBSPerBit = 0.45;     // Fitts slope: long instruments through trocars are slow
  double tremorRmsMm = 0.35;       // per axis (peaks about 0.5 mm)
  double tremorLowHz = 8, tremorHighHz = 12;
  int tremorComponents = 6;  // sinusoids per axis
  double pressHoldS = 0.15;  // how long a press keeps button 1 down
};

// Latency drawn from the lognormal of median `medianS` and log-σ `logSigma`.
double drawLatency(double medianS, double logSigma, std::mt19937& rng);

// Fitts' law (Shannon form): the movement time for distance D and target width W (same unit).
double fittsDurationS(double distance, double width, const OperatorParams& params);

// The minimum-jerk profile s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ for τ in [0, 1] (clamped outside).
double minimumJerk(double tau);

// A straight minimum-jerk movement of the tip, then held at `to` (durationS 0: a hold).
struct Reach {
  Eigen::Vector3d from{0, 0, 70}, to{0, 0, 70};  // mm, camera frame
  double durationS = 1;
  [[nodiscard]] Eigen::Vector3d at(double sinceOnsetS) const;
};

// Band-limited tremor, mm, as a function of time.
class Tremor {
 public:
  Tremor(const OperatorParams& params, std::mt19937& rng);
  [[nodiscard]] Eigen::Vector3d at(double tS) const;

 private:
  struct Component {
    double hz = 0, phase = 0;
  };
  std::array<std::vector<Component>, 3> axes_;
  double amplitude_ = 0;  // per component: RMS · sqrt(2 / components)
};

// Keyframes of one tool over [startS, startS + lengthS) every stepS: the reach
// (onset at startS + onsetS; held at `from` before) plus tremor at the
// keyframe's time, the trocar `entry` fixed.
std::vector<sim::Keyframe> reachKeyframes(const Reach& reach, double onsetS, const Eigen::Vector3d& entry,
                                          double jawDeg, const Tremor& tremor, double startS, double lengthS,
                                          double stepS);

}  // namespace ts::report
