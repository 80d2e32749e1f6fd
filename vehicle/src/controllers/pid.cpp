#include "aqua/controllers/pid.hpp"

#include <cmath>
#include <string>

#include "floquet/constants.hpp"
#include "floquet/errors.hpp"
#include "floquet/status.hpp"

namespace aqua {
namespace {

bool all_non_negative(const Vector6& v, const char* name, floquet::OptionsCheck& check) {
  for (int i = 0; i < 6; ++i)
    check.require(std::isfinite(v[i]) && v[i] >= 0.0,
                  std::string(name) + "[" + std::to_string(i) + "]",
                  "must be a finite number >= 0");
  return check.ok();
}

double wrapped(double angle) {
  double a = std::remainder(angle, 2.0 * floquet::pi);  // in [−π, π]
  if (a <= -floquet::pi) a += 2.0 * floquet::pi;
  return a;
}

}  // namespace

bool PidGains::is_valid(std::string* why) const {
  floquet::OptionsCheck check(why);
  all_non_negative(Kd, "Kd", check);
  all_non_negative(Kp, "Kp", check);
  all_non_negative(KI, "KI", check);
  return check.ok();
}

PidGains thesis_simulation_gains() {
  PidGains g;
  g.Kd << 12, 12, 12, 1, 1, 0.35;
  g.Kp << 12, 12, 12, 4, 6, 0.35;
  g.KI << 1, 1, 6, 0.5, 1, 0.35;
  return g;
}

PidGains aqua_model_gains() {
  PidGains g = thesis_simulation_gains();
  const Vector6 scale = (Vector6() << 1.0, 0.05, 0.02, 0.2, 0.2, 0.2).finished();
  g.Kd = g.Kd.cwiseProduct(scale);
  g.Kp = g.Kp.cwiseProduct(scale);
  g.KI = g.KI.cwiseProduct(scale);
  return g;
}

PidGains thesis_experiment_gains() {
  PidGains g;
  g.Kd << 0, 0, 0, 3, 3, 0.5;
  g.Kp << 0, 0, 0, 5, 6, 0.5;
  return g;
}

std::optional<PidGains> pid_gains_preset(const std::string& name) {
  if (name == "model") return aqua_model_gains();
  if (name == "simulation") return thesis_simulation_gains();
  if (name == "experiment") return thesis_experiment_gains();
  return std::nullopt;
}

std::string pid_gains_preset_names() {
  return "model, simulation, experiment";
}

Vector6 position_error(const Vector6& reference, const Vector6& eta) {
  Vector6 e = reference - eta;
  e[3] = wrapped(e[3]);
  e[5] = wrapped(e[5]);
  return e;
}

Matrix6 inertial_to_body(const Vector6& eta) {
  Matrix6 T = Matrix6::Identity();
  T.topLeftCorner<3, 3>() = linear_velocity_transform(eta[3], eta[4], eta[5]).transpose();
  return T;
}

PidTerms::PidTerms(const PidGains& gains) : gains_(gains) {
  std::string why;
  if (!gains.is_valid(&why)) throw floquet::InputError("", "pid gains", why);
}

void PidTerms::initialize(const ControllerInput& first, Eigen::VectorXd& state, int offset) const {
  state.segment<6>(offset).setZero();
  state.segment<6>(offset + 6) = position_error(first.reference.position, first.eta);
}

Vector6 PidTerms::force(const ControllerInput& input, double dt, Eigen::VectorXd& state,
                        int offset) const {
  const Vector6 e_s = position_error(input.reference.position, input.eta);
  const Vector6 e_v = input.reference.velocity - input.nu;
  // ∫ e_s dt by the trapezoidal rule over the last update interval.
  state.segment<6>(offset) += 0.5 * dt * (state.segment<6>(offset + 6) + e_s);
  state.segment<6>(offset + 6) = e_s;
  const Matrix6 to_body = inertial_to_body(input.eta);
  return gains_.Kd.cwiseProduct(e_v) + to_body * gains_.Kp.cwiseProduct(e_s) +
         to_body * gains_.KI.cwiseProduct(state.segment<6>(offset));
}

ControllerState PidController::initial_state(const ControllerInput& first) const {
  ControllerState s;
  s.values.setZero(PidTerms::state_size);
  terms_.initialize(first, s.values, 0);
  return s;
}

Vector6 PidController::update(const ControllerInput& input, double dt,
                              ControllerState& state) const {
  const Vector6 f = terms_.force(input, dt, state.values, 0);
  if (!f.allFinite() || !state.values.allFinite())
    throw floquet::NumericalError(
        "pid controller: the force is not finite at t = " + std::to_string(input.t) + " s");
  return f;
}

}  // namespace aqua
