#include "floquet/linearize.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "floquet/errors.hpp"
#include "floquet/exponents.hpp"
#include "floquet/linalg/eigen.hpp"
#include "floquet/model_file.hpp"
#include "test_support.hpp"

namespace {

using namespace floquet;
using floquet::testing::examples_dir;
constexpr double pi = std::numbers::pi;

// f(x, t) = A(t)(x − x*(t)) + N(x − x*(t)) + x*'(t): the orbit x* and the linearization A(t) are
// known exactly (N is purely quadratic, so its Jacobian vanishes on the orbit).
struct KnownOrbit {
  double P = 1.5;
  double w = 2.0 * pi / 1.5;
  PeriodicMatrix A;
  KnownOrbit() {
    Eigen::MatrixXd A0(3, 3), C1(3, 3), S1(3, 3), C2(3, 3);
    A0 << -1.0, 0.5, 0.0, -0.5, -1.2, 0.3, 0.1, 0.0, -0.8;
    C1 << 0.3, 0.0, 0.0, 0.0, 0.0, 0.2, 0.0, 0.1, 0.0;
    S1 << 0.0, -0.2, 0.0, 0.1, 0.0, 0.0, 0.0, 0.0, 0.25;
    C2 << 0.0, 0.0, 0.1, 0.0, -0.15, 0.0, 0.05, 0.0, 0.0;
    A = PeriodicMatrix::harmonic(P, A0, {{1, C1, S1}, {2, C2, Eigen::MatrixXd::Zero(3, 3)}});
  }
  Eigen::VectorXd orbit(double t) const {
    return Eigen::Vector3d(std::sin(w * t), 0.5 * std::cos(2 * w * t),
                           0.2 + 0.3 * std::sin(2 * w * t));
  }
  Eigen::VectorXd orbit_rate(double t) const {
    return Eigen::Vector3d(w * std::cos(w * t), -w * std::sin(2 * w * t),
                           0.6 * w * std::cos(2 * w * t));
  }
  NonlinearSystem system() const {
    NonlinearSystem s;
    s.period = P;
    s.states = 3;
    s.rhs = [this](const Eigen::VectorXd& x, const Eigen::VectorXd&, double t) {
      const Eigen::VectorXd e = x - orbit(t);
      const Eigen::Vector3d quadratic(e[0] * e[1], 0.5 * e[2] * e[2], -e[0] * e[0]);
      return Eigen::VectorXd(A(t) * e + quadratic + orbit_rate(t));
    };
    return s;
  }
};

TEST(Linearize, RecoversAKnownOrbitAndItsLinearization) {
  const KnownOrbit k;
  LinearizationOptions options;
  options.phases = 16;
  options.harmonics = 2;
  const Linearization r =
      linearize(k.system(), k.orbit(0.0) + Eigen::Vector3d(0.1, -0.05, 0.08), options);
  EXPECT_LT((r.steady_state.initial_state - k.orbit(0.0)).cwiseAbs().maxCoeff(), 1e-9);
  for (std::size_t i = 0; i < r.orbit.size(); ++i)
    EXPECT_LT((r.orbit[i] - k.orbit(r.phase_times[i])).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((r.A.constant_term() - k.A.constant_term()).cwiseAbs().maxCoeff(), 1e-7);
  ASSERT_EQ(r.A.harmonics().size(), 2u);
  for (int h = 0; h < 2; ++h) {
    EXPECT_LT((r.A.harmonics()[h].cos - k.A.harmonics()[h].cos).cwiseAbs().maxCoeff(), 1e-7);
    EXPECT_LT((r.A.harmonics()[h].sin - k.A.harmonics()[h].sin).cwiseAbs().maxCoeff(), 1e-7);
  }
  EXPECT_LT(r.aliasing_change, 1e-7);
  EXPECT_LT(r.A_fit_residual, 1e-7);
  EXPECT_TRUE(r.warnings.empty());
}

TEST(Linearize, AveragedPerturbationIsTheOneSidedFinitePerturbation) {
  // On the known orbit f = A e + N(e), N = (e0 e1, e2²/2, −e0²): a one-sided perturbation δ_j of
  // state j gives A(:, j) + N(δ_j e_j)/δ_j, i.e. A(2,0) − δ_0 and A(1,2) + δ_2/2, with
  // δ_j = 0.1 · mean_i |x*_j(t_i)| (thesis eqs. 2.35–2.36, 10 % of the nominal value).
  const KnownOrbit k;
  LinearizationOptions options;
  options.method = JacobianMethod::averaged_perturbation;
  options.phases = 16;
  options.harmonics = 2;
  const Linearization r = linearize(k.system(), k.orbit(0.0), options);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& x : r.orbit)
    mean += x.cwiseAbs() / 16.0;
  const Eigen::Vector3d delta = 0.1 * mean.cwiseMax(0.01);
  for (std::size_t i = 0; i < r.A_samples.size(); ++i) {
    const Eigen::MatrixXd exact = k.A(r.phase_times[i]);
    EXPECT_NEAR(r.A_samples[i](2, 0), exact(2, 0) - delta[0], 1e-9);
    EXPECT_NEAR(r.A_samples[i](1, 2), exact(1, 2) + 0.5 * delta[2], 1e-9);
    EXPECT_NEAR(r.A_samples[i](0, 0), exact(0, 0), 1e-9);  // N(δ e_0) has no first component
  }
  EXPECT_LT(r.aliasing_change, 1e-7);
}

TEST(Linearize, DrivenPendulumGivesTheMathieuEquation) {
  // θ'' + (g/l − (aΩ²/l) cos Ωt) sin θ = 0 with g/l = 1, aΩ²/l = 0.4, Ω = 2: linearized at θ = 0
  // it is x'' + (1 − 0.4 cos 2t) x = 0, the shipped mathieu-unstable model.
  NonlinearSystem s;
  s.period = pi;
  s.states = 2;
  s.rhs = [](const Eigen::VectorXd& x, const Eigen::VectorXd&, double t) {
    return Eigen::VectorXd(
        Eigen::Vector2d(x[1], -(1.0 - 0.4 * std::cos(2.0 * t)) * std::sin(x[0])));
  };
  LinearizationOptions options;
  options.phases = 12;
  options.harmonics = 2;
  const Linearization r = linearize(s, Eigen::Vector2d::Zero(), options);
  const Model mathieu = load_model(examples_dir() / "mathieu-unstable.yaml");
  const Eigen::VectorXcd a = poincare_exponents(r.A).exponents,
                         b = poincare_exponents(mathieu.A).exponents;
  ASSERT_EQ(a.size(), b.size());
  for (Eigen::Index i = 0; i < a.size(); ++i)
    EXPECT_LT(std::abs(a[i] - b[i]), 1e-9);
}

TEST(Linearize, ForcedDampedDuffingAgreesWithPlainIntegrationAndTheNonlinearMap) {
  // x'' + 0.2 x' + x + 0.5 x³ = 0.8 cos(1.2 t).
  NonlinearSystem s;
  s.period = 2.0 * pi / 1.2;
  s.states = 2;
  s.rhs = [](const Eigen::VectorXd& x, const Eigen::VectorXd&, double t) {
    return Eigen::VectorXd(Eigen::Vector2d(
        x[1], -0.2 * x[1] - x[0] - 0.5 * x[0] * x[0] * x[0] + 0.8 * std::cos(1.2 * t)));
  };
  LinearizationOptions options;
  options.phases = 64;
  options.harmonics = 20;
  const Linearization r = linearize(s, Eigen::Vector2d::Zero(), options);
  // A long plain integration settles on the same orbit.
  Eigen::VectorXd x = Eigen::Vector2d::Zero();
  for (int p = 0; p < 150; ++p)
    x = integrate_state(s, x, 0.0, s.period);
  EXPECT_LT((x - r.steady_state.initial_state).cwiseAbs().maxCoeff(), 1e-8);
  // The exponents of the linear model equal ln(eig)/P of the nonlinear period map's Jacobian.
  const Eigen::VectorXcd linear = poincare_exponents(r.A).exponents;
  const Eigen::VectorXcd theta = linalg::eigenvalues(r.steady_state.monodromy);
  const Eigen::VectorXcd map_exponents = theta.array().log() / s.period;
  EXPECT_LT(floquet::testing::largest_exponent_distance(map_exponents, linear, s.period), 1e-7);
  EXPECT_NEAR(linear[0].real() + linear[1].real(), -0.2, 1e-9);  // Liouville: the trace is −0.2
}

TEST(Linearize, DriftStatesAreExcludedFromTheShooting) {
  // A damped forced oscillator plus its integrated position: X' = x never returns to X(0).
  NonlinearSystem s;
  s.period = 2.0 * pi;
  s.states = 3;
  s.drift = {false, false, true};
  s.rhs = [](const Eigen::VectorXd& x, const Eigen::VectorXd&, double t) {
    return Eigen::VectorXd(Eigen::Vector3d(x[1], -0.5 * x[1] - x[0] + std::cos(t), 1.0 + x[0]));
  };
  const SteadyState r = periodic_steady_state(s, Eigen::Vector3d::Zero());
  EXPECT_TRUE(r.converged());
  EXPECT_EQ(r.initial_state[2], 0.0);
  // Without the drift flag the defect of X cannot vanish: the shooting reports failure.
  s.drift.clear();
  EXPECT_THROW(periodic_steady_state(s, Eigen::Vector3d::Zero()), NumericalError);
}

TEST(Linearize, BadInputIsReported) {
  NonlinearSystem s;
  s.period = 1.0;
  s.states = 1;
  s.rhs = [](const Eigen::VectorXd& x, const Eigen::VectorXd&, double) {
    return Eigen::VectorXd(-1.0 / x.array());
  };
  try {
    periodic_steady_state(s, Eigen::VectorXd::Zero(1));  // division by zero at the guess
    FAIL();
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("not finite"), std::string::npos) << e.what();
  }
  EXPECT_THROW(periodic_steady_state(s, Eigen::VectorXd::Zero(2)), InputError);  // wrong count
  s.period = -1.0;
  EXPECT_THROW(periodic_steady_state(s, Eigen::VectorXd::Ones(1)), InputError);
  s.period = 1.0;
  LinearizationOptions few;
  few.phases = 0;
  EXPECT_THROW(linearize(s, Eigen::VectorXd::Ones(1), few), InputError);
}

}  // namespace
