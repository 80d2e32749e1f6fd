// Parametric model files: instantiation against hand-written equivalent files, expressions, every
// error naming file + key path + expression, and concurrent instantiation.
#include "floquet/parametric_model.hpp"
#include "model_equality.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "floquet/constants.hpp"
#include "floquet/errors.hpp"
#include "floquet/model_file.hpp"
#include "test_support.hpp"

namespace {

using floquet::testing::expect_same;

using namespace floquet;
using floquet::testing::examples_dir;

// Shortest round-trip text of x, so that a hand-written file holds exactly x.
std::string num(double x) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, end);
}

std::string mathieu_by_hand(double a, double q) {
  return "format: floquet-model/1\nname: mathieu-chart\nomega: 2\nstates: [x, v]\nA:\n"
         "  constant: [[0, 1], [" +
         num(-a) + ", 0]]\n  harmonics:\n    - order: 1\n      cos: [[0, 0], [" + num(2 * q) +
         ", 0]]\n";
}

TEST(ParametricModel, MathieuChartEqualsHandWrittenModelsAtSeveralValues) {
  const ParametricModel pm = load_parametric_model(examples_dir() / "mathieu-chart.yaml");
  ASSERT_EQ(pm.parameter_names(), (std::vector<std::string>{"a", "q"}));
  EXPECT_EQ(pm.default_values(), (std::vector<double>{1.0, 0.2}));
  EXPECT_TRUE(pm.has_parameters());
  EXPECT_EQ(pm.index_of("q"), 1u);
  for (const auto& [a, q] : std::vector<std::pair<double, double>>{
           {1.0, 0.2}, {2.5, 0.5}, {-0.3, 1.7}, {0.0, 0.0}, {1e-3, 12.25}}) {
    SCOPED_TRACE("a = " + num(a) + ", q = " + num(q));
    expect_same(pm.instantiate({a, q}), parse_model(mathieu_by_hand(a, q)));
  }
  expect_same(load_model(examples_dir() / "mathieu-chart.yaml"),
              parse_model(mathieu_by_hand(1.0, 0.2)));
}

// Expressions in every piece: harmonic sin, samples, a plain B and a harmonic C.
const std::string every_piece =
    "format: floquet-model/1\nperiod: 2\nparameters: {k: 3, c: 0.5}\n"
    "A:\n  samples:\n    - [[0, 1], [\"-k\", \"-c\"]]\n    - [[0, 1], [\"-k*(1+c)\", -0.5]]\n"
    "  interpolation: piecewise-constant\n"
    "B: [[0], [\"k/2\"]]\n"
    "C:\n  constant: [[1, \"c\"]]\n  harmonics:\n    - order: 2\n      sin: [[\"c^2\", 0]]\n"
    "    - order: 1\n      cos: [[0, \"-c\"]]\n";

std::string every_piece_by_hand(double k, double c) {
  return "format: floquet-model/1\nperiod: 2\n"
         "A:\n  samples:\n    - [[0, 1], [" +
         num(-k) + ", " + num(-c) + "]]\n    - [[0, 1], [" + num(-k * (1 + c)) +
         ", -0.5]]\n  interpolation: piecewise-constant\nB: [[0], [" + num(k / 2) +
         "]]\nC:\n  constant: [[1, " + num(c) +
         "]]\n  harmonics:\n    - order: 2\n"
         "      sin: [[" +
         num(c * c) + ", 0]]\n    - order: 1\n      cos: [[0, " + num(-c) + "]]\n";
}

TEST(ParametricModel, ExpressionsInSamplesHarmonicsBAndC) {
  const ParametricModel pm = parse_parametric_model(every_piece, "every.yaml");
  for (const auto& [k, c] :
       std::vector<std::pair<double, double>>{{3, 0.5}, {7.25, -1.5}, {0.1, 0.75}}) {
    SCOPED_TRACE("k = " + num(k) + ", c = " + num(c));
    expect_same(pm.instantiate({k, c}), parse_model(every_piece_by_hand(k, c)));
  }
  expect_same(parse_model(every_piece), parse_model(every_piece_by_hand(3, 0.5)));
}

TEST(ParametricModel, PiAndFunctions) {
  const ParametricModel pm = parse_parametric_model(
      "format: floquet-model/1\nperiod: 1\nparameters: {a: 2}\n"
      "A:\n  constant: [[\"sin(pi/6)*a\", \"sqrt(a)\"], [\"2*pi\", 1.5]]\n");
  for (double a : {2.0, 9.0, 0.25}) {
    const Eigen::MatrixXd A0 = pm.instantiate({a}).A.constant_term();
    EXPECT_DOUBLE_EQ(A0(0, 0), std::sin(floquet::pi / 6) * a);
    EXPECT_DOUBLE_EQ(A0(0, 1), std::sqrt(a));
    EXPECT_EQ(A0(1, 0), 2 * floquet::pi);
    EXPECT_EQ(A0(1, 1), 1.5);
  }
}

TEST(ParametricModel, PlainFileHasNoParametersAndLoadsAsBefore) {
  const ParametricModel pm = load_parametric_model(examples_dir() / "damped-mathieu.yaml");
  EXPECT_FALSE(pm.has_parameters());
  EXPECT_TRUE(pm.default_values().empty());
  expect_same(pm.instantiate({}), load_model(examples_dir() / "damped-mathieu.yaml"));
  EXPECT_THROW(pm.index_of("a"), InputError);
}

// The message of parse_parametric_model(text, "p.yaml"), or "" when it loads.
std::string error_of(const std::string& text) {
  try {
    parse_parametric_model(text, "p.yaml");
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    return e.what();
  }
  return "";
}

const std::string header = "format: floquet-model/1\nperiod: 1\n";

struct BadCase {
  std::string parameters, entry;   // the parameters line (may be empty) and A's [1][0] entry
  std::vector<std::string> words;  // the message must contain each
};

TEST(ParametricModel, EveryErrorNamesFileKeyPathAndExpression) {
  const std::vector<BadCase> cases = {
      {"parameters: {a: 1}",
       "\"2*b\"",
       {"p.yaml:", "A.constant[1][0]", "\"2*b\"", "unknown name 'b'"}},
      {"parameters: {a: 1}",
       "\"1/(a-1)\"",
       {"A.constant[1][0]", "\"1/(a-1)\"", "not finite at the defaults (a = 1)"}},
      {"parameters: {a: 1}", "\"sqrt(-a)\"", {"A.constant[1][0]", "\"sqrt(-a)\"", "not finite"}},
      {"parameters: {a: 1}", "\"2*(a\"", {"A.constant[1][0]", "in \"2*(a\": "}},
      {"parameters: {a: 1}", "\"a, a\"", {"A.constant[1][0]", "expected one value"}},
      {"parameters: {a: 1}", "\" \"", {"A.constant[1][0]", "empty expression"}},
      {"parameters: {a: 1}", "\"t*a\"", {"A.constant[1][0]", "unknown name 't'"}},
      {"parameters: {a: 1}", ".nan", {"A.constant[1][0]", "must be finite"}},
      {"", "\"-1.5\"", {"A.constant[1][0]", "quoted string"}},
      {"", "-a", {"A.constant[1][0]", "expected a number"}},
      {"parameters: {2x: 1}", "0", {"parameters.2x", "not a valid parameter name"}},
      {"parameters: {pi: 1}", "0", {"parameters.pi", "reserved"}},
      {"parameters: {t: 1}", "0", {"parameters.t", "reserved"}},
      {"parameters: {sin: 1}", "0", {"parameters.sin", "reserved"}},
      {"parameters: {a: 1, a: 2}", "0", {"parameters.a", "duplicate"}},
      {"parameters: [a, q]", "0", {"p.yaml:3: parameters: expected a mapping"}},
      {"parameters: {}", "0", {"parameters", "empty mapping"}},
      {"parameters: {a: .inf}", "0", {"parameters.a", "must be finite"}},
      {"parameters: {a: \"1\"}", "0", {"parameters.a", "quoted string"}},
      {"parameters: {a: }", "0", {"parameters.a", "expected a number"}},
  };
  for (const BadCase& c : cases) {
    const std::string text =
        header + c.parameters + "\nA:\n  constant: [[0, 1], [" + c.entry + ", 0]]\n";
    SCOPED_TRACE(text);
    const std::string message = error_of(text);
    ASSERT_FALSE(message.empty());
    for (const std::string& word : c.words)
      EXPECT_NE(message.find(word), std::string::npos) << message << "\n  lacks: " << word;
  }
}

TEST(ParametricModel, ErrorsInHarmonicsSamplesAndBNameTheirKeyPath) {
  const std::string p = header + "parameters: {a: 1}\n";
  EXPECT_NE(error_of(p + "A:\n  constant: [[0]]\n  harmonics:\n    - order: 3\n"
                         "      sin: [[\"x\"]]\n")
                .find("p.yaml:8: A.harmonics[0].sin[0][0]: in \"x\": unknown name 'x'"),
            std::string::npos);
  EXPECT_NE(error_of(p + "A:\n  samples:\n    - [[0, 1]]\n    - [[1, \"a/0\"]]\n")
                .find("A.samples[1][0][1]: \"a/0\" is not finite"),
            std::string::npos);
  EXPECT_NE(error_of(p + "A:\n  constant: [[0]]\nB: [[\"q\"]]\n").find("B[0][0]: in \"q\""),
            std::string::npos);
}

TEST(ParametricModel, InstantiateChecksItsValues) {
  const ParametricModel pm = parse_parametric_model(
      header +
          "parameters: {a: 1, b: 3}\nA:\n  constant: [[\"1/(a-2)\", \"b\"], [0, 0]]\n  harmonics:\n"
          "    - order: 1\n      cos: [[0, \"log(b)\"], [0, 0]]\n",
      "i.yaml");
  EXPECT_NO_THROW(pm.instantiate({1, 3}));
  for (const std::vector<double>& values : std::vector<std::vector<double>>{
           {1}, {1, 2, 3}, {}, {std::nan(""), 1}, {1, std::numeric_limits<double>::infinity()}}) {
    EXPECT_THROW(pm.instantiate(values), InputError);
  }
  try {
    pm.instantiate({1, std::nan("")});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "i.yaml: parameters.b: must be finite, got nan");
  }
  try {
    pm.instantiate({2, 3});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "i.yaml:5: A.constant[0][0]: \"1/(a-2)\" is not finite at a = 2, b = 3");
  }
  try {
    pm.instantiate({0, -1});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "A.harmonics[0].cos[0][1]");
    EXPECT_NE(std::string(e.what()).find("\"log(b)\""), std::string::npos) << e.what();
  }
}

TEST(ParametricModel, ApplySettings) {
  const ParametricModel pm = load_parametric_model(examples_dir() / "mathieu-chart.yaml");
  EXPECT_EQ(apply_settings(pm, {}), pm.default_values());
  EXPECT_EQ(apply_settings(pm, {"q=0.4"}), (std::vector<double>{1.0, 0.4}));
  EXPECT_EQ(apply_settings(pm, {"q=0.4", "a=-2.5e-1", "q=+3"}), (std::vector<double>{-0.25, 3}));
  for (const char* bad : {"q", "=1", "q=", "x=1", "q=abc", "q=1.5x", "q=inf", "q=nan", " q=1"}) {
    SCOPED_TRACE(bad);
    try {
      apply_settings(pm, {bad});
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "--set");
      EXPECT_NE(e.file().find("mathieu-chart.yaml"), std::string::npos);
    }
  }
  const ParametricModel plain = load_parametric_model(examples_dir() / "damped-mathieu.yaml");
  EXPECT_TRUE(apply_settings(plain, {}).empty());
  EXPECT_THROW(apply_settings(plain, {"a=1"}), InputError);
  try {
    pm.index_of("x");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown parameter 'x' (known: a, q)"), std::string::npos);
  }
}

TEST(ParametricModel, ConcurrentInstantiationGivesTheSequentialResults) {
  const ParametricModel pm = parse_parametric_model(every_piece, "every.yaml");
  constexpr int count = 2000;
  auto values = [](int i, int thread) {
    return std::vector<double>{0.5 + 0.001 * i, thread == 0 ? -0.3 + 1e-4 * i : 0.2 - 1e-4 * i};
  };
  std::vector<std::vector<Model>> results(2);
  std::vector<std::thread> threads;
  for (int thread = 0; thread < 2; ++thread)
    threads.emplace_back([&, thread] {
      for (int i = 0; i < count; ++i)
        results[static_cast<std::size_t>(thread)].push_back(pm.instantiate(values(i, thread)));
    });
  for (std::thread& t : threads)
    t.join();
  for (int thread = 0; thread < 2; ++thread)
    for (int i = 0; i < count; i += 97) {
      const Model expected =
          parse_model(every_piece_by_hand(values(i, thread)[0], values(i, thread)[1]));
      expect_same(results[static_cast<std::size_t>(thread)][static_cast<std::size_t>(i)], expected);
    }
  for (int thread = 0; thread < 2; ++thread)
    for (int i = 0; i < count; ++i) {
      const Model again = pm.instantiate(values(i, thread));
      ASSERT_EQ(
          again.A.samples()[1],
          results[static_cast<std::size_t>(thread)][static_cast<std::size_t>(i)].A.samples()[1]);
      ASSERT_EQ(again.C->harmonics()[1].sin,
                results[static_cast<std::size_t>(thread)][static_cast<std::size_t>(i)]
                    .C->harmonics()[1]
                    .sin);
    }
}

// 10^4 instantiations of the chart example must be far cheaper than 10^4 parses (the file is read
// and the expressions compiled once).
TEST(ParametricModel, InstantiateIsCheap) {
  const std::filesystem::path file = examples_dir() / "mathieu-chart.yaml";
  const ParametricModel pm = load_parametric_model(file);
  constexpr int count = 10000;
  double checksum = 0.0;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < count; ++i)
    checksum += pm.instantiate({0.001 * i, 0.5}).A.constant_term()(1, 0);
  const double instantiate_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto parse_start = std::chrono::steady_clock::now();
  for (int i = 0; i < 200; ++i)
    checksum += load_parametric_model(file).default_values()[0];
  const double parse_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - parse_start).count() *
      (count / 200.0);
  std::cout << "[ timing ] " << count << " instantiate() calls: " << instantiate_s * 1e3 << " ms ("
            << instantiate_s / count * 1e6 << " us each); " << count << " loads would take about "
            << parse_s * 1e3 << " ms\n";
  EXPECT_TRUE(std::isfinite(checksum));
  EXPECT_LT(instantiate_s, 0.25 * parse_s);
}

}  // namespace
