// The periodic Riccati solver and periodic LQR against problems with known solutions: LTI problems
// (the algebraic Riccati solution, computed here independently from the eigenvectors of the
// constant Hamiltonian) and LTI problems carried to LTP ones by an orthogonal periodic change of
// state z = P(t) x, whose solution is P X Pᵀ and whose closed loop has the LTI exponents.
#include <gtest/gtest.h>

#include "periodic_rotation.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "floquet/errors.hpp"
#include "floquet/periodic_riccati.hpp"

namespace {

using Eigen::MatrixXd;
using floquet::PeriodicMatrix;
using floquet::RiccatiProblem;

constexpr double kPi = 3.14159265358979323846;

// The stabilizing solution of AᵀX + XA − XBR⁻¹BᵀX + Q = 0 from the stable eigenvectors of the
// Hamiltonian (complex arithmetic, independent of the solver's real subspace iteration).
MatrixXd care(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R) {
  const Eigen::Index n = A.rows();
  MatrixXd H(2 * n, 2 * n);
  H << A, -B * R.inverse() * B.transpose(), -Q, -A.transpose();
  const Eigen::EigenSolver<MatrixXd> eig(H);
  Eigen::MatrixXcd U(2 * n, n);
  Eigen::Index col = 0;
  for (Eigen::Index i = 0; i < 2 * n; ++i)
    if (eig.eigenvalues()(i).real() < 0) U.col(col++) = eig.eigenvectors().col(i);
  EXPECT_EQ(col, n);
  const Eigen::MatrixXcd X = U.bottomRows(n) * U.topRows(n).inverse();
  return X.real();
}

std::vector<double> sorted_real_parts(const Eigen::VectorXcd& z) {
  std::vector<double> out;
  for (Eigen::Index i = 0; i < z.size(); ++i)
    out.push_back(z(i).real());
  std::sort(out.begin(), out.end());
  return out;
}

using Rotation = floquet::testing::PeriodicRotation;

// z = P x: A_p = P'Pᵀ + P A Pᵀ, B_p = P B, Q_p = P Q Pᵀ, R_p = R; then X_p = P X Pᵀ.
RiccatiProblem rotated(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R,
                       const Rotation& rot, double period) {
  const Eigen::Index n = A.rows(), m = B.cols();
  RiccatiProblem p;
  p.A = PeriodicMatrix::callable(period, n, n, [=](double t) {
    const MatrixXd P = rot.value(t, false);
    return MatrixXd(rot.value(t, true) * P.transpose() + P * A * P.transpose());
  });
  p.B = PeriodicMatrix::callable(period, n, m,
                                 [=](double t) { return MatrixXd(rot.value(t, false) * B); });
  p.Q = PeriodicMatrix::callable(period, n, n, [=](double t) {
    const MatrixXd P = rot.value(t, false);
    return MatrixXd(P * Q * P.transpose());
  });
  p.R = PeriodicMatrix::constant(period, R);
  return p;
}

// max_k ‖X(t_k) − P X_ref Pᵀ‖_F / ‖X_ref‖_F
double solution_error(const floquet::RiccatiResult& r, const MatrixXd& Xref, const Rotation& rot) {
  double worst = 0.0;
  for (std::size_t k = 0; k < r.X.size(); ++k) {
    const MatrixXd P = rot.value(r.grid[k], false);
    worst = std::max(worst, (r.X[k] - P * Xref * P.transpose()).norm());
  }
  return worst / Xref.norm();
}

struct Johansson {
  MatrixXd A{{1.0, 0.5}, {3.0, 5.0}}, B{{3.0}, {1.0}}, Q = MatrixXd::Identity(2, 2),
                                                       R = MatrixXd::Identity(1, 1);
  Rotation rot{MatrixXd::Identity(2, 2), {2.0}};
  RiccatiProblem problem() const { return rotated(A, B, Q, R, rot, kPi); }
};

TEST(PeriodicRiccati, ConstantProblemGivesTheAlgebraicSolution) {
  const Johansson j;
  RiccatiProblem p{PeriodicMatrix::constant(1.0, j.A), PeriodicMatrix::constant(1.0, j.B),
                   PeriodicMatrix::constant(1.0, j.Q), PeriodicMatrix::constant(1.0, j.R)};
  const floquet::RiccatiResult r = floquet::periodic_riccati(p);
  ASSERT_TRUE(r.converged()) << r.brief_report();
  const MatrixXd Xref = care(j.A, j.B, j.Q, j.R);
  for (const MatrixXd& X : r.X)
    EXPECT_LT((X - Xref).norm() / Xref.norm(), 1e-11);
  EXPECT_LT(r.residual, 1e-10) << r.brief_report();
}

TEST(PeriodicRiccati, JohanssonExampleOfPeriodicMatrixEquations) {
  const Johansson j;
  const MatrixXd Xref = care(j.A, j.B, j.Q, j.R);
  const floquet::LqrResult r = floquet::periodic_lqr(j.problem());
  ASSERT_TRUE(r.converged()) << r.brief_report();
  EXPECT_LT(solution_error(r.riccati, Xref, j.rot), 1e-8) << r.brief_report();
  const std::vector<double> exponents = sorted_real_parts(r.closed_loop.exponents);
  ASSERT_EQ(exponents.size(), 2u);
  EXPECT_NEAR(exponents[0], -5.4020790781, 1e-8);
  EXPECT_NEAR(exponents[1], -3.1332956507, 1e-8);
  // X(t) between the grid points, from the trigonometric interpolant.
  const PeriodicMatrix X = r.riccati.solution();
  for (double t : {0.1, 0.77, 2.0, 3.1}) {
    const MatrixXd P = j.rot.value(t, false);
    EXPECT_LT((X(t) - P * Xref * P.transpose()).norm() / Xref.norm(), 1e-8) << t;
  }
}

TEST(PeriodicRiccati, RotatedRandomProblemsUpToTwelveStates) {
  const double period = 2.0;
  for (const auto& [n, m] : std::vector<std::pair<int, int>>{{3, 1}, {6, 2}, {9, 3}, {12, 4}}) {
    SCOPED_TRACE(n);
    const auto c = floquet::testing::random_lqr_problem(n, m, 100u + unsigned(n), period);
    const MatrixXd Xref = care(c.A, c.B, c.Q, c.R);
    const MatrixXd closed = c.A - c.B * c.R.inverse() * c.B.transpose() * Xref;
    const floquet::LqrResult r =
        floquet::periodic_lqr(rotated(c.A, c.B, c.Q, c.R, c.rotation, period));
    ASSERT_TRUE(r.converged()) << r.brief_report();
    EXPECT_LT(solution_error(r.riccati, Xref, c.rotation), 1e-8) << r.brief_report();
    const std::vector<double> got = sorted_real_parts(r.closed_loop.exponents);
    const std::vector<double> want =
        sorted_real_parts(Eigen::EigenSolver<MatrixXd>(closed).eigenvalues());
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < got.size(); ++i)
      EXPECT_NEAR(got[i], want[i], 1e-7 * std::max(1.0, std::abs(want[i])));
  }
}

TEST(PeriodicRiccati, ErrorFallsAtTheSixthOrderOfTheMagnusSteps) {
  const Johansson j;
  const MatrixXd Xref = care(j.A, j.B, j.Q, j.R);
  floquet::RiccatiOptions options;
  double previous = 0.0;
  for (int steps : {32, 64, 128}) {
    options.stepping.steps = steps;
    const double error =
        solution_error(floquet::periodic_riccati(j.problem(), options), Xref, j.rot);
    if (previous > 0.0) {
      const double order = std::log2(previous / error);
      EXPECT_GT(order, 5.0) << steps;
      EXPECT_LT(order, 7.5) << steps;
    }
    previous = error;
  }
}

TEST(PeriodicRiccati, RejectsAnRThatIsNotPositiveDefinite) {
  const Johansson j;
  RiccatiProblem p = j.problem();
  p.R = PeriodicMatrix::constant(kPi, -MatrixXd::Identity(1, 1));
  try {
    floquet::periodic_riccati(p);
    FAIL() << "no exception";
  } catch (const floquet::NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("R(t) is not symmetric positive definite"),
              std::string::npos)
        << e.what();
  }
}

TEST(PeriodicRiccati, RejectsAnUnstabilizablePair) {
  // The unstable mode x₁' = x₁ receives no input.
  const MatrixXd A{{1.0, 0.0}, {0.0, -1.0}}, B{{0.0}, {1.0}};
  RiccatiProblem p{PeriodicMatrix::constant(1.0, A), PeriodicMatrix::constant(1.0, B),
                   PeriodicMatrix::constant(1.0, MatrixXd::Identity(2, 2)),
                   PeriodicMatrix::constant(1.0, MatrixXd::Identity(1, 1))};
  try {
    floquet::periodic_riccati(p);
    FAIL() << "no exception";
  } catch (const floquet::NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("no stabilizing solution"), std::string::npos) << e.what();
  }
  // A marginal uncontrolled mode with Q = 0 on it: Hamiltonian multipliers on the unit circle.
  p.A = PeriodicMatrix::constant(1.0, MatrixXd{{0.0, 0.0}, {0.0, -1.0}});
  p.Q = PeriodicMatrix::constant(1.0, MatrixXd{{0.0, 0.0}, {0.0, 1.0}});
  EXPECT_THROW(floquet::periodic_riccati(p), floquet::NumericalError);
}

TEST(PeriodicRiccati, RejectsBadShapesPeriodsAndOptions) {
  const Johansson j;
  RiccatiProblem p = j.problem();
  p.R = PeriodicMatrix::constant(kPi, MatrixXd::Identity(2, 2));
  EXPECT_THROW(floquet::periodic_riccati(p), floquet::InputError);
  p = j.problem();
  p.Q = PeriodicMatrix::constant(kPi, MatrixXd::Identity(3, 3));
  EXPECT_THROW(floquet::periodic_riccati(p), floquet::InputError);
  p = j.problem();
  p.B = PeriodicMatrix::constant(1.0, j.B);
  EXPECT_THROW(floquet::periodic_riccati(p), floquet::InputError);
  floquet::RiccatiOptions options;
  options.max_sweeps = 1;
  std::string why;
  EXPECT_FALSE(options.is_valid(&why));
  EXPECT_EQ(why, "max_sweeps: must be at least 2");
  EXPECT_THROW(floquet::periodic_riccati(j.problem(), options), floquet::InputError);
}

}  // namespace
