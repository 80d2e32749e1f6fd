// The Cai–Gu–Zhong precise-integration step rule for harmonic A(t) = A0 + Σ_j (D_j sin ω_j t +
// E_j cos ω_j t). On each step the state inside the harmonic forcing is frozen at its left value,
// U' = A0 U + R(t) U_k, which is solved exactly:
//   H = T + Σ_j [G_c,j R_j(t_k) + G_s,j R_j'(t_k)/ω_j],   T = exp(A0 h),
//   G_c,j = ∫_0^h e^{A0(h−s)} cos(ω_j s) ds,  G_s,j = ∫_0^h e^{A0(h−s)} sin(ω_j s) ds.
// G_c and G_s are read off one 3n×3n exponential (Van Loan), exp(h [[A0, I, 0], [0, 0, ωI],
// [0, −ωI, 0]]), which needs no inverse of A0² + ω²I and so stays valid when A0 has eigenvalues
// ±iω_j (resonance). With P_j = G_c D_j − G_s E_j and Q_j = G_c E_j + G_s D_j precomputed, a step
// is H = T + Σ_j (sin(ω_j t_k) P_j + cos(ω_j t_k) Q_j): linear combinations only.
#include <cmath>
#include <mutex>

#include "floquet/errors.hpp"
#include "floquet/format.hpp"
#include "floquet/linalg/expm.hpp"
#include "kernel_boundary.hpp"
#include "step_rule_implementations.hpp"

namespace floquet {
namespace {

struct PimCoefficients {
  double h = 0.0;
  Eigen::MatrixXd T;               // exp(A0 h), by Zhong's 2^N algorithm
  std::vector<Eigen::MatrixXd> P;  // per harmonic, multiplies sin(ω_j t_k)
  std::vector<Eigen::MatrixXd> Q;  // per harmonic, multiplies cos(ω_j t_k)
};

class PimStepper final : public Stepper {
 public:
  PimStepper(const PeriodicMatrix& A, bool richardson) : A_(A), richardson_(richardson) {
    if (!A.has_harmonic_series())
      throw InputError("", "method",
                       "pim needs A as a harmonic series (harmonic form or trigonometric samples); "
                       "use magnus4, magnus6 or midpoint for piecewise-constant or callable A");
    double norm = A.constant_term().cwiseAbs().colwise().sum().maxCoeff();
    for (const Harmonic& h : A.harmonics())
      norm +=
          h.cos.cwiseAbs().colwise().sum().maxCoeff() + h.sin.cwiseAbs().colwise().sum().maxCoeff();
    norm_bound_ = norm;
  }

  void prepare(const std::vector<double>& grid) override {
    for (std::size_t k = 0; k + 1 < grid.size(); ++k) {
      const double h = grid[k + 1] - grid[k];
      coefficients_for(h, true);
      if (richardson_) coefficients_for(0.5 * h, true);
    }
  }

  using Stepper::step;
  double step(double t0, double t1, Eigen::MatrixXd& transition, StepWorkspace& w) const override {
    const double h = t1 - t0;
    if (!richardson_) {
      single(coefficients_for(h, false), t0, transition);
      return h * norm_bound_;
    }
    const PimCoefficients& half = coefficients_for(0.5 * h, false);
    Eigen::MatrixXd &first = w.scratch[0], &second = w.scratch[1], &whole = w.scratch[2];
    single(half, t0, first);
    single(half, t0 + 0.5 * h, second);
    single(coefficients_for(h, false), t0, whole);
    transition.noalias() = 2.0 * (second * first);
    transition -= whole;
    return h * norm_bound_;
  }

 private:
  // H = T + Σ_j (sin(ω_j t0) P_j + cos(ω_j t0) Q_j), written into H.
  void single(const PimCoefficients& c, double t0, Eigen::MatrixXd& H) const {
    H = c.T;
    const double omega = A_.angular_frequency();
    const auto& terms = A_.harmonics();
    for (std::size_t j = 0; j < terms.size(); ++j) {
      const double angle = terms[j].order * omega * t0;
      H.noalias() += std::sin(angle) * c.P[j];
      H.noalias() += std::cos(angle) * c.Q[j];
    }
  }

  // The coefficients for step size h (equal sizes up to rounding share one entry). Creating an
  // entry is only allowed during prepare().
  const PimCoefficients& coefficients_for(double h, bool may_create) const {
    for (const PimCoefficients& c : table_)
      if (std::abs(c.h - h) <= 1e-12 * h) return c;
    if (!may_create)
      throw NumericalError("pim: step size " + floquet::format_number(h, 6) + " was not prepared");
    table_.push_back(compute(h));
    return table_.back();
  }

  PimCoefficients compute(double h) const {
    const Eigen::Index n = A_.rows();
    const Eigen::MatrixXd& A0 = A_.constant_term();
    PimCoefficients c;
    c.h = h;
    c.T = detail::translate_kernel_errors([&] { return linalg::precise_expm(A0, h).value(); });
    for (const Harmonic& term : A_.harmonics()) {
      const double w = term.order * A_.angular_frequency();
      Eigen::MatrixXd Z = Eigen::MatrixXd::Zero(3 * n, 3 * n);
      Z.topLeftCorner(n, n) = A0;
      Z.block(0, n, n, n).setIdentity();
      Z.block(n, 2 * n, n, n).diagonal().setConstant(w);
      Z.block(2 * n, n, n, n).diagonal().setConstant(-w);
      const Eigen::MatrixXd E =
          detail::translate_kernel_errors([&] { return linalg::precise_expm(Z, h).value(); });
      const Eigen::MatrixXd Gc = E.block(0, n, n, n), Gs = E.block(0, 2 * n, n, n);
      const Eigen::MatrixXd& D = term.sin;   // D_j multiplies sin
      const Eigen::MatrixXd& Ec = term.cos;  // E_j multiplies cos
      c.P.push_back(Gc * D - Gs * Ec);
      c.Q.push_back(Gc * Ec + Gs * D);
    }
    return c;
  }

  const PeriodicMatrix& A_;
  bool richardson_;
  double norm_bound_ = 0.0;
  // Filled by prepare(), read-only afterwards (step() never appends, so references stay valid).
  mutable std::vector<PimCoefficients> table_;
};

}  // namespace

std::unique_ptr<Stepper> make_pim_stepper(const PeriodicMatrix& A, bool richardson) {
  return std::make_unique<PimStepper>(A, richardson);
}

}  // namespace floquet
