#include "common/output.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cassert>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <streambuf>

#include "common/error.hpp"
#include "common/interrupt_cleanup.hpp"
#include "common/parallel.hpp"

namespace jointload {

namespace {

// The process's umask, read once before main (umask() both reads and sets it, which is not safe
// once threads run): temporary files get the mode an ordinary file would have.
const mode_t kUmask = [] {
  const mode_t mask = ::umask(077);
  ::umask(mask);
  return mask;
}();

// An output stream buffer over a file descriptor (std::ofstream cannot adopt one).
class FdBuffer : public std::streambuf {
 public:
  explicit FdBuffer(int fd) : fd_(fd), buffer_(1 << 16) {
    setp(buffer_.data(), buffer_.data() + buffer_.size());
  }
  ~FdBuffer() override = default;

 protected:
  int_type overflow(int_type c) override {
    if (!flush_buffer()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return flush_buffer() ? 0 : -1; }

 private:
  bool flush_buffer() {
    const char* p = pbase();
    while (p < pptr()) {
      const ssize_t n = ::write(fd_, p, static_cast<std::size_t>(pptr() - p));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return false;
      p += n;
    }
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return true;
  }
  int fd_;
  std::vector<char> buffer_;
};

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path path) : path_(std::move(path)) {
  const std::filesystem::path parent = path_.parent_path();
  const std::string prefix = temporary_prefix(path_);
  remove_left_by_dead_processes(parent, prefix);
  std::string pattern =
      (parent / (prefix + std::to_string(static_cast<long>(::getpid())) + "-XXXXXX")).string();
  const std::unique_lock<std::recursive_mutex> hold = defer_interrupts();  // created = registered
  fd_ = ::mkostemp(pattern.data(), O_CLOEXEC);
  if (fd_ < 0)
    throw InputError(location(path_.string()) + "cannot write file: " + std::strerror(errno));
  temporary_ = pattern;
  remove_on_interrupt(temporary_);
  ::fchmod(fd_, 0666 & ~kUmask);  // mkstemp creates 0600
  buffer_ = std::make_unique<FdBuffer>(fd_);
  out_.rdbuf(buffer_.get());
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !temporary_.empty()) {
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
    keep_on_interrupt(temporary_);
  }
}

void AtomicFile::commit() {
  out_.flush();
  const bool closed = ::close(fd_) == 0;
  fd_ = -1;
  if (!out_ || !closed) throw InputError(location(path_.string()) + "write failed");
  const std::unique_lock<std::recursive_mutex> hold = defer_interrupts();
  if (::rename(temporary_.c_str(), path_.c_str()) != 0)
    throw InputError(location(path_.string()) +
                     "cannot rename into place: " + std::strerror(errno));
  committed_ = true;
  keep_on_interrupt(temporary_);
}

void refuse_output_over_input(const std::filesystem::path& output,
                              const std::filesystem::path& input) {
  if (output.empty() || input.empty()) return;
  std::error_code ec;
  const std::filesystem::path out = std::filesystem::weakly_canonical(output, ec);
  const std::filesystem::path in = std::filesystem::weakly_canonical(input, ec);
  std::error_code missing;
  const bool same = out == in || std::filesystem::equivalent(output, input, missing);
  if (same)
    throw InputError(location(output.string(), 0, "-o") + "is an input of this run (" +
                     input.string() + "); writing it would destroy the input, choose another " +
                     "output file");
}

void NumericTable::add_row(std::vector<double> row) {
  assert(row.size() == columns.size());
  rows.push_back(std::move(row));
}

std::vector<double> NumericTable::column(const std::string& name) const {
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (columns[c] != name) continue;
    std::vector<double> out;
    out.reserve(rows.size());
    for (const auto& row : rows) out.push_back(row[c]);
    return out;
  }
  throw InputError("missing column '" + name + "'");  // the same error as Table::require_column
}

namespace {

// format_number's text appended to `out` (the table writers call it per number, with no temporary
// string).
void append_number(std::string& out, double value) {
  if (value == 0.0) {  // also folds -0
    out.push_back('0');
    return;
  }
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

}  // namespace

std::string format_number(double value) {
  std::string text;
  append_number(text, value);
  return text;
}

std::string format_significant(double value, int digits) {
  if (value == 0.0) return "0";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*g", digits, value);
  return buffer;
}

std::string format_fixed(double value, int decimals, bool sign) {
  char buffer[512];
  std::snprintf(buffer, sizeof(buffer), sign ? "%+.*f" : "%.*f", decimals, value);
  return buffer;
}

namespace {

std::string non_finite_text(double value) {
  return std::isnan(value) ? "nan" : value > 0 ? "inf" : "-inf";
}

// Control characters (newline, tab, CR, DEL ...) become spaces: one header line stays one line.
std::string one_line(const std::string& text) {
  std::string out = text;
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20 || c == '\x7f') c = ' ';
  return out;
}

// The storage name line: one line, never empty, and never read as a header key or as endheader
// (OpenSim takes the first line as a key when its first word is one).
std::string storage_name_line(const std::string& name) {
  std::string line = one_line(name);
  const std::size_t first = line.find_first_not_of(' ');
  if (first == std::string::npos) return "jointload";
  line.erase(0, first);
  std::string key = line.substr(0, line.find_first_of(" ="));
  for (char& c : key) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  static const char* const kKeys[] = {"name",
                                      "nr",
                                      "nrows",
                                      "datarows",
                                      "nc",
                                      "ncolumns",
                                      "datacolumns",
                                      "version",
                                      "indegrees",
                                      "units",
                                      "angles",
                                      "endheader",
                                      "range",
                                      "wrap",
                                      "event",
                                      "enforce_loops",
                                      "enforce_constraints",
                                      "calc_derivatives"};
  bool is_key = key.rfind('#', 0) == 0;
  for (const char* k : kKeys) is_key = is_key || key == k;
  return is_key ? "jointload " + line : line;
}

// A column label: OpenSim separates labels at spaces and tabs, so those (and control characters)
// become underscores.
std::string storage_label(const std::string& text) {
  std::string out = one_line(text);
  std::replace(out.begin(), out.end(), ' ', '_');
  return out;
}

// The rows as text in blocks of consecutive rows, formatted on every core (a 100,000-frame run is
// some 7 million numbers per file, and formatting them was most of the run's time). The blocks
// are the same bytes whatever the thread count.
std::vector<std::string> formatted_rows(const NumericTable& table, char delimiter) {
  constexpr std::size_t kRowsPerBlock = 2048;
  const std::size_t rows = table.rows.size();
  std::vector<std::string> blocks((rows + kRowsPerBlock - 1) / kRowsPerBlock);
  parallel_for(blocks.size(), 0, [&](std::size_t b) {
    std::string& text = blocks[b];
    const std::size_t last = std::min(rows, (b + 1) * kRowsPerBlock);
    for (std::size_t r = b * kRowsPerBlock; r < last; ++r) {
      const std::vector<double>& row = table.rows[r];
      for (std::size_t c = 0; c < row.size(); ++c) {
        if (c) text.push_back(delimiter);
        append_number(text, row[c]);
      }
      text.push_back('\n');
    }
  });
  return blocks;
}

void write_header_and_rows(std::ostream& out, const std::vector<std::string>& columns,
                           const std::vector<std::string>& blocks, char delimiter) {
  std::string header;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (c) header.push_back(delimiter);
    header += columns[c];
  }
  header.push_back('\n');
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
  for (const std::string& block : blocks)
    out.write(block.data(), static_cast<std::streamsize>(block.size()));
}

std::vector<std::string> storage_labels(const NumericTable& table, const std::string& time_column) {
  std::vector<std::string> labels = table.columns;
  for (auto& column : labels) column = column == time_column ? "time" : storage_label(column);
  return labels;
}

void write_storage_header(std::ostream& out, const NumericTable& table, const std::string& name,
                          bool in_degrees) {
  out << storage_name_line(name) << "\nversion=1\nnRows=" << table.rows.size()
      << "\nnColumns=" << table.columns.size() << "\ninDegrees=" << (in_degrees ? "yes" : "no")
      << "\nendheader\n";
}

}  // namespace

void require_finite(const NumericTable& table, const std::string& what,
                    const std::vector<std::string>& nan_columns) {
  std::vector<bool> may_be_nan(table.columns.size(), false);
  for (std::size_t c = 0; c < table.columns.size(); ++c)
    may_be_nan[c] =
        std::find(nan_columns.begin(), nan_columns.end(), table.columns[c]) != nan_columns.end();
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const std::vector<double>& row = table.rows[r];
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (std::isfinite(row[c]) || (may_be_nan[c] && std::isnan(row[c]))) continue;
      std::string where = what + ": row " + std::to_string(r + 1);
      if (c > 0 && std::isfinite(row[0]))
        where += " (" + table.columns[0] + " = " + format_number(row[0]) + ")";
      throw NumericalError(where + ", '" + table.columns[c] + "': " + non_finite_text(row[c]) +
                           " is not finite");
    }
  }
}

void require_finite(double value, const std::string& what) {
  if (!std::isfinite(value))
    throw NumericalError(what + ": " + non_finite_text(value) + " is not finite");
}

void write_csv(const std::filesystem::path& path, const NumericTable& table) {
  AtomicFile file(path);
  write_header_and_rows(file.stream(), table.columns, formatted_rows(table, ','), ',');
  file.commit();
}

void write_sto(const std::filesystem::path& path, const NumericTable& table,
               const std::string& name, const std::string& time_column, bool in_degrees) {
  AtomicFile file(path);
  write_storage_header(file.stream(), table, name, in_degrees);
  write_header_and_rows(file.stream(), storage_labels(table, time_column),
                        formatted_rows(table, '\t'), '\t');
  file.commit();
}

void write_csv_and_sto(const std::filesystem::path& csv_path, const std::filesystem::path& sto_path,
                       const NumericTable& table, const std::string& name,
                       const std::string& time_column, bool in_degrees) {
  std::vector<std::string> blocks = formatted_rows(table, ',');
  AtomicFile csv(csv_path);
  write_header_and_rows(csv.stream(), table.columns, blocks, ',');
  csv.commit();
  // A number's text holds no comma, so the .sto body is the CSV's with tabs.
  for (std::string& block : blocks) std::replace(block.begin(), block.end(), ',', '\t');
  AtomicFile sto(sto_path);
  write_storage_header(sto.stream(), table, name, in_degrees);
  write_header_and_rows(sto.stream(), storage_labels(table, time_column), blocks, '\t');
  sto.commit();
}

void ensure_directory(const std::filesystem::path& folder) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error)
    throw InputError(location(folder.string()) + "cannot create folder: " + error.message());
}

}  // namespace jointload
