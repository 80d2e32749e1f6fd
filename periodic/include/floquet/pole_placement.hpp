// Modal pole placement for x' = A(t) x + B(t) u (Calico & Wiesel 1984) with the control law
//   u = K_x(t) x   (positive feedback: the closed loop is A + B K_x),
// K_x(t) = [K_c(t) 0] F⁻¹(t), K_c(t) = G_c⁻¹(t) (J'_c − J_c), G(t) = F⁻¹(t) B(t): the controlled
// modal coordinates η_c = E_c F⁻¹ x obey η_c' = J'_c η_c, the ignored ones keep their exponents.
// Every placement is verified by computing the closed-loop exponents with the monodromy engine,
// once with the exact K_x(t) and once with K_x rebuilt from the gain table by its trigonometric
// interpolant (floquet/gain_table.hpp), the way a consumer of the table rebuilds it.
#pragma once

#include <complex>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "floquet/floquet_factors.hpp"
#include "floquet/gain_table.hpp"
#include "floquet/periodic_matrix.hpp"
#include "floquet/status.hpp"

namespace floquet {

struct PlacementRequest {
  // Desired exponents of the controlled modes (1/s): real values, or complex values together with
  // their conjugates. As many as the inputs (the columns of B).
  std::vector<std::complex<double>> exponents;
  // Indices into FloquetFactors::blocks() (sorted by decreasing real part). Empty: the least
  // stable modes, taken in that order and skipping a 2×2 block that would exceed the input count.
  std::vector<int> modes;
};

struct PlacementOptions {
  FloquetFactorOptions factors;  // how the Floquet factors are computed
  // Phase points of the gain table over one period. 0 (the default): automatic — the first of
  // 64, 128, 256, … ≤ max_grid whose table, rebuilt by its trigonometric interpolant, closes the
  // loop within table_check.tolerance (relative) of the expected exponents; at max_grid a
  // warning and status not_converged. N ≥ 1: exactly N phases, checked the same way (a table
  // that misses the tolerance is a warning and not_converged too).
  int grid = 0;
  int max_grid = 4096;
  GainTableCheckOptions table_check;  // tolerance 1e-6 relative
  int harmonics = 8;                  // highest order of the K_x(t) harmonic fit
  double max_fit_residual = 1e-3;     // a larger gain_fit_residual is a warning
  double min_conditioning = 1e-8;     // smallest acceptable PlacementResult::conditioning

  bool is_valid(std::string* why) const;  // false with "field: reason" in *why
};

struct PlacementResult : Outcome {
  std::vector<int> controlled_modes;  // block indices
  Eigen::MatrixXd J;                  // the open-loop J (real block form)
  Eigen::MatrixXd J_controlled;       // J'_c, the requested real block matrix
  // The gain table: K_x(t) (inputs × states) at t = k P / N, N its phase count (the one
  // options.grid gave, or the automatic choice).
  bool automatic_grid = false;  // N was chosen automatically
  std::vector<double> grid_times;
  std::vector<Eigen::MatrixXd> gains;
  PeriodicMatrix gain;             // K_x(t) exactly (callable; evaluates the Floquet factors)
  PeriodicMatrix gain_fit;         // its harmonic fit up to `harmonics`
  double gain_fit_residual = 0.0;  // max ‖K_x − fit‖ / max ‖K_x‖ at the step midpoints
  // min_t σ_min(G_c(t)) / max_t σ_max(G_c(t)) over the period, and where the minimum is (s).
  double conditioning = 0.0;
  double conditioning_time = 0.0;
  Eigen::VectorXcd expected;       // requested ∪ ignored exponents, principal values, sorted
  Eigen::VectorXcd achieved;       // closed-loop exponents from poincare_exponents(A + B K_x)
  double largest_deviation = 0.0;  // max |achieved − expected| (1/s), imaginary parts mod Ω
  // The closed loop rebuilt from the table (`gains`) by trigonometric interpolation.
  GainTableCheck table_check;
  // warnings: those of the Floquet factors, a closed loop that misses the request by > 1e-6, a
  // table that misses table_check.tolerance (status not_converged), a fit residual above
  // max_fit_residual.

  // "converged: 2 modes placed, largest deviation 3e-11 1/s, conditioning 0.21, gain table 64
  // phases (relative deviation 2e-10)"
  std::string brief_report() const;
};

// Places the exponents; throws InputError for an impossible request (count, conjugates, mode
// indices, modes of mixed periodicity, shapes) and NumericalError when G_c(t) is singular
// somewhere (the message names the phase) or the factors are not modal (defective monodromy).
PlacementResult place_exponents(const PeriodicMatrix& A, const PeriodicMatrix& B,
                                const PlacementRequest& request,
                                const PlacementOptions& options = {});

// The same with the Floquet factors of A already computed (options.factors is then not used), for
// a caller that chose request.modes from them: the factors are the costly part of a placement.
PlacementResult place_exponents(const PeriodicMatrix& A, const PeriodicMatrix& B,
                                const PlacementRequest& request,
                                std::shared_ptr<const FloquetFactors> factors,
                                const PlacementOptions& options = {});

}  // namespace floquet
