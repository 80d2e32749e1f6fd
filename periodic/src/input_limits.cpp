#include "floquet/input_limits.hpp"

#include <array>
#include <fstream>
#include <string_view>
#include <system_error>

#include "floquet/errors.hpp"

namespace floquet::input_limits {
namespace {

std::string exceeds(const std::string& what, std::uintmax_t limit, const std::string& unit) {
  return what + " exceeds the limit of " + std::to_string(limit) + " " + unit;
}

}  // namespace

std::string read_file(const std::filesystem::path& path, const std::string& what,
                      std::uintmax_t max_bytes) {
  const std::string file = path.string();
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) throw InputError(file, "", "no such file");
  if (std::filesystem::is_directory(status))
    throw InputError(file, "", "is a folder, not a " + what);
  // A device (/dev/zero), a FIFO or a socket could be read forever or block.
  if (!std::filesystem::is_regular_file(status))
    throw InputError(
        file, "",
        "not a regular file (a device, FIFO or socket); a " + what + " must be a regular file");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(file, "", "cannot read the size: " + ec.message());
  if (size > max_bytes) throw InputError(file, "", exceeds("file size", max_bytes, "bytes"));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(file, "", "cannot open for reading");
  // In chunks appended to a reserved string: a string of the file's size would be zero-filled
  // first, a pass over memory as long as the read itself (a tenth of loading a large model).
  // More than `size` bytes: the file grew since its size was taken.
  std::string text;
  text.reserve(static_cast<std::size_t>(size));
  std::array<char, 1 << 16> chunk;
  while (in) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
    if (text.size() > size) throw InputError(file, "", "the file changed while it was read");
  }
  if (in.bad()) throw InputError(file, "", "cannot read: an input/output error");
  return text;
}

void check_line(const std::string& text, const std::string& file, int line) {
  if (text.size() > line_chars)
    throw InputError(file, "", exceeds("line length", line_chars, "characters"), line);
}

void check_expression(const std::string& expression, const std::string& file,
                      const std::string& field, int line) {
  if (expression.size() > expression_chars)
    throw InputError(file, field, exceeds("expression length", expression_chars, "characters"),
                     line);
  int depth = 0;
  for (const char c : expression) {
    depth += c == '(' ? 1 : c == ')' ? -1 : 0;
    if (depth > expression_nesting)
      throw InputError(file, field, exceeds("parenthesis nesting", expression_nesting, "levels"),
                       line);
  }
}

namespace {
// The characters that can change the nesting, a comment, a quote or the line count.
constexpr std::array<bool, 256> nesting_characters = [] {
  std::array<bool, 256> table{};
  for (const char c : std::string_view("\n#\"'\\[]{}"))
    table[static_cast<unsigned char>(c)] = true;
  return table;
}();
bool nesting_relevant(char c) {
  return nesting_characters[static_cast<unsigned char>(c)];
}
}  // namespace

void check_document_nesting(const std::string& text, const std::string& file) {
  int depth = 0, line = 1;
  char quote = 0;
  bool comment = false;
  for (std::size_t k = 0; k < text.size(); ++k) {
    const char c = text[k];
    // Digits, letters, blanks and the rest change nothing: one test for most characters.
    if (!nesting_relevant(c)) continue;
    if (c == '\n') line += 1, comment = false;
    if (comment) continue;
    if (quote) {
      if (c == '\\' && quote == '"')
        ++k;
      else if (c == quote)
        quote = 0;
      continue;
    }
    if (c == '#' && (k == 0 || text[k - 1] == ' ' || text[k - 1] == '\t' || text[k - 1] == '\n'))
      comment = true;
    else if (c == '"' || c == '\'')
      quote = c;
    else if (c == '[' || c == '{')
      ++depth;
    else if ((c == ']' || c == '}') && depth > 0)
      --depth;
    if (depth > document_nesting)
      throw InputError(file, "",
                       exceeds("nesting of lists and mappings", document_nesting, "levels"), line);
  }
}

}  // namespace floquet::input_limits
