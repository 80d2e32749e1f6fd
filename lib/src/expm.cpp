#include "floquet/linalg/expm.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "floquet/linalg/errors.hpp"
#include "floquet/linalg/product.hpp"
#include "lapack_api.hpp"

namespace floquet::linalg {

namespace {

// Higham (2005), Table 2.3: the largest ‖A‖₁ for which the degree-m Padé approximant has backward
// error below the unit roundoff.
constexpr double theta3 = 1.495585217958292e-2;
constexpr double theta5 = 2.539398330063230e-1;
constexpr double theta7 = 9.504178996162932e-1;
constexpr double theta9 = 2.097847961257068e0;
constexpr double theta13 = 5.371920351148152e0;

// Numerator coefficients b_k of the diagonal Padé approximants r_m = p_m(A) / p_m(−A).
constexpr double b3[] = {120.0, 60.0, 12.0, 1.0};
constexpr double b5[] = {30240.0, 15120.0, 3360.0, 420.0, 30.0, 1.0};
constexpr double b7[] = {17297280.0, 8648640.0, 1995840.0, 277200.0, 25200.0, 1512.0, 56.0, 1.0};
constexpr double b9[] = {17643225600.0, 8821612800.0, 2075673600.0, 302702400.0, 30270240.0,
                         2162160.0,     110880.0,     3960.0,       90.0,        1.0};
constexpr double b13[] = {64764752532480000.0,
                          32382376266240000.0,
                          7771770303897600.0,
                          1187353796428800.0,
                          129060195264000.0,
                          10559470521600.0,
                          670442572800.0,
                          33522128640.0,
                          1323241920.0,
                          40840800.0,
                          960960.0,
                          16380.0,
                          182.0,
                          1.0};

// U (odd part, times A) and V (even part) of p_m(A) for m ≤ 9, from the even powers.
template <class Matrix>
void odd_even_parts(const Matrix& A, const double* b, int m, BasicExpmWorkspace<Matrix>& w) {
  const Eigen::Index n = A.rows();
  const Matrix* powers[] = {nullptr, &w.A2, &w.A4, &w.A6};
  w.T.setIdentity(n, n);
  w.T *= b[1];
  w.V.setIdentity(n, n);
  w.V *= b[0];
  for (int k = 1; 2 * k <= m - 1; ++k) {
    if (k <= 3) {
      w.T.noalias() += b[2 * k + 1] * *powers[k];
      w.V.noalias() += b[2 * k] * *powers[k];
    } else {  // k = 4 (m = 9): A8 = A4²
      multiply_into(w.A4, w.A4, w.U);
      w.T.noalias() += b[9] * w.U;
      w.V.noalias() += b[8] * w.U;
    }
  }
  multiply_into(A, w.T, w.U);
}

// The degree chosen by small_norm_degree() and the even powers it formed.
struct DegreeChoice {
  int degree = 0;         // 3, 5, 7, 9; 0: degree 13 with scaling
  int powers_formed = 1;  // 1: A2; 2: A2, A4; 3: A2, A4, A6 (in the workspace)
};

// The degree 3, 5, 7 or 9 whose Padé approximant has backward error below u, if one has. The
// degree is chosen from d_k = ‖A^k‖₁^{1/k} rather than ‖A‖₁ (Al-Mohy & Higham 2009): the
// backward error of degree m is bounded by its series at max(d_4, d_6) for degrees 3 and 5 and
// max(d_6, d_8) for 7 and 9, which for the steps of a Magnus rule is several times below ‖A‖₁
// and saves one or two products. Unlike their algorithm, which estimates the norms of the
// unformed powers, the d_k used here are upper bounds from the formed ones (‖A⁶‖ ≤ ‖A⁴‖‖A²‖,
// ‖A⁸‖ ≤ ‖A⁶‖‖A²‖, d_4, d_6 ≤ d_2), and every η is capped by ‖A‖₁, which bounds every d_k: in
// exact arithmetic the choice is never less safe than Higham (2005)'s. Two things that analysis
// covered are left to the tests instead
// (Expm.DegreeFromThePowersSavesProductsWithoutLosingAccuracy, against extended precision): their
// test ℓ(A, m) on ‖|A|^{2m+1}‖₁, which guards the rounding errors of evaluating r_m when |A|'s
// powers are far above A's, and the conditioning of q_m(A), which Higham (2005) bounds for ‖A‖₁ ≤
// θ_m. On the Magnus steps of a random dense model (n = 200) ℓ would reject degree 5 for degree 7,
// whose exponents agree with degree 5's to 7e-15. a4_formed: A⁴ is in the workspace already (from
// a Taylor choice that did not suffice). The early returns with A⁴ formed but not A⁶ cannot occur
// with it today (the Taylor choice forms A⁴ only when d₂ ≤ 2θ_30 < 2θ_13), but they are handled.
template <class Matrix>
DegreeChoice small_norm_degree(double norm, BasicExpmWorkspace<Matrix>& w, bool a4_formed) {
  const auto one_norm = [](const Matrix& X) { return X.cwiseAbs().colwise().sum().maxCoeff(); };
  const int formed = a4_formed ? 2 : 1;
  const double a2 = one_norm(w.A2);
  if (std::min(norm, std::sqrt(a2)) <= theta3) return {3, formed};
  // d_2 beyond 2θ13: degree 13, as Higham (2005) chooses (a nilpotent-like A with tiny A⁴ could
  // take a lower degree, at the price of two products here for every other A).
  if (std::sqrt(a2) > 2.0 * theta13) return {0, formed};
  if (!a4_formed) multiply_into(w.A2, w.A2, w.A4);
  const double a4 = one_norm(w.A4);
  const double eta5 = std::min(norm, std::max(std::pow(a4, 0.25), std::pow(a4 * a2, 1.0 / 6.0)));
  if (eta5 <= theta5) return {5, 2};
  multiply_into(w.A4, w.A2, w.A6);
  const double a6 = one_norm(w.A6);
  const double d8 = std::min(std::pow(a4, 0.25), std::pow(a6 * a2, 1.0 / 8.0));
  const double eta7 = std::min(norm, std::max(std::pow(a6, 1.0 / 6.0), d8));
  if (eta7 <= theta7) return {7, 3};
  if (eta7 <= theta9) return {9, 3};
  return {0, 3};
}

// result = (V − U)⁻¹ (V + U), with T = V − U on entry (overwritten): LAPACK's dgesv (OpenBLAS,
// blocked) for large n as the products (floquet/linalg/product.hpp), Eigen's LU below.
void solve_pade_system(BasicExpmWorkspace<Eigen::MatrixXd>& w, Eigen::MatrixXd& result) {
  const int n = static_cast<int>(w.T.rows());
  if (!detail::blas_product(n, n, n)) {
    w.lu.compute(w.T);
    w.T = w.V + w.U;
    result = w.lu.solve(w.T);
    return;
  }
  result = w.V + w.U;
  w.pivots.resize(n);
  const int info =
      detail::lapack_api().dgesv(n, n, w.T.data(), n, w.pivots.data(), result.data(), n);
  if (info != 0)  // q_m(A) is nonsingular for the norms each degree is used at (Higham 2005)
    throw LinalgError(
        "expm: LAPACK dgesv failed on the Padé denominator (info = " + std::to_string(info) + ")");
}

// The truncated Taylor series T_m(A) = Σ_{k≤m} A^k / k! at the degrees Paterson–Stockmeyer
// evaluates in the fewest products: m = s r from the powers A², …, A^s (s − 1 products) and r − 1
// Horner steps in A^s. θ_m: T_m(A) = exp(A + ΔA) with ‖ΔA‖ ≤ u ‖A‖ when α_p(A) ≤ θ_m (Al-Mohy &
// Higham 2011, Theorem 4.2), where α_p(A) = max(d_p, d_{p+1}), d_k = ‖A^k‖₁^{1/k}, for any p with
// p (p − 1) ≤ m + 1; `p` is the largest such p. θ_m is the root of h̃_{m+1}(θ)/θ = u = 2^-53, with
// h̃ the series of |coefficients| of log(e^{−x} T_m(x)) (their §3), computed to 60 digits with
// mpmath and rounded down (Higham and Al-Mohy's three-digit values, "Computing matrix functions",
// Acta Numerica 2010, Table A.3, are these rounded to three digits, within 0.13 %).
struct TaylorDegree {
  int m, s, p;
  double theta;
};
constexpr TaylorDegree taylor_degrees[] = {{6, 3, 3, 9.0656564e-3},  {9, 3, 3, 8.9577602e-2},
                                           {12, 4, 4, 2.9961589e-1}, {16, 4, 4, 7.8028742e-1},
                                           {20, 5, 5, 1.4382525},    {25, 5, 5, 2.4285825},
                                           {30, 5, 6, 3.5396663}};
// 1/k! for k = 0, …, 30, each the double nearest the exact fraction.
constexpr double taylor_factorials_inverse[] = {1.0,
                                                1.0,
                                                0.5,
                                                0.16666666666666666,
                                                0.041666666666666664,
                                                0.008333333333333333,
                                                0.001388888888888889,
                                                0.0001984126984126984,
                                                2.48015873015873e-05,
                                                2.7557319223985893e-06,
                                                2.755731922398589e-07,
                                                2.505210838544172e-08,
                                                2.08767569878681e-09,
                                                1.6059043836821613e-10,
                                                1.1470745597729725e-11,
                                                7.647163731819816e-13,
                                                4.779477332387385e-14,
                                                2.8114572543455206e-15,
                                                1.5619206968586225e-16,
                                                8.22063524662433e-18,
                                                4.110317623312165e-19,
                                                1.9572941063391263e-20,
                                                8.896791392450574e-22,
                                                3.868170170630684e-23,
                                                1.6117375710961184e-24,
                                                6.446950284384474e-26,
                                                2.4795962632247976e-27,
                                                9.183689863795546e-29,
                                                3.279889237069838e-30,
                                                1.1309962886447716e-31,
                                                3.7699876288159054e-33};

struct TaylorChoice {
  const TaylorDegree* degree = nullptr;
  bool a4_formed = false;  // for the Padé algorithm when `degree` is nullptr
};

// The Taylor degree whose bound A meets, forming A³, A⁴ and A⁵ in the workspace as the candidates
// need them (A² is formed); `degree` nullptr when degree 30 does not suffice either, and at once
// when d₂ is beyond 2θ_30 (then no power is formed: most such A need the Padé algorithm's
// scaling). The d_k are those of the formed powers, or upper bounds from them (‖A^{a+b}‖ ≤
// ‖A^a‖ ‖A^b‖); α only decreases from one degree to the next, since a degree admits every p of
// the degrees below it.

template <class Matrix>
TaylorChoice taylor_degree(const Matrix& A, double norm, BasicExpmWorkspace<Matrix>& w) {
  const auto one_norm = [](const Matrix& X) { return X.cwiseAbs().colwise().sum().maxCoeff(); };
  const auto root = [](double x, double k) { return std::pow(x, 1.0 / k); };
  TaylorChoice choice;
  const double a1 = norm, a2 = one_norm(w.A2);
  if (std::sqrt(a2) > 2.0 * taylor_degrees[std::size(taylor_degrees) - 1].theta) return choice;
  multiply_into(w.A2, A, w.A3);
  const double a3 = one_norm(w.A3);
  double a4 = a2 * a2, a5 = 0.0, a6 = 0.0;
  bool a5_formed = false;
  double alpha = std::min(a1, std::max(root(a3, 3), root(std::min(a4, a3 * a1), 4)));
  for (const TaylorDegree& degree : taylor_degrees) {
    if (degree.p >= 4 && !choice.a4_formed) {
      multiply_into(w.A2, w.A2, w.A4);
      a4 = one_norm(w.A4);
      alpha = std::min(alpha, std::max(root(a4, 4), root(std::min(a4 * a1, a3 * a2), 5)));
      choice.a4_formed = true;
    }
    if (degree.p >= 5 && !a5_formed) {
      multiply_into(w.A4, A, w.A5);
      a5 = one_norm(w.A5);
      a5_formed = true;
      a6 = std::min({a4 * a2, a5 * a1, a3 * a3});  // a bound of ‖A⁶‖
      alpha = std::min(alpha, std::max(root(a5, 5), root(a6, 6)));
    }
    if (degree.p == 6)
      alpha = std::min(alpha, std::max(root(a6, 6), root(std::min(a5 * a2, a4 * a3), 7)));
    if (alpha <= degree.theta) {
      choice.degree = &degree;
      return choice;
    }
  }
  return choice;
}

// result = T_m(A) for the chosen degree, from the powers taylor_degree() formed: with
// B_k = Σ_{j<s} A^j / (s k + j)!, T_m = B_0 + A^s (B_1 + A^s (… (B_{r−1} + A^s / m!))).
template <class Matrix>
void taylor_series(const Matrix& A, const TaylorDegree& degree, Matrix& result,
                   BasicExpmWorkspace<Matrix>& w) {
  const double* c = taylor_factorials_inverse;
  const Matrix* powers[] = {nullptr, &A, &w.A2, &w.A3, &w.A4, &w.A5};
  const int s = degree.s, r = degree.m / degree.s;
  // X += B_k (B_k's identity term on the diagonal).
  const auto add_block = [&](Matrix& X, int k) {
    const double* b = c + s * k;
    if (s == 3)
      X.noalias() += b[1] * A + b[2] * w.A2;
    else if (s == 4)
      X.noalias() += b[1] * A + b[2] * w.A2 + b[3] * w.A3;
    else
      X.noalias() += b[1] * A + b[2] * w.A2 + b[3] * w.A3 + b[4] * w.A4;
    X.diagonal().array() += b[0];
  };
  w.T = c[degree.m] * *powers[s];
  add_block(w.T, r - 1);
  for (int k = r - 2; k >= 0; --k) {
    multiply_into(*powers[s], w.T, w.U);
    w.T.swap(w.U);
    add_block(w.T, k);
  }
  result.swap(w.T);
}

// The even and odd parts of r_13(A / 2^s) (Higham 2005) into w.V and w.U; returns s. `result` is
// scratch for the scaled A; the powers in the workspace (A², and A⁴, A⁶ as `choice` formed them)
// are scaled with it.
template <class Matrix>
int degree13_parts(const Matrix& A_in, double norm, const DegreeChoice& choice, Matrix& result,
                   BasicExpmWorkspace<Matrix>& w) {
  const int squarings = std::max(0, static_cast<int>(std::ceil(std::log2(norm / theta13))));
  const Matrix* A = &A_in;
  if (squarings > 0) {  // scaling by 2^-s is exact
    result = std::ldexp(1.0, -squarings) * A_in;
    w.A2 *= std::ldexp(1.0, -2 * squarings);
    if (choice.powers_formed >= 2) w.A4 *= std::ldexp(1.0, -4 * squarings);
    if (choice.powers_formed >= 3) w.A6 *= std::ldexp(1.0, -6 * squarings);
    A = &result;
  }
  if (choice.powers_formed < 2) multiply_into(w.A2, w.A2, w.A4);
  if (choice.powers_formed < 3) multiply_into(w.A4, w.A2, w.A6);
  const double* b = b13;
  w.T = b[13] * w.A6 + b[11] * w.A4 + b[9] * w.A2;
  multiply_into(w.A6, w.T, w.U);
  w.U += b[7] * w.A6 + b[5] * w.A4 + b[3] * w.A2;
  w.U.diagonal().array() += b[1];
  multiply_into(*A, w.U, w.T);  // T = U13 (odd part)
  w.V = b[12] * w.A6 + b[10] * w.A4 + b[8] * w.A2;
  multiply_into(w.A6, w.V, w.U);
  w.U += b[6] * w.A6 + b[4] * w.A4 + b[2] * w.A2;
  w.U.diagonal().array() += b[0];
  w.V.swap(w.U);  // V = V13
  w.U.swap(w.T);  // U = U13
  return squarings;
}

// The Padé algorithm on A with ‖A‖₁ = norm and A² (and A⁴ when a4_formed) in the workspace.
template <class Matrix>
ExpmInfo pade_exponential(const Matrix& A, double norm, bool a4_formed, Matrix& result,
                          BasicExpmWorkspace<Matrix>& w) {
  ExpmInfo info;
  const DegreeChoice choice = small_norm_degree(norm, w, a4_formed);
  if (choice.degree > 0) {
    const double* b = choice.degree == 3   ? b3
                      : choice.degree == 5 ? b5
                      : choice.degree == 7 ? b7
                                           : b9;
    info.pade_degree = choice.degree;
    odd_even_parts(A, b, info.pade_degree, w);
  } else {
    info.pade_degree = 13;
    info.squarings = degree13_parts(A, norm, choice, result, w);
  }
  // r = (V − U)⁻¹ (V + U). Fixed sizes (N ≤ 4) take Eigen's closed-form inverse: V − U = q_m(A)
  // is well conditioned for the ‖A‖ each degree is used at (Higham 2005), and for N = 2 the
  // generic triangular solves cost more than the rest of the exponential.
  w.T = w.V - w.U;
  // Only an A whose powers overflow before the scaling gets here with non-finite entries (‖A‖₁
  // beyond ~1e154); LAPACK's solve would not say so.
  if (!w.T.allFinite())
    throw LinalgError("expm: the Padé denominator is not finite (‖A‖₁ = " + std::to_string(norm) +
                      " overflows its powers)");
  if constexpr (Matrix::RowsAtCompileTime == Eigen::Dynamic) {
    result.resize(A.rows(), A.cols());
    solve_pade_system(w, result);
  } else {
    result.noalias() = w.T.inverse() * (w.V + w.U);
  }
  for (int k = 0; k < info.squarings; ++k) {
    multiply_into(result, result, w.T);
    result.swap(w.T);
  }
  return info;
}

// expm_into() for any Eigen matrix type: the Taylor series when `approximant` allows it and its
// degree 30 suffices, else the Padé algorithm (which reuses the powers the Taylor choice formed).
template <class Matrix>
ExpmInfo exponential(const Matrix& A, Matrix& result, BasicExpmWorkspace<Matrix>& w,
                     ExpmApproximant approximant = ExpmApproximant::pade) {
  if (A.rows() != A.cols()) throw std::invalid_argument("expm: matrix is not square");
  const Eigen::Index n = A.rows();
  if (n == 0) {
    if constexpr (Matrix::RowsAtCompileTime == Eigen::Dynamic) result.resize(0, 0);
    return {};
  }
  const double norm = A.cwiseAbs().colwise().sum().maxCoeff();
  if (!std::isfinite(norm)) throw std::invalid_argument("expm: matrix has non-finite entries");
  multiply_into(A, A, w.A2);
  const bool try_taylor = approximant == ExpmApproximant::taylor ||
                          (approximant == ExpmApproximant::automatic && n <= taylor_size_limit);
  TaylorChoice taylor;
  if (try_taylor) {
    taylor = taylor_degree(A, norm, w);
    if (taylor.degree != nullptr) {
      ExpmInfo info;
      info.taylor_degree = taylor.degree->m;
      taylor_series(A, *taylor.degree, result, w);
      return info;
    }
  }
  return pade_exponential(A, norm, taylor.a4_formed, result, w);
}

}  // namespace

ExpmInfo expm_into(const Eigen::MatrixXd& A, Eigen::MatrixXd& result, ExpmWorkspace& workspace,
                   ExpmApproximant approximant) {
  return exponential(A, result, workspace, approximant);
}

template <int N>
ExpmInfo expm_into(const Eigen::Matrix<double, N, N>& A, Eigen::Matrix<double, N, N>& result,
                   FixedExpmWorkspace<N>& workspace) {
  return exponential(A, result, workspace);
}

template ExpmInfo expm_into(const Eigen::Matrix2d&, Eigen::Matrix2d&, FixedExpmWorkspace<2>&);
template ExpmInfo expm_into(const Eigen::Matrix3d&, Eigen::Matrix3d&, FixedExpmWorkspace<3>&);
template ExpmInfo expm_into(const Eigen::Matrix4d&, Eigen::Matrix4d&, FixedExpmWorkspace<4>&);

Eigen::MatrixXd expm(const Eigen::MatrixXd& A) {
  ExpmWorkspace workspace;
  Eigen::MatrixXd result;
  expm_into(A, result, workspace);
  return result;
}

Eigen::MatrixXd PrecisionExpResult::value() const {
  Eigen::MatrixXd T = increment;
  T.diagonal().array() += 1.0;
  return T;
}

PrecisionExpResult precise_expm(const Eigen::MatrixXd& A, double tau,
                                const PrecisionExpOptions& options) {
  if (A.rows() != A.cols()) throw std::invalid_argument("precise_expm: matrix is not square");
  if (!std::isfinite(tau)) throw std::invalid_argument("precise_expm: tau is not finite");
  int halvings = options.halvings;
  if (halvings <= 0) {
    // Zhong's N = 20 is tuned for ‖Aτ‖ ≈ 1: keep the sub-step norm at or below 2^-20 for any norm.
    const double norm = (A * tau).cwiseAbs().colwise().sum().maxCoeff();
    halvings = 20;
    if (norm > 1.0) halvings += static_cast<int>(std::ceil(std::log2(norm)));
  }
  const Eigen::MatrixXd X = A * std::ldexp(tau, -halvings);
  const Eigen::MatrixXd X2 = X * X;
  // T_a = X + X² (I + X/3 + X²/12) / 2 = X + X²/2 + X³/6 + X⁴/24.
  Eigen::MatrixXd inner = X / 3.0 + X2 / 12.0;
  inner.diagonal().array() += 1.0;
  Eigen::MatrixXd Ta = X + 0.5 * (X2 * inner);
  for (int i = 0; i < halvings; ++i)
    Ta = 2.0 * Ta + Ta * Ta;
  return PrecisionExpResult{std::move(Ta), halvings};
}

}  // namespace floquet::linalg
