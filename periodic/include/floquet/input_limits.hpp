// The limits every input reader enforces (model, nonlinear-model and vehicle-parameter files,
// Matrix Market references, CSV references, muParser expressions), so that no input can make a
// program read forever (/dev/zero), exhaust memory from a few bytes, or recurse without bound.
// Each limit, when exceeded, is an InputError whose reason names it ("... exceeds the limit of
// ..."). The values and why they are what they are: docs/reliability.md.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace floquet::input_limits {

// Any input file (YAML/JSON, Matrix Market, CSV): 16 MiB, about 40 times the largest shipped
// model written as nested lists for a 100-state system.
inline constexpr std::uintmax_t file_bytes = std::uintmax_t{16} << 20;
// A line of a line-oriented file (Matrix Market, CSV); YAML/JSON are bounded by file_bytes only,
// since JSON is often one line.
inline constexpr std::size_t line_chars = 4096;
// Rows x columns of one dense matrix (a Matrix Market size line): 2048 x 2048, 32 MiB.
inline constexpr double matrix_entries = 2048.0 * 2048.0;
// A Matrix Market file read as a sparse matrix (the large-model route): at most 1 GiB (about 35
// million entries of `i j value` text), 5e7 declared entries, and 1e7 rows and columns (checked
// before the row index, 4 bytes a row, is allocated).
inline constexpr std::uintmax_t sparse_file_bytes = std::uintmax_t{1} << 30;
inline constexpr double sparse_entries = 5e7;
inline constexpr long sparse_dimension = 10000000;
// Data rows of a CSV reference.
inline constexpr std::size_t table_rows = 1000000;
// Characters of one muParser expression and the nesting depth of its parentheses.
inline constexpr std::size_t expression_chars = 1000;
inline constexpr int expression_nesting = 32;
// Nesting of YAML/JSON lists and mappings (yaml-cpp's own guard stops near 500 levels).
inline constexpr int document_nesting = 64;

// The whole content of an input file after checking that it is a regular file (not a folder, a
// device or a FIFO) of at most file_bytes. `what` names the kind of file in messages ("Matrix
// Market file"). Throws InputError.
std::string read_file(const std::filesystem::path& path, const std::string& what,
                      std::uintmax_t max_bytes = file_bytes);

// Checks one line (its 1-based number `line`) of a line-oriented file against line_chars.
void check_line(const std::string& text, const std::string& file, int line);

// Checks an expression's length and parenthesis nesting; `field` and `line` locate it.
void check_expression(const std::string& expression, const std::string& file,
                      const std::string& field, int line);

// Checks the nesting of '[' and '{' in YAML/JSON text (outside quotes and comments) against
// document_nesting; `file` names it in the message.
void check_document_nesting(const std::string& text, const std::string& file);

}  // namespace floquet::input_limits
