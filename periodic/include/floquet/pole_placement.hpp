// Modal pole placement for x' = A(t) x + B(t) u (Calico & Wiesel 1984) with the control law
//   u = K_x(t) x   (positive feedback: the closed loop is A + B K_x),
// K_x(t) = [K_c(t) 0] F⁻¹(t), K_c(t) = G_c⁻¹(t) (J'_c − J_c), G(t) = F⁻¹(t) B(t): the controlled
// modal coordinates η_c = E_c F⁻¹ x obey η_c' = J'_c η_c, the ignored ones keep their exponents.
// Every placement is verified by computing the closed-loop exponents with the monodromy engine.
#pragma once

#include <complex>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "floquet/floquet_factors.hpp"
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
  FloquetFactorOptions factors;    // how the Floquet factors are computed
  int grid = 64;                   // phase points of the gain table over one period
  int harmonics = 8;               // highest order of the K_x(t) harmonic fit
  double min_conditioning = 1e-8;  // smallest acceptable PlacementResult::conditioning

  bool is_valid(std::string* why) const;  // false with "field: reason" in *why
};

struct PlacementResult : Outcome {
  std::vector<int> controlled_modes;  // block indices
  Eigen::MatrixXd J;                  // the open-loop J (real block form)
  Eigen::MatrixXd J_controlled;       // J'_c, the requested real block matrix
  // The gain K_x(t) (inputs × states) at t = k P / grid.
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
  // warnings: those of the Floquet factors, and a closed loop that misses the request by > 1e-6.

  // "converged: 2 modes placed, largest deviation 3e-11 1/s, conditioning 0.21"
  std::string brief_report() const;
};

// Places the exponents; throws InputError for an impossible request (count, conjugates, mode
// indices, modes of mixed periodicity, shapes) and NumericalError when G_c(t) is singular
// somewhere (the message names the phase) or the factors are not modal (defective monodromy).
PlacementResult place_exponents(const PeriodicMatrix& A, const PeriodicMatrix& B,
                                const PlacementRequest& request,
                                const PlacementOptions& options = {});

}  // namespace floquet
