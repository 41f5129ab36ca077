#include "common/table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <new>
#include <unordered_map>

#include "common/error.hpp"

namespace jointload {
namespace {

constexpr std::uint64_t kDefaultMaxInputBytes = std::uint64_t{1} << 30;  // 1 GiB
constexpr std::size_t kReadChunkBytes = std::size_t{1} << 20;

bool starts_with_bom(const std::string& text) {
  return text.size() >= 3 && text.compare(0, 3, "\xEF\xBB\xBF") == 0;
}

// Walks CSV text record by record (rules in table.hpp).
class CsvScanner {
 public:
  CsvScanner(const std::string& text, const std::string& source)
      : text_(text), source_(source), pos_(starts_with_bom(text) ? 3 : 0) {}

  // Skips blank and comment lines; false at the end of the text.
  bool at_record() {
    while (pos_ < text_.size()) {
      std::size_t p = pos_;
      while (p < text_.size() && (text_[p] == ' ' || text_[p] == '\t')) ++p;
      if (p < text_.size() && text_[p] == '#') {
        while (p < text_.size() && !is_line_end(text_[p])) ++p;
      } else if (p < text_.size() && !is_line_end(text_[p])) {
        return true;
      }
      pos_ = p;
      if (pos_ >= text_.size()) return false;
      consume_line_end();
    }
    return false;
  }

  long line() const { return line_; }

  // The delimiter of the record that starts here: the most frequent of ',', ';' and '\t' outside
  // quotes (comma on a tie or when none occurs). Does not move.
  char detect_delimiter() const {
    std::size_t commas = 0, semicolons = 0, tabs = 0;
    bool quoted = false;
    for (std::size_t p = pos_; p < text_.size(); ++p) {
      const char c = text_[p];
      if (c == '"') quoted = !quoted;  // "" toggles twice: still inside
      if (quoted) continue;
      if (is_line_end(c)) break;
      commas += c == ',';
      semicolons += c == ';';
      tabs += c == '\t';
    }
    if (semicolons > commas && semicolons >= tabs) return ';';
    if (tabs > commas && tabs > semicolons) return '\t';
    return ',';
  }

  // Reads the record at the current position (after at_record() returned true).
  std::vector<std::string> record(char delimiter) {
    std::vector<std::string> cells;
    while (true) {
      cells.push_back(field(delimiter));
      if (pos_ < text_.size() && text_[pos_] == delimiter) {
        ++pos_;
        continue;
      }
      if (pos_ < text_.size()) consume_line_end();
      return cells;
    }
  }

 private:
  static bool is_line_end(char c) { return c == '\n' || c == '\r'; }
  bool is_blank(char c, char delimiter) const {
    return c == ' ' || (c == '\t' && delimiter != '\t');
  }

  void consume_line_end() {
    if (text_[pos_] == '\r' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '\n') ++pos_;
    ++pos_;
    ++line_;
  }

  std::string field(char delimiter) {
    while (pos_ < text_.size() && is_blank(text_[pos_], delimiter)) ++pos_;
    std::string out;
    if (pos_ < text_.size() && text_[pos_] == '"') {
      const long opened = line_;
      ++pos_;
      while (true) {
        if (pos_ >= text_.size())
          throw InputError(location(source_, opened) + "quoted field is never closed");
        const char c = text_[pos_];
        if (c == '"') {
          if (pos_ + 1 < text_.size() && text_[pos_ + 1] == '"') {
            out += '"';
            pos_ += 2;
            continue;
          }
          ++pos_;
          break;
        }
        if (is_line_end(c)) {
          out += '\n';
          consume_line_end();
          continue;
        }
        out += c;
        ++pos_;
      }
      while (pos_ < text_.size() && is_blank(text_[pos_], delimiter)) ++pos_;
      if (pos_ < text_.size() && text_[pos_] != delimiter && !is_line_end(text_[pos_]))
        throw InputError(location(source_, line_) + "text after the closing quote of a field");
      return out;
    }
    const std::size_t first = pos_;
    while (pos_ < text_.size() && text_[pos_] != delimiter && !is_line_end(text_[pos_])) ++pos_;
    std::size_t last = pos_;
    while (last > first && is_blank(text_[last - 1], delimiter)) --last;
    return text_.substr(first, last - first);
  }

  const std::string& text_;
  const std::string& source_;
  std::size_t pos_;
  long line_ = 1;
};

// One optional leading '+' (std::from_chars takes none); false when nothing is left or a sign
// follows it.
bool skip_plus(const char*& first, const char* last) {
  if (first == last) return false;
  if (*first != '+') return true;
  ++first;
  return first != last && *first != '+' && *first != '-';
}

// "SOURCE: not a text file (NUL byte at offset N)", naming UTF-16 when the text starts with its
// byte-order mark (a spreadsheet's "Unicode text" export).
[[noreturn]] void throw_not_text(const std::string& source, const char* start, std::size_t offset) {
  const bool utf16 = offset >= 2 && ((start[0] == '\xFF' && start[1] == '\xFE') ||
                                     (start[0] == '\xFE' && start[1] == '\xFF'));
  if (utf16) throw InputError(location(source) + "UTF-16 text: save the file as UTF-8");
  throw InputError(location(source) + "not a text file (NUL byte at offset " +
                   std::to_string(offset) + ")");
}

const char* delimiter_name(char delimiter) {
  return delimiter == ';' ? "semicolon" : delimiter == '\t' ? "tab" : "comma";
}

}  // namespace

bool parse_double(const std::string& text, double& value) {
  const char* first = text.data();
  const char* last = first + text.size();
  if (!skip_plus(first, last)) return false;
  const auto result = std::from_chars(first, last, value, std::chars_format::general);
  return result.ec == std::errc() && result.ptr == last && std::isfinite(value);
}

bool parse_integer(const std::string& text, long long& value) {
  const char* first = text.data();
  const char* last = first + text.size();
  if (!skip_plus(first, last)) return false;
  const auto result = std::from_chars(first, last, value);
  return result.ec == std::errc() && result.ptr == last;
}

int Table::column_index(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

int Table::require_column(const std::string& name) const {
  const int index = column_index(name);
  if (index < 0) throw InputError(location(source) + "missing column '" + name + "'");
  return index;
}

double Table::number(std::size_t row, int column) const {
  const std::string& cell = cells[row][column];
  double value = 0.0;
  if (!parse_double(cell, value)) {
    std::string what = cell.empty() ? "empty cell" : "'" + cell + "' is not a finite number";
    if (cell.find(',') != std::string::npos) what += " (decimal commas are not read: use '.')";
    throw InputError(location(source, line_numbers[row], columns[column]) + what);
  }
  return value;
}

std::vector<double> Table::numbers(const std::string& column_name) const {
  const int column = require_column(column_name);
  std::vector<double> out(rows());
  for (std::size_t r = 0; r < rows(); ++r) out[r] = number(r, column);
  return out;
}

void require_text(const std::string& text, const std::string& source) {
  const void* nul = std::memchr(text.data(), '\0', text.size());
  if (nul) throw_not_text(source, text.data(), static_cast<const char*>(nul) - text.data());
}

Table parse_csv(const std::string& text, const std::string& source, const CsvOptions& options) {
  if (options.delimiter != 0 && options.delimiter != ',' && options.delimiter != ';' &&
      options.delimiter != '\t')
    throw InputError(location(source) + "CSV delimiter must be comma, semicolon or tab");
  require_text(text, source);
  Table table;
  table.source = source;
  CsvScanner scanner(text, source);
  if (!scanner.at_record()) throw InputError(location(source) + "no header line");
  const char delimiter = options.delimiter ? options.delimiter : scanner.detect_delimiter();
  const long header_line = scanner.line();
  table.columns = scanner.record(delimiter);
  std::unordered_map<std::string, std::size_t> first_at;
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    const std::string& name = table.columns[c];
    if (name.empty())
      throw InputError(location(source, header_line) + "empty column name (column " +
                       std::to_string(c + 1) + ")");
    const auto [at, fresh] = first_at.emplace(name, c);
    if (!fresh)
      throw InputError(location(source, header_line, name) + "column name appears twice (columns " +
                       std::to_string(at->second + 1) + " and " + std::to_string(c + 1) + ")");
  }
  while (scanner.at_record()) {
    const long line = scanner.line();
    std::vector<std::string> cells = scanner.record(delimiter);
    if (cells.size() != table.columns.size())
      throw InputError(location(source, line) + "expected " + std::to_string(table.columns.size()) +
                       " cells, found " + std::to_string(cells.size()) + " (" +
                       delimiter_name(delimiter) + "-separated, from the header line)");
    table.cells.push_back(std::move(cells));
    table.line_numbers.push_back(line);
  }
  return table;
}

std::uint64_t default_max_input_bytes() {
  const char* env = std::getenv("JOINTLOAD_MAX_INPUT_BYTES");
  if (!env || !*env) return kDefaultMaxInputBytes;
  long long bytes = 0;
  if (!parse_integer(env, bytes) || bytes < 1)
    throw InputError(std::string("JOINTLOAD_MAX_INPUT_BYTES='") + env +
                     "': expected a whole number of bytes >= 1");
  return static_cast<std::uint64_t>(bytes);
}

namespace {

// Reads a whole file, bounded by max_bytes; with `text`, a NUL byte stops the read at its chunk.
std::string read_bounded_file(const std::string& path, std::uint64_t max_bytes, bool text_only) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (!error && fs::is_directory(status))
    throw InputError(location(path) + "is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(location(path) + "cannot open file");
  const std::string limit = "the input limit of " + std::to_string(max_bytes) +
                            " bytes (JOINTLOAD_MAX_INPUT_BYTES changes it)";
  // A regular file is read in chunks of its size (plus one byte to see the end), others in 1 MiB.
  std::size_t chunk_bytes = kReadChunkBytes;
  if (!error && fs::is_regular_file(status)) {
    const std::uintmax_t size = fs::file_size(path, error);
    if (!error && size > max_bytes)
      throw InputError(location(path) + "file of " + std::to_string(size) +
                       " bytes is larger than " + limit);
    if (!error)
      chunk_bytes = static_cast<std::size_t>(std::min<std::uintmax_t>(size + 1, chunk_bytes));
  }
  std::string text;
  std::string chunk(chunk_bytes, '\0');
  while (in) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    const std::size_t got = static_cast<std::size_t>(in.gcount());
    if (got == 0) break;
    const void* nul = text_only ? std::memchr(chunk.data(), '\0', got) : nullptr;
    if (nul)
      throw_not_text(path, text.empty() ? chunk.data() : text.data(),
                     text.size() + (static_cast<const char*>(nul) - chunk.data()));
    if (text.size() + got > max_bytes)
      throw InputError(location(path) + "more than " + limit + " read; not read further");
    try {
      text.append(chunk.data(), got);
    } catch (const std::bad_alloc&) {
      throw InputError(location(path) + "out of memory after reading " +
                       std::to_string(text.size()) + " bytes");
    }
  }
  if (in.bad()) throw InputError(location(path) + "read failed");
  return text;
}

}  // namespace

std::string read_text_file(const std::string& path) {
  return read_bounded_file(path, default_max_input_bytes(), true);
}

std::string read_text_file(const std::string& path, std::uint64_t max_bytes) {
  return read_bounded_file(path, max_bytes, true);
}

std::string read_binary_file(const std::string& path) {
  return read_bounded_file(path, default_max_input_bytes(), false);
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t p = starts_with_bom(text) ? 3 : 0;
  while (p < text.size()) {
    const std::size_t end = text.find_first_of("\r\n", p);
    if (end == std::string::npos) {
      lines.push_back(text.substr(p));
      break;
    }
    lines.push_back(text.substr(p, end - p));
    p = end + 1;
    if (text[end] == '\r' && p < text.size() && text[p] == '\n') ++p;
  }
  return lines;
}

Table read_csv(const std::string& path, const CsvOptions& options) {
  const std::string text = read_text_file(path);
  try {
    return parse_csv(text, path, options);
  } catch (const std::bad_alloc&) {
    throw InputError(location(path) + "out of memory parsing its " + std::to_string(text.size()) +
                     " bytes");
  }
}

}  // namespace jointload
