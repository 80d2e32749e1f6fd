// Real Floquet factors Φ(t, 0) = F(t) e^{J t} F(0)⁻¹ of x' = A(t) x: J constant in real block form
// (real exponents on the diagonal, each complex pair as [[σ, ω], [−ω, σ]]), F(t) real with
// F(t + P) = F(t) D, D = diag(±1) (periodic, P-antiperiodic or 2P-periodic).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "floquet/periodic_matrix.hpp"
#include "floquet/status.hpp"
#include "floquet/step_rules.hpp"

namespace floquet {

enum class FactorPeriodicity {
  periodic,      // F(t + P) = F(t)
  antiperiodic,  // F(t + P) = −F(t) (every multiplier negative real)
  double_period  // F(t + P) = F(t) D with D = diag(±1) mixed: F is 2P-periodic
};
std::string to_string(FactorPeriodicity periodicity);  // "periodic", "antiperiodic", "2P"

struct FloquetFactorOptions {
  StepRule rule = StepRule::magnus6;
  int steps = 0;  // 0: the automatic count of poincare_exponents() at `tolerance`
  // Relative, as ExponentOptions::tolerance; tighter than the exponents' default because the
  // factors feed controller design and errors in Φ accumulate over t.
  double tolerance = 1e-12;
  int grid = 0;       // points of the F(t_k) grid over [0, P); 0: every step point
  int harmonics = 8;  // highest order K of the F⁻¹(t) fit
  // The eigenvector basis is used while its 2-norm condition number is at most this; beyond it
  // the monodromy is treated as (nearly) defective and J = logm(M)/P, F(0) = I are used.
  double defective_condition = 1e8;

  bool is_valid(std::string* why) const;  // false with "field: reason" in *why
};

// One diagonal block of J (a mode): rows/columns [start, start + size), size 1 or 2.
struct ModalBlock {
  int start = 0;
  int size = 1;
  std::complex<double> exponent;  // the block's exponent (positive imaginary part for a pair)
};

class FloquetFactors;

// Factors of A (square), computed on a uniform step grid. Throws InputError for invalid options
// or a non-uniform breakpoint grid, NumericalError when the stepping fails. When the monodromy is
// nearly defective, J = logm(M)/P and F(0) = I are used instead of the eigenvector basis: then
// is_modal() is false and a warning says so.
FloquetFactors compute_floquet_factors(const PeriodicMatrix& A,
                                       const FloquetFactorOptions& options = {});

// The result of compute_floquet_factors(): J, F(t) on the grid and at any t, the F⁻¹ fit, and the
// status and warnings (Outcome).
class FloquetFactors : public Outcome {
 public:
  double period() const { return A_.period(); }
  const Eigen::MatrixXd& J() const { return J_; }
  const Eigen::MatrixXd& F0() const { return grid_F_.front(); }
  // J block-diagonal in the modes of blocks(); false after the logarithm fallback.
  bool is_modal() const { return !blocks_.empty(); }
  const std::vector<ModalBlock>& blocks() const { return blocks_; }  // empty unless modal
  FactorPeriodicity periodicity() const { return periodicity_; }
  const Eigen::VectorXd& signature() const { return signature_; }  // diagonal of D
  // eig(J) as principal values (imaginary parts in (−π/P, π/P]), sorted as poincare_exponents().
  Eigen::VectorXcd exponents() const;

  // F(t_k) on the grid t_k = k P / N, k = 0..N−1.
  const std::vector<double>& grid_times() const { return grid_t_; }
  const std::vector<Eigen::MatrixXd>& grid_values() const { return grid_F_; }

  // F(t) and F(t)⁻¹ at any t: one step of the rule from the nearest grid point before t.
  Eigen::MatrixXd F(double t) const;
  Eigen::MatrixXd F_inverse(double t) const { return F(t).inverse(); }

  // F⁻¹(t) ≈ mean + Σ_k (cos_k cos(k Ω_F t) + sin_k sin(k Ω_F t)), Ω_F = 2π / fit_period, with
  // fit_period = P for periodic factors and 2P otherwise; the residual is the largest relative
  // deviation max ‖F⁻¹(t) − fit(t)‖ / max ‖F⁻¹‖ (Frobenius) at the step midpoints.
  double fit_period() const { return fit_period_; }
  const PeriodicMatrix& inverse_fit() const { return inverse_fit_; }
  double inverse_fit_residual() const { return inverse_fit_residual_; }

  double eigenvector_condition() const { return eigenvector_condition_; }  // of F(0)
  double closure_residual() const { return closure_residual_; }  // ‖F(P) − F(0)D‖ / ‖F(0)‖
  int steps() const { return steps_; }

  // "converged: 12 modes (periodic), 48 steps, F^-1 fit residual 3.1e-09"
  std::string brief_report() const;

 private:
  friend FloquetFactors compute_floquet_factors(const PeriodicMatrix&, const FloquetFactorOptions&);
  friend struct FloquetFactorsBuilder;
  FloquetFactors() = default;

  PeriodicMatrix A_;
  Eigen::MatrixXd J_;
  std::vector<ModalBlock> blocks_;
  FactorPeriodicity periodicity_ = FactorPeriodicity::periodic;
  Eigen::VectorXd signature_;
  std::vector<double> step_t_;           // all step points in [0, P]
  std::vector<Eigen::MatrixXd> step_F_;  // F at every step point
  std::vector<double> grid_t_;
  std::vector<Eigen::MatrixXd> grid_F_;
  double fit_period_ = 0.0;
  PeriodicMatrix inverse_fit_;
  double inverse_fit_residual_ = 0.0;
  double eigenvector_condition_ = 0.0;
  double closure_residual_ = 0.0;
  int steps_ = 0;
};

}  // namespace floquet
