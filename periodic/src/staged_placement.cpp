#include "floquet/staged_placement.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "floquet/errors.hpp"
#include "floquet/floquet_factors.hpp"
#include "floquet/format.hpp"
#include "floquet/gain_table.hpp"

namespace floquet {
namespace {

std::vector<int> stage_inputs(const PlacementStage& stage, Eigen::Index input_count) {
  std::vector<int> inputs = stage.inputs;
  if (inputs.empty())
    for (int j = 0; j < static_cast<int>(input_count); ++j)
      inputs.push_back(j);
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const std::string field = "stage.inputs[" + std::to_string(i) + "]";
    if (inputs[i] < 0 || inputs[i] >= input_count)
      throw InputError("", field,
                       "input " + std::to_string(inputs[i]) + " is not a column of B (0.." +
                           std::to_string(input_count - 1) + ")");
    if (i > 0 && inputs[i] <= inputs[i - 1])
      throw InputError("", field, "inputs must be sorted and distinct");
  }
  return inputs;
}

void require_fitting_stage(const PeriodicMatrix& A, const PeriodicMatrix& B,
                           const PlacementResult& earlier, const PlacementStage& stage,
                           std::size_t input_count) {
  if (earlier.gains.empty() || earlier.gains.front().rows() != B.cols() ||
      earlier.gains.front().cols() != A.rows())
    throw InputError("", "earlier",
                     "needs the gain table of a placement on this A and B (" +
                         std::to_string(B.cols()) + "x" + std::to_string(A.rows()) + ")");
  if (stage.from.size() != stage.exponents.size())
    throw InputError("", "stage.from",
                     std::to_string(stage.from.size()) + " modes named for " +
                         std::to_string(stage.exponents.size()) + " targets");
  if (stage.exponents.size() != input_count)
    throw InputError("", "stage.exponents",
                     std::to_string(stage.exponents.size()) + " targets for " +
                         std::to_string(input_count) + " inputs (one per input used)");
  if (!(stage.match_tolerance > 0.0) || !std::isfinite(stage.match_tolerance))
    throw InputError("", "stage.match_tolerance", "must be finite and > 0");
}

std::string exponent_list(const std::vector<ModalBlock>& blocks) {
  std::string s;
  for (const ModalBlock& b : blocks)
    s += (s.empty() ? "" : ", ") + format_complex(b.exponent, 4);
  return s;
}

// The blocks of the closed loop's factors nearest the `from` values (a pair matched by either
// member; each block once).
std::vector<int> matched_modes(const FloquetFactors& factors, const PlacementStage& stage) {
  const std::vector<ModalBlock>& blocks = factors.blocks();
  std::vector<int> modes;
  for (std::size_t i = 0; i < stage.from.size(); ++i) {
    const std::complex<double> z = stage.from[i];
    int best = -1;
    double best_distance = 0.0;
    for (int k = 0; k < static_cast<int>(blocks.size()); ++k) {
      if (std::find(modes.begin(), modes.end(), k) != modes.end()) continue;
      const double d =
          std::min(std::abs(blocks[k].exponent - z), std::abs(std::conj(blocks[k].exponent) - z));
      if (best < 0 || d < best_distance) best = k, best_distance = d;
    }
    const double tolerance = stage.match_tolerance * std::max(1.0, std::abs(z));
    if (best < 0 || !(best_distance <= tolerance))
      throw InputError("", "stage.from[" + std::to_string(i) + "]",
                       "no mode of the closed loop near " + format_complex(z, 6) +
                           " 1/s (its exponents: " + exponent_list(blocks) + ")");
    // A pair is one block of two exponents: name it once.
    if (std::find(modes.begin(), modes.end(), best) == modes.end()) modes.push_back(best);
  }
  std::sort(modes.begin(), modes.end());
  return modes;
}

PeriodicMatrix selected_columns(const PeriodicMatrix& B, const std::vector<int>& inputs) {
  return PeriodicMatrix::callable(
      B.period(), B.rows(), static_cast<Eigen::Index>(inputs.size()),
      [B, inputs](double t) {
        const Eigen::MatrixXd b = B(t);
        Eigen::MatrixXd out(b.rows(), static_cast<Eigen::Index>(inputs.size()));
        for (std::size_t j = 0; j < inputs.size(); ++j)
          out.col(static_cast<Eigen::Index>(j)) = b.col(inputs[j]);
        return out;
      },
      B.breakpoints().size() > 1
          ? std::vector<double>(B.breakpoints().begin() + 1, B.breakpoints().end())
          : std::vector<double>{});
}

// rows × states with the stage's rows put at its inputs.
Eigen::MatrixXd scattered(const Eigen::MatrixXd& stage_gain, const std::vector<int>& inputs,
                          Eigen::Index input_count) {
  Eigen::MatrixXd full = Eigen::MatrixXd::Zero(input_count, stage_gain.cols());
  for (std::size_t j = 0; j < inputs.size(); ++j)
    full.row(inputs[j]) = stage_gain.row(static_cast<Eigen::Index>(j));
  return full;
}

// first + second (second's rows scattered to the inputs): a harmonic series when both are (the
// harmonic fits are, and the sidecar writes their terms), else a callable.
PeriodicMatrix summed_gain(const PeriodicMatrix& first, const PeriodicMatrix& second,
                           const std::vector<int>& inputs, Eigen::Index input_count) {
  if (first.has_harmonic_series() && second.has_harmonic_series()) {
    std::vector<Harmonic> terms = first.harmonics();
    for (const Harmonic& h : second.harmonics()) {
      const Eigen::MatrixXd c = scattered(h.cos, inputs, input_count),
                            s = scattered(h.sin, inputs, input_count);
      auto same = std::find_if(terms.begin(), terms.end(),
                               [&](const Harmonic& t) { return t.order == h.order; });
      if (same == terms.end()) {
        terms.push_back({h.order, c, s});
      } else {
        same->cos += c;
        same->sin += s;
      }
    }
    return PeriodicMatrix::harmonic(
        first.period(),
        first.constant_term() + scattered(second.constant_term(), inputs, input_count), terms);
  }
  return PeriodicMatrix::callable(
      first.period(), first.rows(), first.cols(), [first, second, inputs, input_count](double t) {
        return Eigen::MatrixXd(first(t) + scattered(second(t), inputs, input_count));
      });
}

}  // namespace

PlacementResult place_more_exponents(const PeriodicMatrix& A, const PeriodicMatrix& B,
                                     const PlacementResult& earlier, const PlacementStage& stage,
                                     const PlacementOptions& options) {
  const std::vector<int> inputs = stage_inputs(stage, B.cols());
  require_fitting_stage(A, B, earlier, stage, inputs.size());
  const Eigen::Index m = B.cols();

  // The earlier closed loop as a consumer of its table realises it.
  const PeriodicMatrix K1 = interpolate_gain_table(A.period(), earlier.gains);
  const PeriodicMatrix A1 = PeriodicMatrix::callable(
      A.period(), A.rows(), A.cols(),
      [A, B, K1](double t) { return Eigen::MatrixXd(A(t) + B(t) * K1(t)); });
  const PeriodicMatrix B_stage = selected_columns(B, inputs);

  // One set of factors of the earlier closed loop, for choosing the modes and for placing them.
  const auto factors =
      std::make_shared<const FloquetFactors>(compute_floquet_factors(A1, options.factors));
  PlacementRequest request;
  request.exponents = stage.exponents;
  request.modes = matched_modes(*factors, stage);
  PlacementOptions stage_options = options;
  stage_options.grid = static_cast<int>(earlier.gains.size());
  PlacementResult result = place_exponents(A1, B_stage, request, factors, stage_options);

  // The whole design: the sum of the two tables (one grid), the verification of the whole loop.
  for (std::size_t j = 0; j < result.gains.size(); ++j)
    result.gains[j] = earlier.gains[j] + scattered(result.gains[j], inputs, m);
  result.automatic_grid = earlier.automatic_grid;
  result.gain = summed_gain(earlier.gain, result.gain, inputs, m);
  result.gain_fit = summed_gain(earlier.gain_fit, result.gain_fit, inputs, m);
  result.gain_fit_residual = std::max(result.gain_fit_residual, earlier.gain_fit_residual);
  if (earlier.conditioning < result.conditioning) {
    result.conditioning = earlier.conditioning;
    result.conditioning_time = earlier.conditioning_time;
  }
  std::vector<std::string> warnings = earlier.warnings;
  warnings.insert(warnings.end(), result.warnings.begin(), result.warnings.end());
  result.warnings = warnings;
  result.status = std::max(result.status, earlier.status);  // the worse of the two
  return result;
}

}  // namespace floquet
