// The optional `cost:` block of floquet-model/1: Q and R in every matrix form A accepts, their
// shapes, symmetry and definiteness, expressions of parameters, and the round trip through
// format_model. (The malformed cost blocks of the bad-model corpus are checked with the others in
// test_model_file.cpp and, through the program, in test_cli.cpp.)
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "floquet/errors.hpp"
#include "floquet/model_file.hpp"
#include "floquet/parametric_model.hpp"
#include "model_equality.hpp"
#include "test_support.hpp"

namespace {

using Eigen::MatrixXd;
using floquet::InputError;
using floquet::Model;
using floquet::parse_model;

constexpr double kPi = 3.14159265358979323846;

const std::string header = R"(format: floquet-model/1
period: 2
A:
  constant: [[0, 1], [-1, -0.5]]
B: [[0], [1]]
)";

// The InputError message of parsing `text`, or "" when it parses.
std::string error_of(const std::string& text) {
  try {
    parse_model(text, "cost.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ModelCost, AbsentWithoutACostBlock) {
  EXPECT_FALSE(parse_model(header).cost.has_value());
}

TEST(ModelCost, PlainConstantMatrices) {
  const Model m = parse_model(header + "cost:\n  Q: [[2, 0.5], [0.5, 1]]\n  R: [[0.25]]\n");
  ASSERT_TRUE(m.cost && m.cost->R);
  EXPECT_EQ(m.cost->Q(0.3), (MatrixXd{{2, 0.5}, {0.5, 1}}));
  EXPECT_EQ((*m.cost->R)(1.7), MatrixXd::Constant(1, 1, 0.25));
  EXPECT_EQ(m.cost->Q.period(), 2.0);
}

TEST(ModelCost, HarmonicAndSampledForms) {
  const Model m = parse_model(header + R"(cost:
  Q:
    constant: [[1, 0], [0, 1]]
    harmonics:
      - order: 1
        cos: [[0.5, 0], [0, 0]]
        sin: [[0, 0.25], [0.25, 0]]
  R:
    samples: [[[1]], [[2]], [[3]]]
    interpolation: piecewise-constant
)");
  ASSERT_TRUE(m.cost && m.cost->R);
  // Q(t) = I + 0.5 cos(πt) e₁e₁ᵀ + 0.25 sin(πt) (e₁e₂ᵀ + e₂e₁ᵀ) with Ω = 2π/2.
  const double t = 0.3;
  const MatrixXd expected{{1 + 0.5 * std::cos(kPi * t), 0.25 * std::sin(kPi * t)},
                          {0.25 * std::sin(kPi * t), 1}};
  EXPECT_LT((m.cost->Q(t) - expected).norm(), 1e-15);
  EXPECT_EQ(m.cost->R->form(), floquet::PeriodicMatrix::Form::sampled);
  EXPECT_EQ((*m.cost->R)(1.0)(0, 0), 2.0);  // t = 1 s is the second of three samples over 2 s
}

TEST(ModelCost, QAloneWithoutInputs) {
  const Model m =
      parse_model("format: floquet-model/1\nperiod: 1\nA: {constant: [[-1]]}\ncost:\n  Q: [[3]]\n");
  ASSERT_TRUE(m.cost.has_value());
  EXPECT_FALSE(m.cost->R.has_value());
  EXPECT_EQ(m.cost->Q(0.0)(0, 0), 3.0);
}

TEST(ModelCost, SemidefiniteQIsAcceptedIndefiniteIsNot) {
  EXPECT_EQ(error_of(header + "cost:\n  Q: [[1, 0], [0, 0]]\n  R: [[1]]\n"), "");
  const std::string indefinite = error_of(header + "cost:\n  Q: [[1, 0], [0, -0.5]]\n  R: [[1]]\n");
  EXPECT_NE(indefinite.find("cost.Q: must be positive semidefinite: smallest eigenvalue -0.5"),
            std::string::npos)
      << indefinite;
}

TEST(ModelCost, RMustBePositiveDefiniteAtEveryInstant) {
  // Semidefinite is not enough for R.
  EXPECT_NE(error_of(header + "cost:\n  Q: [[1, 0], [0, 1]]\n  R: [[0]]\n")
                .find("cost.R: must be positive definite"),
            std::string::npos);
  // R(t) = 1 + 0.9 sin(Ωt) is definite; 1 + 1.1 sin(Ωt) is not near t = 3P/4 (s).
  const std::string good = header + R"(cost:
  Q: [[1, 0], [0, 1]]
  R: {constant: [[1]], harmonics: [{order: 1, sin: [[0.9]]}]}
)";
  EXPECT_EQ(error_of(good), "");
  std::string bad = good;
  bad.replace(bad.find("0.9"), 3, "1.1");
  const std::string message = error_of(bad);
  EXPECT_NE(message.find("cost.yaml:8: cost.R: must be positive definite (at t = 1.5 s)"),
            std::string::npos)
      << message;
  // A trigonometric sample set whose interpolant dips below zero between positive samples.
  const std::string dip = error_of(header + R"(cost:
  Q: [[1, 0], [0, 1]]
  R: {samples: [[[1]], [[0.01]], [[1]], [[0.01]], [[1]]]}
)");
  EXPECT_NE(dip.find("cost.R: must be positive definite (at t = "), std::string::npos) << dip;
}

TEST(ModelCost, ExpressionsOfParametersAreEvaluatedPerInstance) {
  const floquet::ParametricModel pm = floquet::parse_parametric_model(
      "format: floquet-model/1\nperiod: 1\nparameters: {r: 2}\nA: {constant: [[-1]]}\nB: [[1]]\n"
      "cost:\n  Q: [['r*r']]\n  R: [['r']]\n");
  const Model at_default = pm.instantiate(pm.default_values());
  EXPECT_EQ(at_default.cost->Q(0.0)(0, 0), 4.0);
  const Model at_three = pm.instantiate({3.0});
  EXPECT_EQ(at_three.cost->Q(0.0)(0, 0), 9.0);
  EXPECT_EQ((*at_three.cost->R)(0.0)(0, 0), 3.0);
}

TEST(ModelCost, RoundTripThroughFormatModel) {
  for (const std::string& cost : {std::string("cost:\n  Q: [[1, 0], [0, 2]]\n  R: [[0.5]]\n"),
                                  std::string("cost:\n  Q: {constant: [[1, 0], [0, 1]], harmonics: "
                                              "[{order: 2, cos: [[0.5, 0], [0, 0]]}]}\n"
                                              "  R: {samples: [[[1]], [[2]]]}\n")}) {
    const Model m = parse_model(header + cost);
    const std::string text = floquet::format_model(m);
    floquet::testing::expect_same(m, parse_model(text, "round-trip"));
    EXPECT_EQ(floquet::format_model(parse_model(text)), text);
  }
}

TEST(ModelCost, ShippedJohanssonModelIsTheRotatedLtiProblem) {
  // P(t) = rot(2t) carries A = [1 0.5; 3 5], B = [3; 1] to A_p = P'Pᵀ + P A Pᵀ, B_p = P B.
  const Model m = floquet::load_model(floquet::testing::examples_dir() / "johansson-lqr.yaml");
  const MatrixXd A{{1.0, 0.5}, {3.0, 5.0}}, B{{3.0}, {1.0}};
  for (double t : {0.0, 0.4, 1.3, 2.9}) {
    const double c = std::cos(2 * t), s = std::sin(2 * t);
    const MatrixXd P{{c, s}, {-s, c}}, dP{{-2 * s, 2 * c}, {-2 * c, -2 * s}};
    EXPECT_LT((m.A(t) - (dP * P.transpose() + P * A * P.transpose())).norm(), 1e-14) << t;
    EXPECT_LT(((*m.B)(t)-P * B).norm(), 1e-14) << t;
  }
  ASSERT_TRUE(m.cost && m.cost->R);
  EXPECT_EQ(m.cost->Q(1.0), MatrixXd::Identity(2, 2));
  EXPECT_EQ((*m.cost->R)(1.0), MatrixXd::Identity(1, 1));
}

}  // namespace
