// The input limits (floquet/input_limits.hpp): each one is reached by a small input and reported
// as an InputError naming it; inputs just inside each limit are read. The bad-model corpus
// (tests/data/bad_models) holds the model-file cases (/dev/zero, nesting, expressions, sizes).
#include "floquet/input_limits.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>
#include <string>

#include "floquet/errors.hpp"
#include "floquet/matrix_market.hpp"
#include "floquet/model_file.hpp"
#include "floquet/nonlinear_model_file.hpp"
#include "test_support.hpp"

namespace {

using namespace floquet;
using floquet::testing::TemporaryFolder;

std::filesystem::path write(const TemporaryFolder& folder, const std::string& name,
                            const std::string& text) {
  const auto path = folder.path() / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// The reason of the InputError that f throws ("" when it throws none).
template <class F>
std::string reason_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.reason();
  }
  return "";
}

TEST(InputLimits, FileSizeIsCheckedBeforeReading) {
  TemporaryFolder folder;
  const std::string inside(input_limits::file_bytes, ' ');
  EXPECT_EQ(input_limits::read_file(write(folder, "inside.txt", inside), "file").size(),
            input_limits::file_bytes);
  const auto over = write(folder, "over.yaml", inside + " ");
  EXPECT_EQ(reason_of([&] { load_model(over); }), "file size exceeds the limit of 16777216 bytes");
}

TEST(InputLimits, DevicesFifosAndFoldersAreRefused) {
  TemporaryFolder folder;
  const auto fifo = folder.path() / "fifo.mtx";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  for (const std::filesystem::path& p : {std::filesystem::path("/dev/zero"), fifo}) {
    const std::string why = reason_of([&] { read_matrix_market(p); });
    EXPECT_NE(why.find("not a regular file"), std::string::npos) << p << ": " << why;
  }
  EXPECT_NE(reason_of([&] { load_model("/dev/zero"); }).find("not a regular file"),
            std::string::npos);
  EXPECT_EQ(reason_of([&] { load_nonlinear_model(folder.path()); }),
            "is a folder, not a model file");
}

TEST(InputLimits, MatrixMarketLineLengthAndSize) {
  TemporaryFolder folder;
  const std::string banner = "%%MatrixMarket matrix array real general\n1 1\n";
  const std::string padded = "2.5" + std::string(input_limits::line_chars - 3, ' ');
  EXPECT_EQ(read_matrix_market(write(folder, "ok.mtx", banner + padded + "\n"))(0, 0), 2.5);
  const auto path = write(folder, "long.mtx", banner + padded + " \n");
  try {
    read_matrix_market(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.reason(), "line length exceeds the limit of 4096 characters");
  }
  const std::string coordinate = "%%MatrixMarket matrix coordinate real general\n";
  EXPECT_EQ(
      read_matrix_market(write(folder, "edge.mtx", coordinate + "2048 2048 1\n1 1 3\n")).rows(),
      2048);
  EXPECT_EQ(reason_of([&] {
              read_matrix_market(write(folder, "big.mtx", coordinate + "2049 2048 1\n1 1 3\n"));
            }),
            "a 2049x2048 matrix exceeds the limit of 4194304 entries");
  EXPECT_EQ(reason_of([&] {
              read_matrix_market(write(folder, "many.mtx", coordinate + "2 2 4194305\n1 1 3\n"));
            }),
            "4194305 entries exceed the limit of 4194304");
}

TEST(InputLimits, NonlinearExpressionsHaveALengthAndANestingLimit) {
  const std::string head =
      "format: floquet-nonlinear/1\nperiod: 1\nstates:\n  - {name: x, guess: 0}\nequations:\n"
      "  x: \"";
  const auto with = [&](const std::string& expression) {
    return reason_of([&] { parse_nonlinear_model(head + expression + "\"\n", "inline"); });
  };
  std::string sum = "x";
  while (sum.size() < input_limits::expression_chars)
    sum += "+x";  // 999 characters, then 1001
  EXPECT_EQ(with(sum.substr(0, input_limits::expression_chars - 1)), "");
  EXPECT_EQ(with(sum), "expression length exceeds the limit of 1000 characters");
  const auto nested = [](int depth) {
    return std::string(depth, '(') + "x" + std::string(depth, ')');
  };
  EXPECT_EQ(with(nested(input_limits::expression_nesting)), "");
  EXPECT_EQ(with(nested(input_limits::expression_nesting + 1)),
            "parenthesis nesting exceeds the limit of 32 levels");
}

TEST(InputLimits, DocumentNestingIgnoresQuotesAndComments) {
  const std::string deep = std::string(65, '[') + std::string(65, ']');
  EXPECT_NO_THROW(input_limits::check_document_nesting(
      "a: '" + deep + "'\nb: \"" + deep + "\" # " + deep + "\n", "inline"));
  EXPECT_NO_THROW(
      input_limits::check_document_nesting(std::string(64, '[') + std::string(64, ']'), "inline"));
  try {
    input_limits::check_document_nesting("a: 1\nb: " + deep, "inline");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.reason(), "nesting of lists and mappings exceeds the limit of 64 levels");
  }
}

}  // namespace
