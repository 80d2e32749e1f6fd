#include "reference_table.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "aqua/body.hpp"
#include "floquet/errors.hpp"

namespace aqua::detail {
namespace {

using Columns = Eigen::Matrix<double, 6, Eigen::Dynamic>;

// The tabulated motion at the grid points.
struct ReferenceTable {
  double step = 0.0, duration = 0.0;
  Columns position, velocity, acceleration;

  Reference at(double t) const;
  Reference coasting(double t) const;
};

Reference ReferenceTable::at(double t) const {
  if (t >= duration) return coasting(t);
  const Eigen::Index cells = acceleration.cols() - 1;
  const double s = std::max(t, 0.0) / step;
  const Eigen::Index k = std::min<Eigen::Index>(static_cast<Eigen::Index>(s), cells - 1);
  const double w = std::min(s - static_cast<double>(k), 1.0);
  Reference r;
  r.position = (1.0 - w) * position.col(k) + w * position.col(k + 1);
  r.velocity = (1.0 - w) * velocity.col(k) + w * velocity.col(k + 1);
  r.acceleration = (1.0 - w) * acceleration.col(k) + w * acceleration.col(k + 1);
  return r;
}

// After the end: linear velocity and attitude held, the position moving on along them.
Reference ReferenceTable::coasting(double t) const {
  const Eigen::Index last = position.cols() - 1;
  Reference r;
  r.position = position.col(last);
  r.velocity.head<3>() = velocity.col(last).head<3>();
  const Vector6 end = r.position;
  r.position.head<3>() +=
      linear_velocity_transform(end[3], end[4], end[5]) * r.velocity.head<3>() * (t - duration);
  return r;
}

// What the definition prescribes at one instant: ν_d and the given entries of s_d.
struct Prescribed {
  Vector6 velocity, position;
};

Prescribed prescribed_at(const ReferenceDefinition& d, double t) {
  return {d.velocity(t), d.position ? d.position(t) : Vector6::Zero()};
}

// s_d: the integrated entries from `integrated`, the prescribed ones from `given`.
Vector6 merged_position(const ReferenceDefinition& d, const Prescribed& given,
                        const Vector6& integrated) {
  Vector6 s = integrated;
  for (int i = 0; i < 6; ++i)
    if (d.prescribed[i]) s[i] = given.position[i];
  return s;
}

// One classical Runge–Kutta step of ṡ = J(η₂) ν_d(t) for the integrated entries, from `start`
// over h to `end` (the prescribed motion at t, t + h/2 and t + h).
Vector6 runge_kutta_step(const ReferenceDefinition& d, const Prescribed& start,
                         const Prescribed& middle, const Prescribed& end, double h,
                         const Vector6& s) {
  const auto rate = [&](const Prescribed& p, const Vector6& x) {
    return kinematics(merged_position(d, p, x), p.velocity);
  };
  const Vector6 k1 = rate(start, s);
  const Vector6 k2 = rate(middle, s + 0.5 * h * k1);
  const Vector6 k3 = rate(middle, s + 0.5 * h * k2);
  const Vector6 k4 = rate(end, s + h * k3);
  return s + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

}  // namespace

Eigen::Vector3d body_rates(const Eigen::Vector3d& angles, const Eigen::Vector3d& rates) {
  const double sf = std::sin(angles[0]), cf = std::cos(angles[0]);
  const double st = std::sin(angles[1]), ct = std::cos(angles[1]);
  return {rates[0] - rates[2] * st, rates[1] * cf + rates[2] * sf * ct,
          -rates[1] * sf + rates[2] * cf * ct};
}

double reference_grid_step(double duration) {
  return std::max(1e-3, duration / 1e5);
}

std::function<Reference(double t)> tabulate_reference(const ReferenceDefinition& d) {
  if (!(d.duration > 0.0) || !std::isfinite(d.duration))
    throw floquet::InputError("", "duration", "a reference needs a finite duration > 0 s");
  const Eigen::Index cells = std::max<Eigen::Index>(
      1, static_cast<Eigen::Index>(std::ceil(d.duration / reference_grid_step(d.duration) - 1e-9)));
  auto table = std::make_shared<ReferenceTable>();
  table->duration = d.duration;
  table->step = d.duration / static_cast<double>(cells);
  table->position.resize(6, cells + 1);
  table->velocity.resize(6, cells + 1);
  table->acceleration.resize(6, cells + 1);
  const double h = table->step;
  Vector6 s = d.initial_position;
  Prescribed now = prescribed_at(d, 0.0);
  for (Eigen::Index k = 0; k <= cells; ++k) {
    const double t = static_cast<double>(k) * h;
    table->position.col(k) = merged_position(d, now, s);
    table->velocity.col(k) = now.velocity;
    table->acceleration.col(k) = d.acceleration(t);
    if (k == cells) break;
    const Prescribed next = prescribed_at(d, static_cast<double>(k + 1) * h);
    s = runge_kutta_step(d, now, prescribed_at(d, t + 0.5 * h), next, h, s);
    now = next;
  }
  if (!table->position.allFinite() || !table->velocity.allFinite() ||
      !table->acceleration.allFinite())
    throw floquet::NumericalError("reference: the tabulated motion is not finite");
  return [table](double t) { return table->at(t); };
}

}  // namespace aqua::detail
