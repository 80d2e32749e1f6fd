#include "floquet/linalg/periodic_schur.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "floquet/linalg/errors.hpp"
#include "slicot.hpp"

namespace floquet::linalg {
namespace {

constexpr double pi = 3.14159265358979323846;

// The product T_1 T_2 ⋯ T_p of 2×2 blocks (block 1 full, the rest upper triangular), scaled:
// product = exp(log_scale) · normalized. The running product is renormalised after every factor so
// that nothing over- or underflows whatever p is.
struct ScaledBlock {
  Eigen::Matrix2d normalized = Eigen::Matrix2d::Identity();
  double log_scale = 0.0;
  double discriminant() const {
    const double half_trace = 0.5 * normalized.trace();
    return half_trace * half_trace - normalized.determinant();
  }
};

ScaledBlock block_product(const std::vector<Eigen::Matrix2d>& blocks) {
  ScaledBlock b;
  for (const Eigen::Matrix2d& block : blocks) {
    b.normalized = b.normalized * block;
    const double s = b.normalized.cwiseAbs().maxCoeff();
    if (s == 0.0 || !std::isfinite(s)) break;
    b.normalized /= s;
    b.log_scale += std::log(s);
  }
  return b;
}

// The complex pair of a 2×2 block product with a negative discriminant.
void complex_pair(const ScaledBlock& b, LogEigenvalue& first, LogEigenvalue& second) {
  const std::complex<double> nu(0.5 * b.normalized.trace(), std::sqrt(-b.discriminant()));
  first = {std::log(std::abs(nu)) + b.log_scale, std::arg(nu)};
  second = {first.log_modulus, -first.argument};
}

}  // namespace

std::complex<double> LogEigenvalue::value() const {
  return std::exp(log());
}

PeriodicSchurResult periodic_schur(const std::vector<Eigen::MatrixXd>& factors,
                                   const PeriodicSchurOptions& options) {
  if (factors.empty()) throw std::invalid_argument("periodic_schur: no factors");
  const Eigen::Index n = factors.front().rows();
  for (const Eigen::MatrixXd& f : factors) {
    if (f.rows() != n || f.cols() != n)
      throw std::invalid_argument("periodic_schur: factors must all be square of the same size");
    if (!f.allFinite())
      throw std::invalid_argument("periodic_schur: a factor has non-finite entries");
  }
  if (factors.size() > static_cast<std::size_t>(std::numeric_limits<int>::max() / (n * n + 1)))
    throw std::invalid_argument("periodic_schur: too many factors");

  PeriodicSchurResult result;
  if (n == 0) return result;
  const int N = static_cast<int>(n);
  const int P = static_cast<int>(factors.size());
  const std::size_t block = static_cast<std::size_t>(N) * N;

  // SLICOT's A_j (j = 1..p) is factors[p − j]: its product A_1 ⋯ A_p equals ours.
  std::vector<double> a(block * P);
  for (int j = 0; j < P; ++j)
    std::copy(factors[P - 1 - j].data(), factors[P - 1 - j].data() + block, a.begin() + j * block);

  const int ilo = 1, ihi = N, ldtau = std::max(1, N - 1);
  std::vector<double> tau(static_cast<std::size_t>(ldtau) * P, 0.0);
  std::vector<double> dwork(static_cast<std::size_t>(std::max(N, N + P)) + 16);
  int info = 0;
  mb03vd_(&N, &P, &ilo, &ihi, a.data(), &N, &N, tau.data(), &ldtau, dwork.data(), &info);
  if (info != 0)
    throw LinalgError("periodic_schur: SLICOT MB03VD failed (info = " + std::to_string(info) + ")");

  std::vector<double> z;
  char compz = 'N';
  int ldz = 1;
  if (options.compute_schur_factors) {
    z = a;  // MB03VY builds Q_j from the reflectors left below the diagonals
    const int ldwork = static_cast<int>(dwork.size());
    mb03vy_(&N, &P, &ilo, &ihi, z.data(), &N, &N, tau.data(), &ldtau, dwork.data(), &ldwork, &info);
    if (info != 0)
      throw LinalgError("periodic_schur: SLICOT MB03VY failed (info = " + std::to_string(info) +
                        ")");
    compz = 'U';
    ldz = N;
  } else {
    z.assign(1, 0.0);
  }

  // MB03VD leaves its reflectors below the Hessenberg/triangular parts; MB03BD wants them zero.
  for (int j = 0; j < P; ++j)
    for (int c = 0; c < N; ++c)
      for (int r = c + (j == 0 ? 2 : 1); r < N; ++r)
        a[j * block + static_cast<std::size_t>(c) * N + r] = 0.0;

  // Periodic QZ (MB03BD) rather than MB03WD: MB03WD forms products of diagonal entries across
  // all factors inside its iteration and loses backward stability (residuals of 5e-2 were
  // observed for n = 3, p = 40 with a growth of e^{±1} per factor), while MB03BD deflates on the
  // individual factors and returns each eigenvalue as (α_r + iα_i)/β · 2^scal, free of over- and
  // underflow.
  std::vector<double> alphar(N), alphai(N), beta(N);
  std::vector<int> scal(N), signature(P, 1), qind(P, 0), iwork(std::max(1, 2 * P) + N + 8);
  const int liwork = static_cast<int>(iwork.size());
  std::vector<double> qz_work(static_cast<std::size_t>(std::max({1, 2 * N, 8 * P})) + P + 16);
  const int ldwork = static_cast<int>(qz_work.size());
  const int hessenberg_index = 1;
  int iwarn = 0;
  const char job = 'S', defl = 'C';
  mb03bd_(&job, &defl, &compz, qind.data(), &P, &N, &hessenberg_index, &ilo, &ihi, signature.data(),
          a.data(), &N, &N, z.data(), &ldz, &ldz, alphar.data(), alphai.data(), beta.data(),
          scal.data(), iwork.data(), &liwork, qz_work.data(), &ldwork, &iwarn, &info, 1, 1, 1);
  if (info > 0)
    throw LinalgError("periodic_schur: SLICOT MB03BD (periodic QZ) did not converge (" +
                      std::to_string(info) + " of " + std::to_string(N) +
                      " eigenvalues unresolved)");
  if (info < 0)
    throw LinalgError("periodic_schur: SLICOT MB03BD rejected argument " + std::to_string(-info));

  auto T = [&](int j, int r, int c) -> double {
    return a[j * block + static_cast<std::size_t>(c) * N + r];
  };
  auto one_by_one = [&](int i) {
    double log_modulus = 0.0;
    bool negative = false;
    for (int j = 0; j < P; ++j) {
      const double d = T(j, i, i);
      log_modulus += std::log(std::abs(d));  // −∞ for an exactly singular factor
      if (d < 0.0) negative = !negative;
    }
    return LogEigenvalue{log_modulus, negative ? pi : 0.0};
  };
  result.eigenvalues.resize(N);
  const double ln2 = std::log(2.0);
  for (int i = 0; i < N;) {
    const bool block_pair = i + 1 < N && T(0, i + 1, i) != 0.0;
    if (!block_pair) {
      // 1×1: the log-sum of the diagonal entries is exact to rounding in every factor.
      result.eigenvalues[i] = one_by_one(i);
      i += 1;
      continue;
    }
    // 2×2 block of the quasi-triangular factor: MB03BD's scaled eigenvalues, unless it warned
    // that it could not resolve this block (iwarn ≥ i), then the renormalised block product.
    const bool trusted = iwarn == 0 || i + 1 > iwarn + 1;
    LogEigenvalue first, second;
    if (trusted && beta[i] != 0.0 && beta[i + 1] != 0.0) {
      auto from_scaled = [&](int k) {
        std::complex<double> alpha(alphar[k], alphai[k]);
        // An imaginary part at rounding level is a real eigenvalue (a 2×2 block may hold two).
        if (std::abs(alpha.imag()) <=
            8.0 * std::numeric_limits<double>::epsilon() * std::abs(alpha.real()))
          alpha.imag(0.0);
        return LogEigenvalue{std::log(std::abs(alpha) / std::abs(beta[k])) + scal[k] * ln2,
                             std::arg(alpha * (beta[k] < 0.0 ? -1.0 : 1.0))};
      };
      first = from_scaled(i);
      second = from_scaled(i + 1);
      auto is_complex = [](const LogEigenvalue& e) {
        return e.argument != 0.0 && std::abs(e.argument) != pi;
      };
      const bool both_complex = is_complex(first) && is_complex(second);
      const double gap = std::abs(first.log_modulus - second.log_modulus);
      if (both_complex && gap <= 1e-10 * std::max(1.0, std::abs(first.log_modulus))) {
        // A conjugate pair has one modulus; MB03BD scales the two members separately.
        const double log_modulus = 0.5 * (first.log_modulus + second.log_modulus);
        const double argument = std::abs(first.argument);
        first = {log_modulus, argument};
        second = {log_modulus, -argument};
      }
    } else {
      std::vector<Eigen::Matrix2d> blocks(P);
      for (int j = 0; j < P; ++j)
        blocks[j] << T(j, i, i), T(j, i, i + 1), (j == 0 ? T(0, i + 1, i) : 0.0),
            T(j, i + 1, i + 1);
      const ScaledBlock product = block_product(blocks);
      if (product.discriminant() < 0.0) {
        complex_pair(product, first, second);
      } else {
        first = one_by_one(i);
        second = one_by_one(i + 1);
      }
    }
    if (first.argument < second.argument) std::swap(first, second);
    result.eigenvalues[i] = first;
    result.eigenvalues[i + 1] = second;
    i += 2;
  }

  // The argument is in (−π, π]: a negative real eigenvalue whose imaginary part is −0.0 gets π.
  for (LogEigenvalue& e : result.eigenvalues)
    if (e.argument <= -pi) e.argument = pi;

  if (options.compute_schur_factors) {
    result.T.resize(P);
    result.Z.resize(P);
    for (int j = 0; j < P; ++j) {
      result.T[j] = Eigen::Map<const Eigen::MatrixXd>(a.data() + j * block, N, N);
      result.Z[j] = Eigen::Map<const Eigen::MatrixXd>(z.data() + j * block, N, N);
      // Below-diagonal entries are not part of the triangular factors (T[0] keeps its 2×2 blocks).
      for (int c = 0; c < N; ++c)
        for (int r = c + 1; r < N; ++r)
          if (j > 0 || r > c + 1 || T(0, r, c) == 0.0) result.T[j](r, c) = 0.0;
    }
  }
  return result;
}

}  // namespace floquet::linalg
