#include "floquet/pole_placement.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "floquet/errors.hpp"
#include "floquet/exponents.hpp"

namespace floquet {
namespace {

constexpr double pi = std::numbers::pi;

std::string text(std::complex<double> z) {
  std::ostringstream out;
  out.precision(6);
  out << z.real();
  if (z.imag() != 0.0) out << (z.imag() < 0 ? "-" : "+") << std::abs(z.imag()) << "i";
  return out.str();
}

// J'_c from the requested exponents: 1×1 blocks for real ones, [[σ, ω], [−ω, σ]] for each pair.
Eigen::MatrixXd requested_block_matrix(const std::vector<std::complex<double>>& wanted) {
  std::vector<bool> used(wanted.size(), false);
  std::vector<Eigen::MatrixXd> blocks;
  for (std::size_t i = 0; i < wanted.size(); ++i) {
    if (used[i]) continue;
    const std::complex<double> z = wanted[i];
    if (!std::isfinite(z.real()) || !std::isfinite(z.imag()))
      throw InputError("", "exponents", "non-finite exponent");
    used[i] = true;
    if (z.imag() == 0.0) {
      blocks.push_back(Eigen::MatrixXd::Constant(1, 1, z.real()));
      continue;
    }
    std::size_t partner = wanted.size();
    for (std::size_t j = i + 1; j < wanted.size(); ++j)
      if (!used[j] && std::abs(wanted[j] - std::conj(z)) <= 1e-12 * std::max(1.0, std::abs(z))) {
        partner = j;
        break;
      }
    if (partner == wanted.size())
      throw InputError(
          "", "exponents",
          "complex exponent " + text(z) + " needs its conjugate " + text(std::conj(z)));
    used[partner] = true;
    Eigen::MatrixXd b(2, 2);
    const double w = std::abs(z.imag());
    b << z.real(), w, -w, z.real();
    blocks.push_back(b);
  }
  Eigen::Index size = 0;
  for (const auto& b : blocks)
    size += b.rows();
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(size, size);
  Eigen::Index at = 0;
  for (const auto& b : blocks) {
    J.block(at, at, b.rows(), b.rows()) = b;
    at += b.rows();
  }
  return J;
}

std::complex<double> principal(std::complex<double> z, double P) {
  const double w = 2.0 * pi / P;
  double im = std::remainder(z.imag(), w);
  if (im <= -pi / P) im += w;
  return {z.real(), im};
}

void sort_exponents(Eigen::VectorXcd& v) {
  std::sort(v.data(), v.data() + v.size(), [](std::complex<double> a, std::complex<double> b) {
    return a.real() != b.real() ? a.real() > b.real() : a.imag() > b.imag();
  });
}

}  // namespace

PlacementResult place_exponents(const PeriodicMatrix& A, const PeriodicMatrix& B,
                                const PlacementRequest& request, const PlacementOptions& options) {
  const Eigen::Index n = A.rows();
  if (A.rows() != A.cols()) throw InputError("", "A", "must be square");
  if (B.rows() != n || B.cols() < 1)
    throw InputError("", "B",
                     "must have " + std::to_string(n) + " rows and at least one column, got " +
                         std::to_string(B.rows()) + "x" + std::to_string(B.cols()));
  if (std::abs(B.period() - A.period()) > 1e-12 * A.period())
    throw InputError("", "B", "period differs from A's");
  if (options.grid < 1) throw InputError("", "grid", "must be ≥ 1");
  if (options.harmonics < 0) throw InputError("", "harmonics", "must be ≥ 0");
  const Eigen::Index m = B.cols();
  if (static_cast<Eigen::Index>(request.exponents.size()) != m)
    throw InputError(
        "", "exponents",
        std::to_string(request.exponents.size()) + " exponents requested for " + std::to_string(m) +
            " inputs: modal placement moves exactly as many exponents as there are inputs");
  const Eigen::MatrixXd J_wanted = requested_block_matrix(request.exponents);
  const double P = A.period();

  auto factors = std::make_shared<const FloquetFactors>(A, options.factors);
  if (factors->used_logarithm_fallback())
    throw NumericalError(
        "the monodromy is nearly defective, so no modal (block-diagonal) J exists: " +
        factors->warnings().front());
  const std::vector<ModalBlock>& blocks = factors->blocks();

  PlacementResult result;
  result.J = factors->J();
  result.J_controlled = J_wanted;
  result.warnings = factors->warnings();

  // Controlled modes.
  std::vector<int> chosen = request.modes;
  if (chosen.empty()) {
    Eigen::Index size = 0;
    for (std::size_t k = 0; k < blocks.size() && size < m; ++k)
      if (size + blocks[k].size <= m) {
        chosen.push_back(static_cast<int>(k));
        size += blocks[k].size;
      }
  }
  Eigen::Index controlled_size = 0;
  std::vector<bool> taken(blocks.size(), false);
  for (int index : chosen) {
    if (index < 0 || index >= static_cast<int>(blocks.size()))
      throw InputError("", "modes",
                       "mode " + std::to_string(index) + " does not exist (modes 0.." +
                           std::to_string(blocks.size() - 1) + ")");
    if (taken[index])
      throw InputError("", "modes", "mode " + std::to_string(index) + " given twice");
    taken[index] = true;
    controlled_size += blocks[index].size;
  }
  if (controlled_size != m)
    throw InputError("", "modes",
                     "the controlled modes span " + std::to_string(controlled_size) +
                         " states but there are " + std::to_string(m) +
                         " inputs (a complex mode counts twice)");
  const double sign = factors->signature()[blocks[chosen.front()].start];
  for (int index : chosen)
    if (factors->signature()[blocks[index].start] != sign)
      throw InputError(
          "", "modes",
          "the controlled modes mix periodic and antiperiodic factors; choose modes of one kind");
  result.controlled_modes = chosen;

  // E_c: the rows of the controlled modal coordinates; ΔJ = J'_c − J_c.
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(m, n), J_c = Eigen::MatrixXd::Zero(m, m);
  Eigen::Index row = 0;
  for (int index : chosen) {
    const ModalBlock& b = blocks[index];
    E.block(row, b.start, b.size, b.size).setIdentity();
    J_c.block(row, row, b.size, b.size) = factors->J().block(b.start, b.start, b.size, b.size);
    row += b.size;
  }
  const Eigen::MatrixXd delta = J_wanted - J_c;

  // K_x(t) = G_c⁻¹(t) ΔJ E_c F⁻¹(t), G_c = E_c F⁻¹ B.
  const PeriodicMatrix Bcopy = B;
  auto gain_at = [factors, Bcopy, E, delta](double t) -> Eigen::MatrixXd {
    const Eigen::MatrixXd Finv = factors->F(t).inverse();
    const Eigen::MatrixXd Gc = E * Finv * Bcopy(t);
    return Gc.partialPivLu().solve(delta * E * Finv);
  };

  // Conditioning of G_c over the whole period: min_t σ_min(G_c(t)) / max_t σ_max(G_c(t)), at every
  // step point and midpoint of the factor grid. (The pointwise ratio σ_min/σ_max alone would miss
  // a G_c that shrinks to zero as a whole, e.g. any 1×1 G_c.)
  const int steps = factors->steps();
  double smallest = INFINITY, largest_singular = 0.0;
  for (int k = 0; k < 2 * steps; ++k) {
    const double t = P * k / (2.0 * steps);
    const Eigen::MatrixXd Gc = E * factors->F(t).inverse() * B(t);
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Gc);
    largest_singular = std::max(largest_singular, svd.singularValues()(0));
    if (svd.singularValues()(m - 1) < smallest)
      smallest = svd.singularValues()(m - 1), result.conditioning_time = t;
  }
  result.conditioning = largest_singular > 0.0 ? smallest / largest_singular : 0.0;
  if (!(result.conditioning >= options.min_conditioning)) {
    std::ostringstream why;
    why.precision(4);
    why << "G_c(t) = E_c F^-1(t) B(t) is singular near t = " << result.conditioning_time
        << " s (phase " << 2.0 * pi * result.conditioning_time / P
        << " rad; sigma_min/sigma_max = " << result.conditioning
        << "): the inputs cannot move the chosen modes there; choose other modes or inputs";
    throw NumericalError(why.str());
  }

  result.gain = PeriodicMatrix::callable(P, m, n, gain_at);
  for (int k = 0; k < options.grid; ++k) {
    result.grid_times.push_back(P * k / options.grid);
    result.gains.push_back(gain_at(result.grid_times.back()));
  }
  // Harmonic fit of K_x from its values at the step points; residual at the midpoints.
  std::vector<Eigen::MatrixXd> samples;
  for (int k = 0; k < steps; ++k)
    samples.push_back(gain_at(P * k / steps));
  const PeriodicMatrix interpolant =
      PeriodicMatrix::sampled(P, samples, Interpolation::trigonometric);
  std::vector<Harmonic> terms;
  for (const Harmonic& h : interpolant.harmonics())
    if (h.order <= options.harmonics) terms.push_back(h);
  result.gain_fit = PeriodicMatrix::harmonic(P, interpolant.constant_term(), terms);
  double largest = 0.0, deviation = 0.0;
  for (int k = 0; k < steps; ++k) {
    const double t = P * (k + 0.5) / steps;
    const Eigen::MatrixXd K = gain_at(t);
    largest = std::max(largest, K.norm());
    deviation = std::max(deviation, (K - result.gain_fit(t)).norm());
  }
  result.gain_fit_residual = largest > 0.0 ? deviation / largest : 0.0;

  // Expected closed loop: the requested exponents (shifted by iπ/P for antiperiodic modes, whose
  // multipliers keep their sign) and the ignored modes' exponents.
  std::vector<std::complex<double>> expected;
  const double shift = sign < 0.0 ? pi / P : 0.0;
  for (const auto& z : request.exponents)
    expected.push_back(principal({z.real(), z.imag() + shift}, P));
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    if (taken[k]) continue;
    const ModalBlock& b = blocks[k];
    expected.push_back(principal(b.exponent, P));
    if (b.size == 2) expected.push_back(principal(std::conj(b.exponent), P));
  }
  result.expected =
      Eigen::Map<Eigen::VectorXcd>(expected.data(), static_cast<Eigen::Index>(expected.size()));
  sort_exponents(result.expected);

  // The proof: exponents of A + B K_x by the monodromy engine.
  const PeriodicMatrix Acopy = A, gain = result.gain;
  const auto closed = PeriodicMatrix::callable(P, n, n, [Acopy, Bcopy, gain](double t) {
    return Eigen::MatrixXd(Acopy(t) + Bcopy(t) * gain(t));
  });
  result.achieved = poincare_exponents(closed).exponents;
  const double w = 2.0 * pi / P;
  std::vector<bool> matched(static_cast<std::size_t>(result.expected.size()), false);
  for (Eigen::Index i = 0; i < result.achieved.size(); ++i) {
    double best = INFINITY;
    Eigen::Index best_j = -1;
    for (Eigen::Index j = 0; j < result.expected.size(); ++j) {
      if (matched[j]) continue;
      const double d =
          std::hypot(result.achieved[i].real() - result.expected[j].real(),
                     std::remainder(result.achieved[i].imag() - result.expected[j].imag(), w));
      if (d < best) best = d, best_j = j;
    }
    if (best_j >= 0) matched[best_j] = true;
    result.largest_deviation = std::max(result.largest_deviation, best);
  }
  if (result.largest_deviation > 1e-6)
    result.warnings.push_back("closed-loop exponents deviate from the requested ones by up to " +
                              text(result.largest_deviation) + " 1/s");
  return result;
}

}  // namespace floquet
