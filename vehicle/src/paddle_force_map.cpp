#include "aqua/paddle_force_map.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <thread>

#include "floquet/constants.hpp"
#include "floquet/errors.hpp"
#include "floquet/status.hpp"

namespace aqua {

bool PaddleForceMapOptions::is_valid(std::string* why) const {
  return floquet::OptionsCheck(why)
      .require(amplitude_nodes >= 4, "amplitude_nodes", "must be at least 4")
      .require(offset_nodes >= 8, "offset_nodes", "must be at least 8")
      .require(speed_nodes >= 4, "speed_nodes", "must be at least 4")
      .require(std::isfinite(amplitude_min) && amplitude_min > 0.0, "amplitude_min",
               "must be > 0 (rad)")
      .require(std::isfinite(speed_min) && std::isfinite(speed_max) && speed_min < speed_max,
               "speed_min", "must be finite and below speed_max (m/s)")
      .require(std::isfinite(period) && period >= 0.0, "period", "must be >= 0 (s; 0: P0)")
      .require(threads >= 0, "threads", "must be >= 0")
      .nested(paddle, "paddle")
      .ok();
}

namespace {

// Up to four (node, weight) pairs of a uniform Catmull–Rom cubic at s (in node units), with the
// weights' derivatives d/ds; the missing neighbours past an end are linear extrapolations, folded
// into the end nodes' weights.
struct Stencil {
  std::array<int, 4> node{};
  std::array<double, 4> weight{};
  std::array<double, 4> slope{};  // d weight / ds; zero where s was clamped to the table
};

std::array<double, 4> catmull_rom(double t) {
  const double t2 = t * t, t3 = t2 * t;
  return {0.5 * (-t3 + 2 * t2 - t), 0.5 * (3 * t3 - 5 * t2 + 2), 0.5 * (-3 * t3 + 4 * t2 + t),
          0.5 * (t3 - t2)};
}

std::array<double, 4> catmull_rom_slope(double t) {
  const double t2 = t * t;
  return {0.5 * (-3 * t2 + 4 * t - 1), 0.5 * (9 * t2 - 10 * t), 0.5 * (-9 * t2 + 8 * t + 1),
          0.5 * (3 * t2 - 2 * t)};
}

// Folds an extrapolated neighbour's weight into the end nodes: v₋₁ = 2 v₀ − v₁ and
// v_n = 2 v_{n−1} − v_{n−2}.
void fold_ends(std::array<double, 4>& w, bool low, bool high) {
  if (low) w[1] += 2 * w[0], w[2] -= w[0], w[0] = 0.0;
  if (high) w[2] += 2 * w[3], w[1] -= w[3], w[3] = 0.0;
}

Stencil clamped_stencil(double s, int n) {
  const bool clamped = !(s >= 0.0 && s <= n - 1);
  s = std::clamp(s, 0.0, static_cast<double>(n - 1));
  const int i = std::min(static_cast<int>(std::floor(s)), n - 2);
  Stencil st;
  st.weight = catmull_rom(s - i);
  if (!clamped) st.slope = catmull_rom_slope(s - i);
  for (int k = 0; k < 4; ++k)
    st.node[k] = i - 1 + k;
  const bool low = i == 0;       // node i − 1 would be −1
  const bool high = i + 2 == n;  // node i + 2 would be n
  fold_ends(st.weight, low, high);
  fold_ends(st.slope, low, high);
  if (low) st.node[0] = st.node[1];
  if (high) st.node[3] = st.node[2];
  return st;
}

// The stencil of x on a table of n nodes spread evenly over [lo, hi], x clamped to it.
Stencil table_stencil(double x, double lo, double hi, int n) {
  return clamped_stencil((x - lo) / (hi - lo) * (n - 1), n);
}

Stencil periodic_stencil(double s, int n) {
  const double base = std::floor(s);
  Stencil st;
  st.weight = catmull_rom(s - base);
  st.slope = catmull_rom_slope(s - base);
  const int i = static_cast<int>(base);
  for (int k = 0; k < 4; ++k)
    st.node[k] = ((i - 1 + k) % n + n) % n;
  return st;
}

double wrapped(double angle) {
  double a = std::remainder(angle, 2.0 * floquet::pi);
  if (a <= -floquet::pi) a += 2.0 * floquet::pi;
  return a;
}

}  // namespace

PaddleForceMap::PaddleForceMap(const VehicleParameters& parameters,
                               const PaddleForceMapOptions& options) {
  floquet::require_valid(options);
  n_amplitude_ = options.amplitude_nodes, n_offset_ = options.offset_nodes;
  n_speed_ = options.speed_nodes;
  amplitude_min_ = options.amplitude_min, amplitude_max_ = parameters.limits.amplitude_max;
  speed_min_ = options.speed_min, speed_max_ = options.speed_max;
  period_ = options.period > 0.0 ? options.period : parameters.gait.P0;
  preferred_amplitude_ = parameters.gait.A0;
  if (amplitude_min_ >= amplitude_max_)
    throw floquet::InputError("", "amplitude_min", "must be below the amplitude limit");
  forces_.assign(static_cast<std::size_t>(n_amplitude_) * n_offset_ * n_speed_,
                 Eigen::Vector2d::Zero());
  const double seen = 1.0 - parameters.paddle.wake_fraction;
  const auto compute = [&](std::size_t index) {
    const int k_a = static_cast<int>(index % n_amplitude_);
    const int k_o = static_cast<int>((index / n_amplitude_) % n_offset_);
    const int k_u = static_cast<int>(index / (static_cast<std::size_t>(n_amplitude_) * n_offset_));
    const double A = amplitude_min_ + (amplitude_max_ - amplitude_min_) * k_a / (n_amplitude_ - 1);
    const double lambda = 2.0 * floquet::pi * k_o / n_offset_;
    const double U = speed_min_ + (speed_max_ - speed_min_) * k_u / (n_speed_ - 1);
    forces_[index] =
        single_paddle_steady_state(parameters, A, period_, lambda, {seen * U, 0.0}, options.paddle)
            .mean_force;
  };
  // Each node is independent: any split over threads gives the same table.
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const unsigned count = options.threads > 0 ? static_cast<unsigned>(options.threads) : hardware;
  std::vector<std::exception_ptr> failures(count);
  {
    // jthreads join when the pool goes out of scope, also when starting one more thread throws
    // (std::system_error when the address space is exhausted), which std::thread would turn into
    // std::terminate.
    std::vector<std::jthread> workers;
    for (unsigned w = 0; w < count; ++w)
      workers.emplace_back([&, w] {
        try {
          for (std::size_t i = w; i < forces_.size(); i += count)
            compute(i);
        } catch (...) {
          failures[w] = std::current_exception();
        }
      });
  }
  for (const std::exception_ptr& e : failures)
    if (e) std::rethrow_exception(e);
}

Eigen::Vector2d PaddleForceMap::node(int k_amplitude, int k_offset, int k_speed) const {
  return forces_[(static_cast<std::size_t>(k_speed) * n_offset_ + k_offset) * n_amplitude_ +
                 k_amplitude];
}

Eigen::Vector2d PaddleForceMap::mean_force(double amplitude, double offset,
                                           double forward_speed) const {
  const Stencil a = table_stencil(amplitude, amplitude_min_, amplitude_max_, n_amplitude_);
  const Stencil o = periodic_stencil(offset / (2.0 * floquet::pi) * n_offset_, n_offset_);
  const Stencil u = table_stencil(forward_speed, speed_min_, speed_max_, n_speed_);
  Eigen::Vector2d f = Eigen::Vector2d::Zero();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const double wij = u.weight[i] * o.weight[j];
      if (wij == 0.0) continue;
      for (int k = 0; k < 4; ++k)
        if (a.weight[k] != 0.0) f += wij * a.weight[k] * node(a.node[k], o.node[j], u.node[i]);
    }
  return f;
}

// The table at one forward speed U, F(A_k, λ_j, U) at every amplitude and offset node: the speed
// interpolation done once for all the evaluations of one solve.
class PaddleForceMap::SpeedSlice {
 public:
  SpeedSlice(const PaddleForceMap& map, double forward_speed)
      : map_(map), forces_(static_cast<std::size_t>(map.n_amplitude_) * map.n_offset_) {
    const Stencil u = table_stencil(forward_speed, map.speed_min_, map.speed_max_, map.n_speed_);
    for (int k_o = 0; k_o < map.n_offset_; ++k_o)
      for (int k_a = 0; k_a < map.n_amplitude_; ++k_a) {
        Eigen::Vector2d f = Eigen::Vector2d::Zero();
        for (int i = 0; i < 4; ++i)
          if (u.weight[i] != 0.0) f += u.weight[i] * map.node(k_a, k_o, u.node[i]);
        forces_[static_cast<std::size_t>(k_o) * map.n_amplitude_ + k_a] = f;
      }
  }

  // The offset's stencil, for evaluations at one offset and several amplitudes.
  Stencil offset_stencil(double offset) const {
    return periodic_stencil(offset / (2.0 * floquet::pi) * map_.n_offset_, map_.n_offset_);
  }

  // F at amplitude node k_a.
  Eigen::Vector2d at_node(int k_amplitude, const Stencil& o) const {
    Eigen::Vector2d f = Eigen::Vector2d::Zero();
    for (int j = 0; j < 4; ++j)
      if (o.weight[j] != 0.0) f += o.weight[j] * node(k_amplitude, o.node[j]);
    return f;
  }

  // F(A, λ) at this speed, A clamped to the table, and its Jacobian ∂F/∂(A, λ) when `jacobian`
  // is given (zero in A where A was clamped).
  Eigen::Vector2d operator()(double amplitude, double offset,
                             Eigen::Matrix2d* jacobian = nullptr) const {
    const double per_amplitude =
        (map_.n_amplitude_ - 1) / (map_.amplitude_max_ - map_.amplitude_min_);
    const Stencil a =
        clamped_stencil((amplitude - map_.amplitude_min_) * per_amplitude, map_.n_amplitude_);
    const Stencil o = offset_stencil(offset);
    Eigen::Vector2d f = Eigen::Vector2d::Zero(), df_da = f, df_dl = f;
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) {
        const Eigen::Vector2d& v = node(a.node[k], o.node[j]);
        f += o.weight[j] * a.weight[k] * v;
        if (jacobian) df_da += o.weight[j] * a.slope[k] * v, df_dl += o.slope[j] * a.weight[k] * v;
      }
    if (jacobian) {
      jacobian->col(0) = df_da * per_amplitude;
      jacobian->col(1) = df_dl * (map_.n_offset_ / (2.0 * floquet::pi));
    }
    return f;
  }

 private:
  const Eigen::Vector2d& node(int k_amplitude, int k_offset) const {
    return forces_[static_cast<std::size_t>(k_offset) * map_.n_amplitude_ + k_amplitude];
  }

  const PaddleForceMap& map_;
  std::vector<Eigen::Vector2d> forces_;  // index k_offset · n_amplitude + k_amplitude
};

PaddleForceMap::SpeedSlice PaddleForceMap::slice(double forward_speed) const {
  return SpeedSlice(*this, forward_speed);
}

PaddleForceSolution PaddleForceMap::refine(const SpeedSlice& slice, const Eigen::Vector2d& force,
                                           double amplitude, double offset, double ceiling) const {
  // Levenberg–Marquardt on r(A, λ) = F(A, λ, U) − force, A kept within its limits, with the
  // interpolant's exact Jacobian.
  Eigen::Matrix2d J;
  Eigen::Vector2d r = slice(amplitude, offset, &J) - force;
  double mu = 1e-3;
  int iteration = 0;
  for (; iteration < 60 && r.norm() > 1e-9; ++iteration) {
    const Eigen::Matrix2d N = J.transpose() * J;
    const Eigen::Vector2d step =
        -(N + mu * Eigen::Matrix2d(N.diagonal().asDiagonal()) + 1e-12 * Eigen::Matrix2d::Identity())
             .ldlt()
             .solve(J.transpose() * r);
    const double A = std::clamp(amplitude + step[0], amplitude_min_, ceiling);
    const double l = offset + std::clamp(step[1], -0.3, 0.3);
    Eigen::Matrix2d J_trial;
    const Eigen::Vector2d trial = slice(A, l, &J_trial) - force;
    if (trial.norm() < r.norm()) {
      amplitude = A, offset = l, r = trial, J = J_trial, mu = std::max(mu * 0.3, 1e-9);
    } else {
      mu *= 10.0;
      if (mu > 1e8) break;
    }
  }
  PaddleForceSolution s;
  s.amplitude = amplitude;
  s.offset = wrapped(offset);
  s.achieved = r + force;
  s.residual = r.norm();
  s.iterations = iteration;
  // Within the table's own accuracy (~1e-2 N between nodes, measured): closer is not more real.
  s.reached = s.residual <= 1e-3 * (1.0 + force.norm());
  return s;
}

double PaddleForceMap::peak_amplitude(double forward_speed) const {
  return peak_amplitude(slice(forward_speed));
}

double PaddleForceMap::peak_amplitude(const SpeedSlice& slice) const {
  // The thrust at the cruise offset stops growing with the sweep at A_peak (beyond it the blade
  // stalls): solutions past it would ask for a wildly different stroke for the same force, and
  // jumping between the two branches from one update to the next unsettles the vehicle.
  const int n = 64;
  double best = -1e300, peak = amplitude_max_;
  for (int k = 0; k <= n; ++k) {
    const double A = amplitude_min_ + (amplitude_max_ - amplitude_min_) * k / n;
    const double thrust = slice(A, 0.5 * floquet::pi)[0];
    if (thrust > best) best = thrust, peak = A;
  }
  return peak;
}

PaddleForceSolution PaddleForceMap::solve(const Eigen::Vector2d& force,
                                          double forward_speed) const {
  if (!force.allFinite()) throw floquet::InputError("", "force", "must be finite (N)");
  if (!std::isfinite(forward_speed)) throw floquet::InputError("", "speed", "must be finite");
  // Several (A, λ) can give the same mean force (e.g. more sweep with more incidence). Starts:
  // the offset closest to the request (2° scan) and the cruise offset at every amplitude node, and
  // the thesis's reading (λ along the force). Among the solutions that reach the force the one
  // nearest the preferred amplitude A0 wins, which is (2.30) at the fixed period; else the closest
  // force. Solutions equally near A0 (a request so small that every one is at the smallest sweep,
  // where any offset gives almost no force) go to the offset nearest the cruise offset: otherwise
  // a zero request at rest took the first scan's λ = 166°, and the next update's swing of the
  // paddles back to 90° pushed the vehicle backwards (to −0.16 m/s in the first second).
  const double axial = std::atan2(force[0], force[1]);
  const SpeedSlice at_speed = slice(forward_speed);
  const double ceiling = peak_amplitude(at_speed);
  const int scan_offsets = 180;
  std::vector<Stencil> scan(scan_offsets);
  for (int j = 0; j < scan_offsets; ++j)
    scan[j] = at_speed.offset_stencil(2.0 * floquet::pi * j / scan_offsets);
  const Stencil axial_stencil = at_speed.offset_stencil(axial);
  std::vector<PaddleForceSolution> candidates;
  double best_axial = 1e300, a_axial = amplitude_min_;
  for (int k = 0; k < n_amplitude_; ++k) {
    const double A = amplitude_min_ + (amplitude_max_ - amplitude_min_) * k / (n_amplitude_ - 1);
    if (A > ceiling) break;
    // At speed the force turns fast with λ (~6 N/rad per paddle at 0.5 m/s): scan it finely
    // (every 2°), and also start from the cruise offset.
    double best = 1e300, l_best = 0.0;
    for (int j = 0; j < scan_offsets; ++j) {
      const double d = (at_speed.at_node(k, scan[j]) - force).squaredNorm();
      if (d < best) best = d, l_best = 2.0 * floquet::pi * j / scan_offsets;
    }
    candidates.push_back(refine(at_speed, force, A, l_best, ceiling));
    candidates.push_back(refine(at_speed, force, A, 0.5 * floquet::pi, ceiling));
    const double d = (at_speed.at_node(k, axial_stencil) - force).squaredNorm();
    if (d < best_axial) best_axial = d, a_axial = A;
  }
  candidates.push_back(refine(at_speed, force, a_axial, axial, ceiling));
  const auto better = [&](const PaddleForceSolution& a, const PaddleForceSolution& b) {
    if (a.reached != b.reached) return a.reached;
    if (!a.reached) return a.residual < b.residual;
    const double da = std::abs(a.amplitude - preferred_amplitude_);
    const double db = std::abs(b.amplitude - preferred_amplitude_);
    if (da != db) return da < db;
    return std::abs(wrapped(a.offset - 0.5 * floquet::pi)) <
           std::abs(wrapped(b.offset - 0.5 * floquet::pi));
  };
  PaddleForceSolution chosen = candidates.front();
  for (const PaddleForceSolution& c : candidates)
    if (better(c, chosen)) chosen = c;
  return chosen;
}

}  // namespace aqua
