// The model identification adaptive controller (MIAC) of the thesis, §3.4 and §4.1.3.
//
// Identified model: the velocity part of (4.3), v' = Â_top v + B̂_top u (6×6 each). (4.3) says
// the right half of Â is 0 and Â_bot = I (the position rows are the kinematics, known exactly),
// so only the top rows carry anything to identify; they are what is estimated here.
//   parallel model (3.15)   x̂' = Â x̂ + B̂ u,   ε = v − x̂ (3.16)
//   adaptive laws (3.25)    Â' = Γ₁ ε x̂ᵀ,      B̂' = Γ₂ ε uᵀ   (Γ₁, Γ₂ diagonal: row i by Γ_i)
//   control law (4.5)       u = −B̂⁻¹ Â v + K_d e_v + J⁻¹ K_p e_s + J⁻¹ K_I ∫e_s
//   stabilizer (4.2)        f = u + K_s v, K_s zero but for its (6,6) entry (yaw rate)
// About a trim (v₀, f₀) (MiacOptions::trim_*, the paddle loop's default) v, x̂ and u above are
// the deviations v − v₀, u − f₀, and the law is u = f₀ − B̂⁻¹ Â (v − v₀) + PID.
// The parallel model is fed u as the paddles are asked to make it: after (2.26) (F_y → k F_y in
// M_z) and the allocation's limit on the yaw moment (allocation.hpp).
// Â₀, B̂₀ are the period averages of the linear model's A(t) top-left and B(t) top blocks, with
// the stabilizer folded in: Â₀ = Ā + B̄ K_s (4.2). u, the identified model's input, is the force
// without the stabilizer, since the identified plant is the augmented one (4.2).
//
// Between two updates the estimates are integrated over dt (RK4 substeps) with the measured v
// interpolated linearly from the previous update to this one and u held at the previous update's
// command (what the vehicle was given over the interval).
//
//   VehicleLinearization lin = linearize_straight_swim(parameters, {}, options);
//   MiacController miac(parameters, lin.model, miac_paddle_loop_options(lin.swim));
//   // MiacOptions{} is (4.5) as printed (absolute, all six rows, tuned Γ): it tumbles through
//   // the paddles (docs/controllers-miac.md).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "aqua/controllers/pid.hpp"
#include "aqua/params.hpp"
#include "aqua/straight_swim.hpp"
#include "floquet/model_file.hpp"
#include "floquet/status.hpp"

namespace aqua {

// The defaults of Γ₁ = Γ₂ (per velocity state u, v, w, p, q, r): tune_miac_gains() on the
// linearization at 0.5 m/s (docs/controllers-miac.md; a slow test re-tunes and compares).
Vector6 miac_default_adaptive_gains();

struct MiacOptions {
  // The PID part of (4.5): the gains retuned for this model (Table 4-2's are unstable through
  // the paddles, pid.hpp).
  PidGains pid = aqua_model_gains();
  // Feed the identification (3.15, 3.25) the force as the paddles realise it: (2.26) turns F_y
  // into yaw, M_z + k F_y, and drops F_y. false for the ideal-force loop, which applies f as is.
  bool lateral_force_to_yaw = true;
  Vector6 gamma_A = miac_default_adaptive_gains();  // Γ₁ diagonal, > 0
  Vector6 gamma_B = miac_default_adaptive_gains();  // Γ₂ diagonal, > 0
  // K_s,66 of (4.2) (N m s/rad, <= 0): f_N += K_s,66 r. 0: our averaged velocity model is
  // already stable (slowest eigenvalue −0.105 1/s, docs/controllers-miac.md).
  double yaw_stabilizer = 0.0;
  // Rows of (4.5)'s model-based term −B̂_top⁻¹ Â_top v (about the trim: −B̂⁻¹Â (v − v₀); f₀ is
  // added on every row) that are applied (1) or dropped (0). All six
  // is the thesis's law; through the paddles it cancels the fins' heave, roll and pitch damping,
  // which the paddles cannot give back fast enough, and the vehicle tumbles (docs).
  Vector6 cancelled_rows = Vector6::Ones();
  // The trim (v₀, f₀) the linear model was made about: the parallel model (3.15), the laws
  // (3.25) and the cancellation of (4.5) use v − v₀ and u − f₀, and the cancellation adds f₀:
  // u = f₀ − B̂⁻¹ Â (v − v₀) + PID. Zero (the default) is the thesis's absolute form, which on a
  // model linearized about a moving trim cancels B̂⁻¹Â v₀ ≠ f₀ (docs/controllers-miac.md).
  Vector6 trim_velocity = Vector6::Zero();
  Vector6 trim_force = Vector6::Zero();  // its F_y entry must be 0
  // Least number of RK4 substeps per update; more are taken when Γ x̂² or Γ u² demands it.
  int substeps = 10;
  bool is_valid(std::string* why) const;  // false with "gamma_A[3]: reason" in *why
};

// The MIAC for the loop through the paddles (docs/controllers-miac.md, "The paddle loop"): the
// thesis's (4.5) about the trim's mean velocity and surge force (v₀, f₀), with its model-based
// term applied on the surge row only and Γ₁ = Γ₂ = 0.01 × the tuned defaults. (4.5) on all six rows
// cancels the fins' heave, roll and pitch damping and the vehicle tumbles; with the surge row only
// and the tuned Γ the surge loop chatters. The identification (3.15, 3.25) still runs on all six
// rows, so Table 4-4's Â₄₄ and Â₅₅ are estimated as in the thesis.
MiacOptions miac_paddle_loop_options(const StraightSwim& trim);

// The identified model and the parallel model's state.
struct MiacEstimate {
  Vector6 x_hat = Vector6::Zero();  // x̂ of (3.15): an estimate of v − v₀ (v₀ = 0: of v)
  Matrix6 A_hat = Matrix6::Zero();
  Matrix6 B_hat = Matrix6::Zero();
};

// Integrates (3.15) and (3.25) over [0, dt]: v goes linearly from v_start to v_end, u is held.
// Takes at least min_substeps RK4 steps, more so that each step h has h·λ <= 1 with
// λ = 6 max|Â_ij| + sqrt(max Γ₁ ‖x̂‖² + max Γ₂ ‖u‖²) (the adaptation's frequency). Returns the
// steps taken.
int advance_estimate(MiacEstimate& estimate, const Vector6& v_start, const Vector6& v_end,
                     const Vector6& u, double dt, const Vector6& gamma_A, const Vector6& gamma_B,
                     int min_substeps);

// Â₀, B̂₀ of §4.1.3 from a 12-state, 6-input linear model (the harmonic-0 terms; A' of 4.2).
// Throws floquet::InputError("", "linear_model", …) for other shapes.
MiacEstimate miac_initial_model(const floquet::Model& linear_model, double yaw_stabilizer);

class MiacController final : public Controller {
 public:
  // Throws floquet::InputError for bad options, a linear model of the wrong shape, a B̄ that is
  // not M⁻¹ of these parameters, or an A' = Ā + B̄ K_s that is not stable ((3.21) needs it).
  MiacController(const VehicleParameters& parameters, const floquet::Model& linear_model,
                 const MiacOptions& options);
  std::string name() const override { return "miac"; }
  ControllerState initial_state(const ControllerInput& first) const override;
  Vector6 update(const ControllerInput& input, double dt, ControllerState& state) const override;
  // "A_hat_11" … "A_hat_66" (the diagonal of Â, 1/s) and "epsilon_norm" (‖v − v₀ − x̂‖ at the
  // update).
  std::vector<std::string> diagnostic_names() const override;
  std::vector<double> diagnostics(const ControllerState& state) const override;

  // The estimates held in a state of this controller.
  MiacEstimate estimate(const ControllerState& state) const;
  const MiacEstimate& initial_model() const { return initial_; }
  const MiacOptions& options() const { return options_; }
  // f as the paddles are asked to make it: after (2.26) (k F_y added to M_z, F_y dropped), the
  // yaw moment times the allocation's yaw_scale (its thrust floor, allocation.hpp).
  Vector6 realised(const Vector6& f, double yaw_scale = 1.0) const;

 private:
  MiacOptions options_;
  VehicleParameters parameters_;  // for (2.26) and the allocation's thrust floor
  MiacEstimate initial_;
  PidTerms pid_;
};

// ---- Offline tuning of Γ (§4.1.3, Fig. 4-3) ----

struct MiacTuningOptions {
  double duration = 40.0;  // length of each trial (s)
  double step = 0.005;     // the truth's RK4 step and the estimator's update interval (s)
  // Mean surge speed the input's constant surge force holds the linear model at (m/s).
  double speed = 0.5;
  // Input u_j = a_j sin(ω_j t) per DOF on top of the surge bias, a_j chosen so that DOF j alone
  // (v_j' = A'_jj v_j + B_jj u_j) would swing by velocity_amplitude_j at ω_j.
  Vector6 velocity_amplitude = (Vector6() << 0.1, 0.05, 0.05, 0.2, 0.2, 0.2).finished();
  // ω_j (rad/s), distinct and near each DOF's corner |A'_jj| of the 0.5 m/s model (0.42, 0.41,
  // 1.89, 31.1, 3.41, 1.80 1/s): far below it x_j and u_j are in phase and Â_jj and B̂_jj cannot
  // be told apart (measured: Â_44 did not move in 40 s with ω_4 = 1.7 rad/s).
  Vector6 frequency = (Vector6() << 0.5, 0.8, 2.0, 30.0, 3.5, 1.3).finished();
  // The parallel model starts with Â_ii = (1 − initial_error) A'_ii (B̂ = B, x̂ = v).
  double initial_error = 0.5;
  double max_overshoot = 0.05;  // of Â_ii past A'_ii, fraction of the initial error
  double gamma_ratio = 1.0;     // Γ₂ = gamma_ratio Γ₁
  double gamma_min = 1.0, gamma_max = 1e4;
  int grid_points = 13;  // log grid on [gamma_min, gamma_max] per DOF
  int golden_iterations = 20;
  int sweeps = 2;  // coordinate sweeps over the six DOF
  bool is_valid(std::string* why) const;
};

// One trial's figures per DOF i.
struct MiacTrial {
  // ∫ t ((Â_ii − A'_ii) / initial error)² dt × overshoot penalty (the quantity of Fig. 4-4)
  Vector6 cost = Vector6::Zero();
  Vector6 epsilon_itse = Vector6::Zero();   // ∫ t ε_i² dt, reported (monotone in Γ, see docs)
  Vector6 overshoot = Vector6::Zero();      // of Â_ii past A'_ii, fraction of the initial error
  Vector6 settling_time = Vector6::Zero();  // last exit of Â_ii from 2 % of the initial error (s)
};

// The trial of Fig. 4-3: the linear model v' = A v + B u (the truth, A = A' of 4.2) and the
// parallel model driven by the same predetermined input.
MiacTrial miac_tuning_trial(const Matrix6& A, const Matrix6& B, const Vector6& gamma_A,
                            const Vector6& gamma_B, const MiacTuningOptions& options);

struct MiacTuning : floquet::Outcome {
  Vector6 gamma_A = Vector6::Zero(), gamma_B = Vector6::Zero();
  MiacTrial trial;  // at the result
  int trials = 0;
  // "converged: Γ (…), cost …, settling …, 412 trials"
  std::string brief_report() const;
};

// Per-DOF coordinate search: a log grid, then golden section on log Γ between the best grid
// point's neighbours, `sweeps` times. Deterministic. Throws InputError for bad options.
MiacTuning tune_miac_gains(const Matrix6& A, const Matrix6& B, const MiacTuningOptions& options);

// The minimiser of f on [lo, hi] (lo > 0) over log x: the best of `grid_points` log-spaced
// points, then golden section between its neighbours. Sets *evaluations when not null.
double minimize_on_log_interval(const std::function<double(double)>& f, double lo, double hi,
                                int grid_points, int golden_iterations, int* evaluations);

}  // namespace aqua
