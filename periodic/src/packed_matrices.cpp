#include "floquet/internal/packed_matrices.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>
#include <set>
#include <string_view>

#include "floquet/internal/plain_number.hpp"

namespace floquet::detail {
namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t';
}
bool is_blank(char c) {
  return is_space(c) || c == '\n' || c == '\r';
}
// The characters of `chars` as a table indexed by character (built at compile time).
constexpr std::array<bool, 256> character_table(std::string_view chars) {
  std::array<bool, 256> table{};
  for (const char c : chars)
    table[static_cast<unsigned char>(c)] = true;
  return table;
}
// A blank or one of , [ ] { } # " ': one table lookup, as this runs once per character of a
// matrix (a string search per character was a tenth of loading a large model).
constexpr std::array<bool, 256> number_ends = character_table(" \t\n\r,[]{}#\"'");
bool ends_a_number(char c) {
  return number_ends[static_cast<unsigned char>(c)];
}

// Where " #" first occurs in `line` (npos: nowhere). Searched by its '#', which is rare: a
// search for " #" stops at every blank, and a matrix's line has one between any two numbers.
std::size_t comment_start(std::string_view line) {
  for (std::size_t hash = line.find('#', 1); hash != std::string_view::npos;
       hash = line.find('#', hash + 1))
    if (line[hash - 1] == ' ') return hash - 1;
  return std::string_view::npos;
}

// Block scalars (`key: |`, `- >-`, with indicators) hold free text in which a line may look like
// `cos: [[1, 2]]`; the tag itself would make a user's node look packed. Either: no packing.
bool must_stay_unpacked(const std::string& text) {
  if (text.find(PackedMatrices::tag) != std::string::npos) return true;
  for (std::size_t begin = 0; begin < text.size();) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + begin, end - begin);
    if (const std::size_t comment = comment_start(line); comment != std::string_view::npos)
      line = line.substr(0, comment);
    while (!line.empty() && (is_space(line.back()) || line.back() == '\r'))
      line.remove_suffix(1);
    while (!line.empty() && (std::isdigit(static_cast<unsigned char>(line.back())) ||
                             line.back() == '-' || line.back() == '+'))
      line.remove_suffix(1);
    if (!line.empty() && (line.back() == '|' || line.back() == '>')) {
      line.remove_suffix(1);
      while (!line.empty() && is_space(line.back()))
        line.remove_suffix(1);
      if (line.empty() || line.back() == ':' || line.back() == '-') return true;
    }
    begin = end + 1;
  }
  return false;
}

// Whether a value starts at `at`: only blanks on its line before it, or one of : - [ { , .
bool value_starts_at(const std::string& text, std::size_t at) {
  std::size_t i = at;
  while (i > 0 && is_space(text[i - 1]))
    --i;
  if (i == 0 || text[i - 1] == '\n') return true;
  const char c = text[i - 1];
  return c == ':' || c == '-' || c == '[' || c == '{' || c == ',';
}

// Whether the `[` at `open` is the value of one of `keys` (plain or "quoted").
bool follows_matrix_key(const std::string& text, std::size_t open,
                        const std::set<std::string, std::less<>>& keys) {
  std::size_t i = open;
  while (i > 0 && is_space(text[i - 1]))
    --i;
  if (i == 0 || text[i - 1] != ':') return false;
  std::size_t end = i - 1;  // one past the key
  const bool quoted = end > 0 && text[end - 1] == '"';
  if (quoted) --end;
  std::size_t begin = end;
  while (begin > 0 && std::isalpha(static_cast<unsigned char>(text[begin - 1])))
    --begin;
  const std::string_view key(text.data() + begin, end - begin);
  if (!keys.count(key)) return false;
  if (quoted) {
    if (begin == 0 || text[begin - 1] != '"') return false;
    --begin;
  }
  return value_starts_at(text, begin);
}

// One entry as YamlReader::number() accepts it: a plain number, finite.
std::optional<double> finite_number(std::string_view token) {
  const PlainNumber n = read_plain_number(token);
  if (!n.ok() || !std::isfinite(n.value)) return std::nullopt;
  return n.value;
}

struct FlowMatrix {
  Eigen::MatrixXd matrix;
  std::size_t end = 0;  // one past the closing ']'
};

// Cursor over a flow matrix [[a, b], [c, d]] starting at `open`; any surprise ends the reading.
class FlowMatrixReader {
 public:
  FlowMatrixReader(const std::string& text, std::size_t open) : text_(text), at_(open + 1) {}

  std::optional<FlowMatrix> read() {
    std::vector<double> values;  // row-major
    std::size_t rows = 0, cols = 0;
    do {
      skip_blanks();
      if (!take('[') || !read_row(values)) return std::nullopt;
      if (rows == 0) cols = values.size();
      if (values.size() != (++rows) * cols) return std::nullopt;  // a row of another length
      skip_blanks();
    } while (take(','));
    if (!take(']') || !ends_the_value()) return std::nullopt;
    using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    FlowMatrix out;
    out.matrix = Eigen::Map<const RowMajor>(values.data(), static_cast<Eigen::Index>(rows),
                                            static_cast<Eigen::Index>(cols));
    out.end = at_;
    return out;
  }

 private:
  // Appends the numbers of one row, separated by commas, up to its ']'.
  bool read_row(std::vector<double>& row) {
    do {
      skip_blanks();
      const std::size_t begin = at_;
      while (at_ < text_.size() && !ends_a_number(text_[at_]))
        ++at_;
      const std::optional<double> value =
          finite_number(std::string_view(text_.data() + begin, at_ - begin));
      if (!value) return false;
      row.push_back(*value);
      skip_blanks();
    } while (take(','));
    return take(']');
  }

  // After the matrix: its line ends (perhaps with a comment) or its flow collection goes on.
  bool ends_the_value() const {
    std::size_t i = at_;
    while (i < text_.size() && is_space(text_[i]))
      ++i;
    if (i == text_.size()) return true;
    const char c = text_[i];
    return c == '\n' || c == '\r' || c == ',' || c == ']' || c == '}' || (c == '#' && i > at_);
  }

  void skip_blanks() {
    while (at_ < text_.size() && is_blank(text_[at_]))
      ++at_;
  }

  bool take(char c) {
    if (at_ < text_.size() && text_[at_] == c) {
      ++at_;
      return true;
    }
    return false;
  }

  const std::string& text_;
  std::size_t at_;
};

// One past the end of the comment or quoted scalar starting at `at`, or `at` when none starts.
std::size_t skip_comment_or_quote(const std::string& text, std::size_t at) {
  const char c = text[at];
  if (c == '#' && (at == 0 || is_blank(text[at - 1]))) {
    const std::size_t newline = text.find('\n', at);
    return newline == std::string::npos ? text.size() : newline;
  }
  if (c == '"') {
    std::size_t i = at + 1;
    while (i < text.size() && text[i] != '"')
      i += text[i] == '\\' ? 2 : 1;
    return std::min(i + 1, text.size());
  }
  if (c == '\'' && value_starts_at(text, at)) {
    std::size_t i = at + 1;
    while (i < text.size() && !(text[i] == '\'' && (i + 1 >= text.size() || text[i + 1] != '\'')))
      i += text[i] == '\'' ? 2 : 1;
    return std::min(i + 1, text.size());
  }
  return at;
}

}  // namespace

std::string PackedMatrices::pack(const std::string& text) {
  matrices_.clear();
  if (must_stay_unpacked(text)) return text;
  std::string out;
  std::size_t copied = 0;  // text[0, copied) is in `out` or replaced
  for (std::size_t i = 0; i < text.size();) {
    if (const std::size_t skipped = skip_comment_or_quote(text, i); skipped != i) {
      i = skipped;
      continue;
    }
    std::optional<FlowMatrix> flow;
    if (text[i] == '[' && follows_matrix_key(text, i, keys_))
      flow = FlowMatrixReader(text, i).read();
    if (!flow) {
      ++i;
      continue;
    }
    if (out.empty()) out.reserve(text.size());
    out.append(text, copied, i - copied);
    out += std::string(tag) + " " + std::to_string(matrices_.size());
    for (std::size_t k = i; k < flow->end; ++k)
      if (text[k] == '\n') out += '\n';
    matrices_.push_back(std::move(flow->matrix));
    copied = i = flow->end;
  }
  if (matrices_.empty()) return text;
  out.append(text, copied, std::string::npos);
  return out;
}

const Eigen::MatrixXd* PackedMatrices::find(const YAML::Node& node) const {
  if (!node.IsDefined() || !node.IsScalar() || node.Tag() != tag) return nullptr;
  const std::string& index = node.Scalar();
  std::size_t k = 0;
  const auto [end, ec] = std::from_chars(index.data(), index.data() + index.size(), k);
  if (ec != std::errc() || end != index.data() + index.size() || k >= matrices_.size())
    return nullptr;
  return &matrices_[k];
}

}  // namespace floquet::detail
