#include "floquet/model_file.hpp"
#include "model_equality.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <numbers>

#include "floquet/errors.hpp"
#include "synthetic_lyapunov_models.hpp"
#include "test_support.hpp"

namespace {

using floquet::testing::expect_same;

using namespace floquet;
using floquet::testing::bad_model_cases;
using floquet::testing::bad_models_dir;
using floquet::testing::examples_dir;
using floquet::testing::TemporaryFolder;

std::vector<std::filesystem::path> example_models() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(examples_dir()))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(ModelFile, AllExamplesLoad) {
  const auto files = example_models();
  ASSERT_GE(files.size(), 7u);
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    const Model m = load_model(file);
    EXPECT_GT(m.period, 0.0);
    EXPECT_EQ(m.A.rows(), m.A.cols());
    EXPECT_GE(m.A.rows(), 2);
  }
}

TEST(ModelFile, RoundTripLosesNothing) {
  TemporaryFolder folder;
  for (const auto& file : example_models()) {
    SCOPED_TRACE(file.string());
    const Model original = load_model(file);
    const Model reparsed = parse_model(format_model(original), "round-trip");
    expect_same(original, reparsed);
    const auto saved = folder.path() / file.filename();
    save_model(original, saved);
    expect_same(original, load_model(saved));
    // Saving what was loaded back gives the same text: the format is a fixed point.
    EXPECT_EQ(format_model(load_model(saved)), format_model(original));
  }
}

TEST(ModelFile, ParsesTheDocumentedExampleWithInputsAndOutputs) {
  const Model m = load_model(examples_dir() / "damped-mathieu.yaml");
  EXPECT_EQ(m.name, "damped-mathieu");
  EXPECT_DOUBLE_EQ(m.period, std::numbers::pi);
  EXPECT_EQ(m.states, (std::vector<std::string>{"x", "v"}));
  ASSERT_TRUE(m.B && m.C);
  EXPECT_EQ(m.B->rows(), 2);
  EXPECT_EQ(m.B->cols(), 1);
  EXPECT_EQ(m.C->rows(), 1);
  // A(t) = A0 + cos(2t) E1 at t = 0.3.
  const Eigen::MatrixXd At = m.A(0.3);
  EXPECT_DOUBLE_EQ(At(1, 0), -2.0 + std::cos(0.6));
  EXPECT_DOUBLE_EQ(At(1, 1), -0.1);
}

TEST(ModelFile, OmegaDefinesThePeriod) {
  const Model m = load_model(examples_dir() / "markus-yamabe.yaml");
  ASSERT_TRUE(m.omega.has_value());
  EXPECT_EQ(*m.omega, 1.0);
  EXPECT_DOUBLE_EQ(m.period, 2.0 * std::numbers::pi);
}

TEST(ModelFile, AcceptsJson) {
  const std::string json = R"({"format": "floquet-model/1", "name": "json", "omega": 2,
    "A": {"constant": [[0, 1], [-2.0, -0.1]], "harmonics": [{"order": 1, "cos": [[0, 0], [1, 0]]}]},
    "B": [[0], [1]]})";
  const Model m = parse_model(json, "inline.json");
  EXPECT_DOUBLE_EQ(m.period, std::numbers::pi);
  ASSERT_EQ(m.A.harmonics().size(), 1u);
  EXPECT_EQ(m.A.harmonics()[0].sin, Eigen::MatrixXd::Zero(2, 2));
}

TEST(ModelFile, ReadsMatrixMarketReferences) {
  TemporaryFolder folder;
  {
    std::ofstream mtx(folder.path() / "A0.mtx");
    mtx << "%%MatrixMarket matrix coordinate real general\n% a comment\n2 2 3\n1 2 1.0\n2 1 "
           "-2.0\n2 2 -0.1\n";
    std::ofstream sym(folder.path() / "E.mtx");
    sym << "%%MatrixMarket matrix coordinate real symmetric\n2 2 1\n2 1 0.5\n";
    std::ofstream model(folder.path() / "model.yaml");
    model << "format: floquet-model/1\nperiod: 1\nA:\n  constant: {matrix-market: A0.mtx}\n"
             "  harmonics:\n    - order: 1\n      cos: {matrix-market: E.mtx}\n";
  }
  const Model m = load_model(folder.path() / "model.yaml");
  Eigen::MatrixXd expected(2, 2);
  expected << 0, 1, -2, -0.1;
  EXPECT_EQ(m.A.constant_term(), expected);
  EXPECT_EQ(m.A.harmonics()[0].cos(0, 1), 0.5);
  EXPECT_EQ(m.A.harmonics()[0].cos(1, 0), 0.5);
}

TEST(ModelFile, ShippedSyntheticModelsAreTheGeneratorOutput) {
  expect_same(load_model(examples_dir() / "synthetic-12-state.yaml").A,
              floquet::testing::synthetic_periodic_matrix());
  expect_same(load_model(examples_dir() / "synthetic-12-state-rotating.yaml").A,
              floquet::testing::rotating_synthetic_periodic_matrix());
}

TEST(ModelFile, EveryBadModelGivesItsOwnMessage) {
  const auto cases = bad_model_cases();
  ASSERT_GE(cases.size(), 15u);
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    const std::string path = (bad_models_dir() / c.file).string();
    try {
      load_model(path);
      ADD_FAILURE() << "no error for " << c.file;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file().find(c.file) != std::string::npos ||
                    std::string(e.what()).find(c.file) != std::string::npos,
                true)
          << e.what();
      if (!c.field.empty()) {
        const std::string message = e.what();
        EXPECT_NE(message.find(": " + c.field + ": "), std::string::npos) << message;
      }
      EXPECT_NE(std::string(e.what()).find(c.reason), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "message must be one line";
    }
  }
}

TEST(ModelFile, ErrorsCarryLineNumbers) {
  try {
    load_model(bad_models_dir() / "nan-entry.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.field(), "A.constant[1][0]");
  }
}

TEST(ModelFile, MissingFileIsInputError) {
  EXPECT_THROW(load_model("/nonexistent/model.yaml"), InputError);
}

TEST(ModelFile, SavingIntoMissingFolderFailsAndLeavesNothing) {
  TemporaryFolder folder;
  const Model m = load_model(examples_dir() / "meissner.yaml");
  EXPECT_THROW(save_model(m, folder.path() / "missing" / "out.yaml"), InputError);
  EXPECT_TRUE(std::filesystem::is_empty(folder.path()));
}

TEST(ModelFile, CallableMatrixCannotBeSaved) {
  Model m;
  m.period = 1.0;
  m.A = PeriodicMatrix::callable(1.0, 1, 1, [](double) { return Eigen::MatrixXd::Zero(1, 1); });
  EXPECT_THROW(format_model(m), InputError);
}

}  // namespace
