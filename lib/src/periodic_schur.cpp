#include "floquet/linalg/periodic_schur.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include "floquet/constants.hpp"
#include "floquet/linalg/errors.hpp"
#include "lapack_api.hpp"

namespace floquet::linalg {
namespace {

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

void validate_factors(const std::vector<Eigen::MatrixXd>& factors) {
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
}

// The factors in SLICOT's column-major storage a[j·n² …] for A_j, j = 1..p, with the periodic
// Schur form computed in place and the orthogonal factors in z (when wanted).
struct PeriodicSchurWork {
  int n = 0, p = 0;
  std::size_t block = 0;  // n²
  std::vector<double> a, z;
  std::vector<double> alphar, alphai, beta;  // MB03BD's scaled eigenvalues
  std::vector<int> scal;
  int iwarn = 0;  // MB03BD: eigenvalues from iwarn on may be inaccurate (0: none)
  bool with_factors = false;

  double T(int j, int r, int c) const { return a[j * block + static_cast<std::size_t>(c) * n + r]; }
};

// SLICOT's A_j (j = 1..p) is factors[p − j]: its product A_1 ⋯ A_p equals ours.
PeriodicSchurWork load_factors(const std::vector<Eigen::MatrixXd>& factors, bool with_factors) {
  PeriodicSchurWork w;
  w.n = static_cast<int>(factors.front().rows());
  w.p = static_cast<int>(factors.size());
  w.block = static_cast<std::size_t>(w.n) * w.n;
  w.with_factors = with_factors;
  w.a.resize(w.block * w.p);
  for (int j = 0; j < w.p; ++j)
    std::copy(factors[w.p - 1 - j].data(), factors[w.p - 1 - j].data() + w.block,
              w.a.begin() + j * w.block);
  return w;
}

// Periodic Hessenberg reduction (MB03VD) and, with factors, the orthogonal Q_j (MB03VY). Then the
// reflectors MB03VD leaves below the Hessenberg/triangular parts are cleared, as MB03BD wants.
void hessenberg_reduction(PeriodicSchurWork& w) {
  const int N = w.n, P = w.p, ilo = 1, ihi = N, ldtau = std::max(1, N - 1);
  std::vector<double> tau(static_cast<std::size_t>(ldtau) * P, 0.0);
  std::vector<double> dwork(static_cast<std::size_t>(std::max(N, N + P)) + 16);
  int info = 0;
  detail::lapack_api().mb03vd(&N, &P, &ilo, &ihi, w.a.data(), &N, &N, tau.data(), &ldtau,
                              dwork.data(), &info);
  if (info != 0)
    throw LinalgError("periodic_schur: SLICOT MB03VD failed (info = " + std::to_string(info) + ")");
  if (w.with_factors) {
    w.z = w.a;  // MB03VY builds Q_j from the reflectors left below the diagonals
    const int ldwork = static_cast<int>(dwork.size());
    detail::lapack_api().mb03vy(&N, &P, &ilo, &ihi, w.z.data(), &N, &N, tau.data(), &ldtau,
                                dwork.data(), &ldwork, &info);
    if (info != 0)
      throw LinalgError("periodic_schur: SLICOT MB03VY failed (info = " + std::to_string(info) +
                        ")");
  } else {
    w.z.assign(1, 0.0);
  }
  for (int j = 0; j < P; ++j)
    for (int c = 0; c < N; ++c)
      for (int r = c + (j == 0 ? 2 : 1); r < N; ++r)
        w.a[j * w.block + static_cast<std::size_t>(c) * N + r] = 0.0;
}

// Periodic QZ (MB03BD) rather than MB03WD: MB03WD forms products of diagonal entries across all
// factors inside its iteration and loses backward stability (residuals of 5e-2 were observed for
// n = 3, p = 40 with a growth of e^{±1} per factor), while MB03BD deflates on the individual
// factors and returns each eigenvalue as (α_r + iα_i)/β · 2^scal, free of over- and underflow.
void periodic_qz(PeriodicSchurWork& w) {
  const int N = w.n, P = w.p, ilo = 1, ihi = N;
  w.alphar.resize(N), w.alphai.resize(N), w.beta.resize(N), w.scal.resize(N);
  std::vector<int> signature(P, 1), qind(P, 0), iwork(std::max(1, 2 * P) + N + 8);
  const int liwork = static_cast<int>(iwork.size());
  std::vector<double> qz_work(static_cast<std::size_t>(std::max({1, 2 * N, 8 * P})) + P + 16);
  const int ldwork = static_cast<int>(qz_work.size());
  const int hessenberg_index = 1;
  const int ldz = w.with_factors ? N : 1;
  int info = 0;
  const char job = 'S', defl = 'C', compz = w.with_factors ? 'U' : 'N';
  detail::lapack_api().mb03bd(
      &job, &defl, &compz, qind.data(), &P, &N, &hessenberg_index, &ilo, &ihi, signature.data(),
      w.a.data(), &N, &N, w.z.data(), &ldz, &ldz, w.alphar.data(), w.alphai.data(), w.beta.data(),
      w.scal.data(), iwork.data(), &liwork, qz_work.data(), &ldwork, &w.iwarn, &info, 1, 1, 1);
  if (info > 0)
    throw LinalgError("periodic_schur: SLICOT MB03BD (periodic QZ) did not converge (" +
                      std::to_string(info) + " of " + std::to_string(N) +
                      " eigenvalues unresolved)");
  if (info < 0)
    throw LinalgError("periodic_schur: SLICOT MB03BD rejected argument " + std::to_string(-info));
}

// A 1×1 diagonal position: the log-sum of the diagonal entries is exact to rounding in every
// factor (−∞ for an exactly singular factor).
LogEigenvalue one_by_one(const PeriodicSchurWork& w, int i) {
  double log_modulus = 0.0;
  bool negative = false;
  for (int j = 0; j < w.p; ++j) {
    const double d = w.T(j, i, i);
    log_modulus += std::log(std::abs(d));
    if (d < 0.0) negative = !negative;
  }
  return LogEigenvalue{log_modulus, negative ? pi : 0.0};
}

// MB03BD's scaled eigenvalue k; an imaginary part at rounding level is a real eigenvalue (a 2×2
// block may hold two).
LogEigenvalue from_scaled(const PeriodicSchurWork& w, int k) {
  std::complex<double> alpha(w.alphar[k], w.alphai[k]);
  if (std::abs(alpha.imag()) <=
      8.0 * std::numeric_limits<double>::epsilon() * std::abs(alpha.real()))
    alpha.imag(0.0);
  return LogEigenvalue{std::log(std::abs(alpha) / std::abs(w.beta[k])) + w.scal[k] * std::log(2.0),
                       std::arg(alpha * (w.beta[k] < 0.0 ? -1.0 : 1.0))};
}

// The two eigenvalues of the 2×2 block at (i, i) of the quasi-triangular factor: MB03BD's scaled
// eigenvalues, unless it warned that it could not resolve this block (iwarn ≥ i), then the
// renormalised block product. Positive argument first.
std::pair<LogEigenvalue, LogEigenvalue> block_pair_eigenvalues(const PeriodicSchurWork& w, int i) {
  const bool trusted = w.iwarn == 0 || i + 1 > w.iwarn + 1;
  LogEigenvalue first, second;
  if (trusted && w.beta[i] != 0.0 && w.beta[i + 1] != 0.0) {
    first = from_scaled(w, i);
    second = from_scaled(w, i + 1);
    auto is_complex = [](const LogEigenvalue& e) {
      return e.argument != 0.0 && std::abs(e.argument) != pi;
    };
    const double gap = std::abs(first.log_modulus - second.log_modulus);
    if (is_complex(first) && is_complex(second) &&
        gap <= 1e-10 * std::max(1.0, std::abs(first.log_modulus))) {
      // A conjugate pair has one modulus; MB03BD scales the two members separately.
      const double log_modulus = 0.5 * (first.log_modulus + second.log_modulus);
      const double argument = std::abs(first.argument);
      first = {log_modulus, argument};
      second = {log_modulus, -argument};
    }
  } else {
    std::vector<Eigen::Matrix2d> blocks(w.p);
    for (int j = 0; j < w.p; ++j)
      blocks[j] << w.T(j, i, i), w.T(j, i, i + 1), (j == 0 ? w.T(0, i + 1, i) : 0.0),
          w.T(j, i + 1, i + 1);
    const ScaledBlock product = block_product(blocks);
    if (product.discriminant() < 0.0) {
      complex_pair(product, first, second);
    } else {
      first = one_by_one(w, i);
      second = one_by_one(w, i + 1);
    }
  }
  if (first.argument < second.argument) std::swap(first, second);
  return {first, second};
}

std::vector<LogEigenvalue> eigenvalues_of(const PeriodicSchurWork& w) {
  std::vector<LogEigenvalue> values(w.n);
  for (int i = 0; i < w.n;) {
    if (i + 1 < w.n && w.T(0, i + 1, i) != 0.0) {
      std::tie(values[i], values[i + 1]) = block_pair_eigenvalues(w, i);
      i += 2;
    } else {
      values[i] = one_by_one(w, i);
      i += 1;
    }
  }
  // The argument is in (−π, π]: a negative real eigenvalue whose imaginary part is −0.0 gets π.
  for (LogEigenvalue& e : values)
    if (e.argument <= -pi) e.argument = pi;
  return values;
}

// T_j and Z_j as matrices; below-diagonal entries are not part of the triangular factors (T[0]
// keeps its 2×2 blocks).
void extract_schur_factors(const PeriodicSchurWork& w, PeriodicSchurResult& result) {
  const int N = w.n;
  result.T.resize(w.p);
  result.Z.resize(w.p);
  for (int j = 0; j < w.p; ++j) {
    result.T[j] = Eigen::Map<const Eigen::MatrixXd>(w.a.data() + j * w.block, N, N);
    result.Z[j] = Eigen::Map<const Eigen::MatrixXd>(w.z.data() + j * w.block, N, N);
    for (int c = 0; c < N; ++c)
      for (int r = c + 1; r < N; ++r)
        if (j > 0 || r > c + 1 || w.T(0, r, c) == 0.0) result.T[j](r, c) = 0.0;
  }
}

}  // namespace

std::complex<double> LogEigenvalue::value() const {
  return std::exp(log());
}

PeriodicSchurResult periodic_schur(const std::vector<Eigen::MatrixXd>& factors,
                                   const PeriodicSchurOptions& options) {
  validate_factors(factors);
  PeriodicSchurResult result;
  if (factors.front().rows() == 0) return result;
  PeriodicSchurWork work = load_factors(factors, options.compute_schur_factors);
  hessenberg_reduction(work);
  periodic_qz(work);
  result.eigenvalues = eigenvalues_of(work);
  if (options.compute_schur_factors) extract_schur_factors(work, result);
  return result;
}

}  // namespace floquet::linalg
