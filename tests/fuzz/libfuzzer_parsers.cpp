// libFuzzer targets of the parsers (issue 19), built only with clang and FLOQUET_LIBFUZZER=ON:
// one executable per parser, chosen by FLOQUET_FUZZ_PARSER at compile time. The contract is the
// programs': a parser either returns or throws floquet::InputError (a NumericalError where a
// parse evaluates something); anything else — another exception, a crash, a sanitizer report, a
// hang past libFuzzer's -timeout — is a finding. Run by tests/fuzz/run_libfuzzer.py.
#include <unistd.h>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "floquet/errors.hpp"
#include "floquet/matrix_market.hpp"
#include "floquet/nonlinear_model_file.hpp"
#include "floquet/parametric_model.hpp"
#ifdef FLOQUET_FUZZ_VEHICLE
#include "aqua/maneuvers.hpp"
#include "aqua/params.hpp"
#endif

namespace {

// The readers of files (Matrix Market, CSV) read a scratch file rewritten for every input; its
// name is unique to the process.
std::filesystem::path written(const std::string& text, const char* extension) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("floquet-libfuzzer-" + std::to_string(getpid()) + extension);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
  return path;
}

void parse(const std::string& text) {
  const std::string parser = FLOQUET_FUZZ_PARSER;
  if (parser == "model") {
    const floquet::ParametricModel model = floquet::parse_parametric_model(text, "fuzz", ".");
    (void)model.instantiate(model.default_values());
  } else if (parser == "nonlinear") {
    const floquet::NonlinearModel model = floquet::parse_nonlinear_model(text, "fuzz");
    (void)model.system.rhs(model.guess, Eigen::VectorXd::Zero(model.system.inputs), 0.5);
  } else if (parser == "matrix_market") {
    (void)floquet::read_matrix_market(written(text, ".mtx"));
#ifdef FLOQUET_FUZZ_VEHICLE
  } else if (parser == "vehicle") {
    (void)aqua::parse_parameters(text, "fuzz");
  } else if (parser == "reference") {
    (void)aqua::load_reference(written(text, ".csv"));
#endif
  } else {
    std::abort();  // a parser name without a branch: a build error in effect
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    parse(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const floquet::Error&) {
    // InputError or NumericalError: the documented outcomes of bad input.
  }
  return 0;
}
