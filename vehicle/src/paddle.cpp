#include "aqua/paddle.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "floquet/errors.hpp"
#include "floquet/linalg/gauss_legendre.hpp"
#include "floquet/status.hpp"

namespace aqua {

bool PaddleModelOptions::is_valid(std::string* why) const {
  return floquet::OptionsCheck(why)
      .require(flexible_passes >= 1, "flexible_passes", "must be >= 1")
      .require(quadrature != PaddleQuadrature::gauss_legendre ||
                   (gauss_points >= 1 && gauss_points <= 200),
               "gauss_points", "must be between 1 and 200")
      .ok();
}

PaddleModel::PaddleModel(const PaddleParameters& paddle, double rho,
                         const PaddleModelOptions& options)
    : paddle_(paddle), options_(options) {
  if (!(paddle.length > 0.0) || !(paddle.w1 > 0.0) || !(paddle.w2 > 0.0) || paddle.n_elements < 1 ||
      paddle.n_rigid < 0 || paddle.n_rigid > paddle.n_elements || !(rho > 0.0))
    throw floquet::InputError("", "paddle", "invalid paddle geometry");
  floquet::require_valid(options);
  const double l = paddle.length;
  const double strip = l / paddle.n_elements;
  const auto width = [&](double x) { return paddle.w1 + (paddle.w2 - paddle.w1) * x / l; };
  x_rigid_end_ = strip * paddle.n_rigid;
  if (options.quadrature == PaddleQuadrature::gauss_legendre && paddle.n_rigid > 0) {
    std::vector<double> nodes, weights;
    floquet::linalg::gauss_legendre(options.gauss_points, 0.0, x_rigid_end_, nodes, weights);
    for (std::size_t j = 0; j < nodes.size(); ++j)
      stations_.push_back({nodes[j], 0.5 * rho * width(nodes[j]) * weights[j], false});
  } else {
    for (int k = 0; k < paddle.n_rigid; ++k) {
      const double x = (k + 0.5) * strip;
      stations_.push_back({x, 0.5 * rho * width(x) * strip, false});
    }
  }
  first_flexible_ = stations_.size();
  for (int k = paddle.n_rigid; k < paddle.n_elements; ++k) {
    const double x = (k + 0.5) * strip;
    stations_.push_back({x, 0.5 * rho * width(x) * strip, true});
  }
}

double PaddleModel::inflow_velocity(double period) const {
  const PaddleParameters& p = paddle_;
  const double reference = 0.5;  // s; (2.20) is ∝ 1/P, so n = 1 gives (2.20) for any reference
  return p.inflow_factor * 4.0 * p.length * (p.w1 + 2.0 * p.w2) /
         (3.0 * reference * (p.w1 + p.w2)) * std::pow(reference / period, p.inflow_period_exponent);
}

namespace {

// Force of one strip, F = ½ρS [2 C_Lmax U a n + (C_Dmax − 2 C_Lmax) a² W / U] with a = W·n: the
// lift C_Lmax sin 2α ⊥ W towards the pressure side plus the drag C_Dmax sin²α ∥ W, written so
// that it is smooth in W (no sign switch when the flow crosses the plate).
struct StripForce {
  double fx = 0.0, fz = 0.0;    // N
  double dfx = 0.0, dfz = 0.0;  // derivative along the direction e given (N per m/s)
};

inline StripForce strip_force(double c, double CL, double CD, double wx, double wz, double nx,
                              double nz, double ex, double ez) {
  StripForce s;
  const double U2 = wx * wx + wz * wz;
  if (!(U2 > 1e-300)) return s;
  const double U = std::sqrt(U2);
  const double inverse_U = 1.0 / U;
  const double a = wx * nx + wz * nz;
  const double lift = 2.0 * CL * U * a;
  const double k = (CD - 2.0 * CL) * a * a * inverse_U;
  s.fx = c * (lift * nx + k * wx);
  s.fz = c * (lift * nz + k * wz);
  const double we = wx * ex + wz * ez;  // W·e
  const double ne = nx * ex + nz * ez;  // n·e
  const double dlift = 2.0 * CL * (a * we * inverse_U + U * ne);
  const double dk = (CD - 2.0 * CL) * a * inverse_U * (2.0 * ne - a * we * inverse_U * inverse_U);
  s.dfx = c * (dlift * nx + k * ex + dk * wx);
  s.dfz = c * (dlift * nz + k * ez + dk * wz);
  return s;
}

// The geometry and flow of one load evaluation: everything a strip's force depends on except the
// strip itself.
struct LoadFrame {
  double CL, CD;
  double st, ct;  // sin, cos of the paddle angle θ
  double dx, dz;  // hip → tip
  double nx, nz;  // ∂d/∂θ: the rigid line's normal, bending positive along it
  double hx, hz;  // water velocity relative to the hip
  double omega;   // rotation rate of the paddle in the water (rad/s)

  // Strip at ρ = x d from the hip; rotation at rate Ω moves it by Ω (ρz, −ρx), so the water
  // passes it at W = h − Ω (ρz, −ρx) and ∂W/∂θ̇ = (−ρz, ρx).
  StripForce strip(double x, double half_rho_area, double px, double pz) const {
    const double rx = x * dx, rz = x * dz;
    const double wx = hx - omega * rz, wz = hz + omega * rx;
    return strip_force(half_rho_area, CL, CD, wx, wz, px, pz, -rz, rx);
  }

  // The load normal to the rigid line only (for the bending of an earlier pass; no derivatives).
  double normal_load(double x, double half_rho_area, double px, double pz) const {
    const double rx = x * dx, rz = x * dz;
    const double wx = hx - omega * rz, wz = hz + omega * rx;
    const double U2 = wx * wx + wz * wz;
    if (!(U2 > 1e-300)) return 0.0;
    const double U = std::sqrt(U2);
    const double a = wx * px + wz * pz;
    const double lift = 2.0 * CL * U * a, k = (CD - 2.0 * CL) * a * a / U;
    return half_rho_area * ((lift * px + k * wx) * nx + (lift * pz + k * wz) * nz);
  }

  // The strip's normal turned by ζ; ζ is tiny (< 1°), where these series are exact to rounding
  // and much cheaper than sin/cos.
  void turned_normal(double z, double& px, double& pz) const {
    double cz, sz;
    if (std::abs(z) < 1e-2) {
      const double z2 = z * z;
      cz = 1.0 - z2 * (0.5 - z2 * (1.0 / 24 - z2 / 720));
      sz = z * (1.0 - z2 * (1.0 / 6 - z2 * (1.0 / 120 - z2 / 5040)));
    } else {
      cz = std::cos(z), sz = std::sin(z);
    }
    px = -(ct * cz - st * sz), pz = st * cz + ct * sz;
  }
};

// Force, hip moment and their rate derivatives summed over strips.
struct LoadSum {
  double fx = 0.0, fz = 0.0, moment = 0.0, dfx = 0.0, dfz = 0.0, dmoment = 0.0;
  void add(const LoadFrame& frame, double x, const StripForce& f) {
    const double rx = x * frame.dx, rz = x * frame.dz;
    fx += f.fx, fz += f.fz, moment += rz * f.fx - rx * f.fz;
    dfx += f.dfx, dfz += f.dfz, dmoment += rz * f.dfx - rx * f.dfz;
  }
};

}  // namespace

PaddleLoad PaddleModel::load(double offset, double angle, double angle_rate,
                             const PaddleFlow& flow) const {
  return load(Angles{std::sin(offset), std::cos(offset), std::sin(angle), std::cos(angle)},
              angle_rate, flow);
}

// Slope of the cantilever clamped at x₉₀ under the outboard normal loads H of the previous pass,
// EI y'' = Σ_{n outboard} H_n (x_n − x) (erratum 1), at every flexible strip.
void PaddleModel::bending_slopes(const double* H, double* zeta) const {
  const std::size_t flexible = stations_.size() - first_flexible_;
  const double x0 = x_rigid_end_;
  for (std::size_t i = 0; i < flexible; ++i) {
    const double xi = stations_[first_flexible_ + i].x;
    double slope = 0.0;
    for (std::size_t j = 0; j < flexible; ++j) {
      const double xn = stations_[first_flexible_ + j].x;
      const double reach = std::min(xi, xn);
      slope += H[j] * 0.5 * ((xn - x0) * (xn - x0) - (xn - reach) * (xn - reach));
    }
    zeta[i] = slope / paddle_.EI;
  }
}

PaddleLoad PaddleModel::load(const Angles& angles, double angle_rate,
                             const PaddleFlow& flow) const {
  const double sl = angles.sin_offset, cl = angles.cos_offset;
  const double st = angles.sin_angle, ct = angles.cos_angle;
  // Water velocity relative to the hip: inflow along −t̂ minus the hip's own velocity (in the
  // thesis's flow model only its component along the thrust line t̂ = (sin λ, cos λ), 2.28).
  Eigen::Vector2d hip = flow.hip_velocity;
  if (options_.hip_flow == HipFlow::axial)
    hip = (hip[0] * sl + hip[1] * cl) * Eigen::Vector2d(sl, cl);
  const LoadFrame frame{paddle_.CLmax,
                        paddle_.CDmax,
                        st,
                        ct,
                        -st,
                        -ct,
                        -ct,
                        st,
                        -flow.inflow * sl - hip[0],
                        -flow.inflow * cl - hip[1],
                        flow.body_pitch_rate + angle_rate};
  PaddleLoad out;
  LoadSum sum;
  for (std::size_t k = 0; k < first_flexible_; ++k)
    sum.add(frame, stations_[k].x,
            frame.strip(stations_[k].x, stations_[k].half_rho_area, frame.nx, frame.nz));

  // The flexible tip: each pass bends it by the previous pass's normal loads; only the last pass
  // adds its forces.
  const std::size_t flexible = stations_.size() - first_flexible_;
  const int passes = flexible > 0 ? options_.flexible_passes : 0;
  double small[2][128];
  std::vector<double> large[2];
  double* H = small[0];  // normal loads of the previous pass
  double* zeta = small[1];
  if (flexible > 128) {
    large[0].assign(flexible, 0.0), large[1].assign(flexible, 0.0);
    H = large[0].data(), zeta = large[1].data();
  }
  for (int pass = 0; pass < passes; ++pass) {
    const bool last = pass + 1 == passes;
    if (pass > 0) bending_slopes(H, zeta);
    for (std::size_t j = 0; j < flexible; ++j) {
      const Station& station = stations_[first_flexible_ + j];
      double px = frame.nx, pz = frame.nz;
      if (pass > 0) {
        frame.turned_normal(zeta[j], px, pz);
        if (last) out.tip_deflection = std::max(out.tip_deflection, std::abs(zeta[j]));
      }
      if (last)
        sum.add(frame, station.x, frame.strip(station.x, station.half_rho_area, px, pz));
      else
        H[j] = frame.normal_load(station.x, station.half_rho_area, px, pz);
    }
  }
  out.force = {sum.fx, sum.fz};
  out.hip_moment = sum.moment;
  out.force_rate_derivative = {sum.dfx, sum.dfz};
  out.hip_moment_rate_derivative = sum.dmoment;
  out.thrust = sum.fx * sl + sum.fz * cl;
  out.side_force = sum.fx * cl - sum.fz * sl;
  return out;
}

MotorSolution PaddleModel::solve_motor(double offset, double angle, double commanded_angle,
                                       double commanded_rate, const PaddleFlow& flow) const {
  const double kd = paddle_.motor_kd, kp = paddle_.motor_kp;
  const double drive = kd * commanded_rate + kp * (commanded_angle - angle);
  // g(θ̇) = drive − k_d θ̇ + M(θ̇) = 0 with g' = −k_d + M' < 0 (the water resists the stroke);
  // |M'| ≪ k_d, so Newton's method from the unloaded rate takes two evaluations. The last, tiny
  // step (|δ| ≤ 1e-5) is applied to the load to first order; with the bending held fixed in the
  // derivative this leaves a torque imbalance of ~1e-8 N m.
  MotorSolution s;
  const Angles angles{std::sin(offset), std::cos(offset), std::sin(angle), std::cos(angle)};
  double rate = drive / kd;
  for (int iteration = 1; iteration <= 60; ++iteration) {
    s.load = load(angles, rate, flow);
    const double g = drive - kd * rate + s.load.hip_moment;
    double slope = -kd + s.load.hip_moment_rate_derivative;
    if (!(slope < -0.05 * kd)) slope = -kd;  // keep the step bounded if M' were ever positive
    const double step = -g / slope;
    s.iterations = iteration;
    if (!std::isfinite(step))
      throw floquet::NumericalError("paddle motor loop: non-finite paddle rate");
    if (std::abs(step) <= 1e-5 * (1.0 + std::abs(rate))) {
      rate += step;
      PaddleLoad& l = s.load;
      l.force += step * l.force_rate_derivative;
      l.hip_moment += step * l.hip_moment_rate_derivative;
      const double sl = angles.sin_offset, cl = angles.cos_offset;
      l.thrust = l.force[0] * sl + l.force[1] * cl;
      l.side_force = l.force[0] * cl - l.force[1] * sl;
      s.rate = rate;
      s.torque = kd * (commanded_rate - rate) + kp * (commanded_angle - angle);
      return s;
    }
    rate += step;
  }
  throw floquet::NumericalError("paddle motor loop: Newton's method did not converge in 60 steps");
}

}  // namespace aqua
