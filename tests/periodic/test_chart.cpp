// Stability charts: exact exponents on an LTI family, the Mathieu tongue structure, determinism
// over threads and parts, warm starts, errors.
#include "floquet/chart.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "floquet/errors.hpp"

namespace floquet {
namespace {

constexpr double pi = 3.141592653589793;

// x' = [[a, 1], [0, b]] x: exponents a and b exactly.
PeriodicMatrix triangular(const std::vector<double>& v) {
  return PeriodicMatrix::constant(2.0, (Eigen::Matrix2d() << v[0], 1.0, 0.0, v[1]).finished());
}

// Undamped Mathieu x'' + (a − 2q cos 2t) x = 0, P = π.
PeriodicMatrix mathieu(const std::vector<double>& v) {
  Eigen::Matrix2d A0, C;
  A0 << 0, 1, -v[0], 0;
  C << 0, 0, 2.0 * v[1], 0;
  return PeriodicMatrix::harmonic(pi, A0, {{1, C, Eigen::Matrix2d::Zero()}});
}

TEST(ChartAxis, EndsAreExact) {
  const ChartAxis axis{"q", 0.1, 0.7, 7};
  EXPECT_EQ(axis.value(0), 0.1);
  EXPECT_EQ(axis.value(6), 0.7);
  EXPECT_NEAR(axis.value(3), 0.4, 1e-15);
  EXPECT_EQ((ChartAxis{"a", 2.0, 5.0, 1}).value(0), 2.0);
}

TEST(Chart, ExactExponentsOfAnLtiFamilyInGridOrder) {
  const std::vector<ChartAxis> axes{{"a", -1.0, 0.5, 4}, {"b", -2.0, -0.5, 3}};
  const Chart chart = compute_chart(triangular, axes);
  ASSERT_EQ(chart.points.size(), 12u);
  EXPECT_EQ(chart.status, Status::converged);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) {
      const ChartPoint& p = chart.points[static_cast<std::size_t>(i * 3 + j)];
      const double a = axes[0].value(i), b = axes[1].value(j);
      ASSERT_EQ(p.values, (std::vector<double>{a, b}));
      EXPECT_NEAR(p.max_real_exponent, std::max(a, b), 1e-12);
      EXPECT_NEAR(p.spectral_radius, std::exp(2.0 * std::max(a, b)), 1e-11);
      const double top = std::max(a, b);
      EXPECT_EQ(p.stability, top > 0 ? Stability::unstable
                                     : (top < 0 ? Stability::stable : Stability::marginal));
    }
}

TEST(Chart, MathieuTonguesAtSmallQ) {
  // For small q the first tongue is |a − 1| < q + O(q²) (the Mathieu characteristic values
  // a₁ = 1 + q − q²/8 …, b₁ = 1 − q − q²/8 …); outside the tongues the undamped equation is
  // Hamiltonian and its exponents are purely imaginary.
  const std::vector<ChartAxis> axes{{"a", 0.5, 1.5, 11}, {"q", 0.2, 0.2, 1}};
  const Chart chart = compute_chart(mathieu, axes);
  for (const ChartPoint& p : chart.points) {
    const double a = p.values[0], q = p.values[1];
    const double b1 = 1 - q - q * q / 8, a1 = 1 + q - q * q / 8;
    if (a > b1 + 0.02 && a < a1 - 0.02) {
      EXPECT_GT(p.max_real_exponent, 1e-3) << a;
      EXPECT_EQ(p.stability, Stability::unstable) << a;
    } else if (a < b1 - 0.02 || a > a1 + 0.02) {
      EXPECT_NEAR(p.max_real_exponent, 0.0, 1e-8) << a;
      EXPECT_EQ(p.stability, Stability::marginal) << a;
    }
  }
}

TEST(Chart, IdenticalForEveryThreadAndPartCount) {
  const std::vector<ChartAxis> axes{{"a", -0.5, 4.5, 9}, {"q", 0.0, 2.0, 7}};
  ChartOptions one;
  one.threads = 1;
  const std::string reference = chart_csv(compute_chart(mathieu, axes, one));
  ChartOptions two;
  two.threads = 2;
  EXPECT_EQ(chart_csv(compute_chart(mathieu, axes, two)), reference);
  std::vector<Chart> parts;
  for (int part = 0; part < 3; ++part) {
    ChartOptions o;
    o.part = part;
    o.part_count = 3;
    parts.push_back(compute_chart(mathieu, axes, o));
  }
  const Chart merged = merge_chart_parts(parts);
  EXPECT_EQ(chart_csv(merged), reference);
  EXPECT_EQ(merged.status, Status::converged);
  // A missing part is reported, not hidden.
  parts.pop_back();
  EXPECT_EQ(merge_chart_parts(parts).status, Status::numerical_issue);
}

TEST(Chart, WarmStartKeepsTheAccuracyWithFewerDoublings) {
  ChartOptions cold;
  cold.warm_start = false;
  const Chart warm_chart = compute_chart(mathieu, {{"a", 2.0, 9.0, 15}, {"q", 1.5, 1.5, 1}});
  const Chart cold_chart = compute_chart(mathieu, {{"a", 2.0, 9.0, 15}, {"q", 1.5, 1.5, 1}}, cold);
  for (std::size_t i = 0; i < warm_chart.points.size(); ++i) {
    const double scale = std::max(1.0, std::abs(cold_chart.points[i].max_real_exponent));
    EXPECT_NEAR(warm_chart.points[i].max_real_exponent, cold_chart.points[i].max_real_exponent,
                1e-9 * scale);
    EXPECT_LE(warm_chart.points[i].error_estimate, 1e-10);
  }
}

TEST(Chart, ProgressReachesTheTotal) {
  std::size_t last_done = 0, last_total = 0;
  ChartOptions options;
  options.progress = [&](std::size_t done, std::size_t total) {
    EXPECT_LE(done, total);
    last_done = done, last_total = total;
  };
  compute_chart(triangular, {{"a", -1.0, -0.1, 50}, {"b", -1.0, -1.0, 1}}, options);
  EXPECT_EQ(last_total, 50u);
  EXPECT_EQ(last_done, 50u);
}

TEST(Chart, OneDimensionalChartsAreSplitIntoFixedSegments) {
  auto family = [](const std::vector<double>& v) { return mathieu({v[0], 0.8}); };
  ChartOptions serial, parallel;
  serial.threads = 1;
  serial.segment_points = parallel.segment_points = 7;
  parallel.threads = 2;
  const Chart a = compute_chart(family, {{"a", -0.5, 6.0, 50}}, serial);
  EXPECT_EQ(chart_csv(compute_chart(family, {{"a", -0.5, 6.0, 50}}, parallel)), chart_csv(a));
  EXPECT_EQ(a.points.size(), 50u);
}

TEST(Chart, BadAxesAndFailingPointsAreReported) {
  auto one_value = [](const std::vector<double>& v) { return triangular({v[0], -1.0}); };
  EXPECT_THROW(compute_chart(one_value, {}), InputError);
  EXPECT_THROW(compute_chart(triangular, {{"a", 0, 1, 2}, {"a", 0, 1, 2}}), InputError);
  EXPECT_THROW(compute_chart(one_value, {{"a", 0, 1, 0}}), InputError);
  EXPECT_THROW(compute_chart(one_value, {{"a", 0, NAN, 3}}), InputError);
  EXPECT_THROW(compute_chart(one_value, {{"a", 0, 1, 2}, {"b", 0, 1, 2}, {"c", 0, 1, 2}}),
               InputError);
  auto failing = [](const std::vector<double>& v) -> PeriodicMatrix {
    if (v[0] > 0.5) throw InputError("model.yaml", "A.constant[1][0]", "not finite");
    return triangular({v[0], -1.0});
  };
  try {
    compute_chart(failing, {{"a", 0.0, 1.0, 3}});
    FAIL() << "the failing point was not reported";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("(at a = 1)"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("A.constant[1][0]"), std::string::npos) << e.what();
  }
}

TEST(Chart, CsvHasTheDocumentedColumnsAndShortestNumbers) {
  const Chart chart = compute_chart(triangular, {{"a", -0.5, -0.25, 2}, {"b", -1.0, -1.0, 1}});
  const std::string csv = chart_csv(chart);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "a,b,max_real_exponent,spectral_radius,stability,steps,error_estimate");
  // The axis values exactly (shortest round trip), then the computed columns.
  EXPECT_NE(csv.find("\n-0.5,-1,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n-0.25,-1,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",stable,16,"), std::string::npos) << csv;
  EXPECT_NE(chart.brief_report().find("2 points (2 x 1), 0 unstable"), std::string::npos)
      << chart.brief_report();
}

}  // namespace
}  // namespace floquet
