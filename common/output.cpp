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
  // A write larger than the buffer goes to the file directly (a table's blocks are megabytes):
  // no copy through the buffer.
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    if (n < static_cast<std::streamsize>(buffer_.size())) return std::streambuf::xsputn(s, n);
    if (!flush_buffer() || !write_all(s, static_cast<std::size_t>(n))) return 0;
    return n;
  }

 private:
  bool write_all(const char* p, std::size_t size) {
    const char* end = p + size;
    while (p < end) {
      const ssize_t n = ::write(fd_, p, static_cast<std::size_t>(end - p));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return false;
      p += n;
    }
    return true;
  }
  bool flush_buffer() {
    if (!write_all(pbase(), static_cast<std::size_t>(pptr() - pbase()))) return false;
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

// The longest shortest-round-trip text of a double ("-2.2250738585072014e-308"), with room to
// spare.
constexpr std::size_t kMaxNumberChars = 32;

// format_number's text written at `at`, which has kMaxNumberChars of room; returns the end.
char* put_number(char* at, double value) {
  if (value == 0.0) {  // also folds -0
    *at = '0';
    return at + 1;
  }
  return std::to_chars(at, at + kMaxNumberChars, value).ptr;
}

// format_number's text appended to `out` (the table writers call it per number, with no temporary
// string).
void append_number(std::string& out, double value) {
  char buffer[kMaxNumberChars];
  out.append(buffer, put_number(buffer, value));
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

// Text of consecutive rows in a reusable buffer: sized for the longest numbers, grown only when
// a block needs more, never zero-filled (only the bytes written are touched).
class TextBlock {
 public:
  char* reserve(std::size_t room) {
    if (room > capacity_) {
      text_.reset(new char[room]);
      capacity_ = room;
    }
    return text_.get();
  }
  void set_size(std::size_t size) { size_ = size; }
  const char* data() const { return text_.get(); }
  std::size_t size() const { return size_; }

 private:
  std::unique_ptr<char[]> text_;
  std::size_t capacity_ = 0;
  std::size_t size_ = 0;
};

// Rows [first, last), numbers separated by `delimiter`, each row ending in a newline.
void format_block(const NumericTable& table, std::size_t first, std::size_t last, char delimiter,
                  TextBlock& block) {
  std::size_t room = 1;
  for (std::size_t r = first; r < last; ++r) room += table.rows[r].size() * (kMaxNumberChars + 1);
  char* const start = block.reserve(room);
  char* at = start;
  for (std::size_t r = first; r < last; ++r) {
    const std::vector<double>& row = table.rows[r];
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c) *at++ = delimiter;
      at = put_number(at, row[c]);
    }
    *at++ = '\n';
  }
  block.set_size(static_cast<std::size_t>(at - start));
}

// One file receiving the table's rows with its delimiter.
struct RowSink {
  std::ostream* out;
  char delimiter;
};

// The rows of `table` into every sink, the numbers formatted once. Work goes in rounds: a few
// blocks of consecutive rows are formatted on every core (the first sink's text; the others get
// a copy with their delimiter, as a number's text holds none), then each sink's worker writes
// them in order. The buffers are reused from round to round, so a 100,000-frame table costs a
// few megabytes of text at a time, not the file sizes. The bytes do not depend on the thread
// count.
void write_rows(const NumericTable& table, const std::vector<RowSink>& sinks) {
  constexpr std::size_t kRowsPerBlock = 2048;
  const std::size_t rows = table.rows.size();
  const std::size_t blocks = (rows + kRowsPerBlock - 1) / kRowsPerBlock;
  const std::size_t per_round = 2 * worker_count(0, blocks);
  std::vector<std::vector<TextBlock>> text(per_round);
  for (std::vector<TextBlock>& block : text) block.resize(sinks.size());
  for (std::size_t round_first = 0; round_first < blocks; round_first += per_round) {
    const std::size_t in_round = std::min(per_round, blocks - round_first);
    parallel_for(in_round, 0, [&](std::size_t k) {
      const std::size_t first = (round_first + k) * kRowsPerBlock;
      std::vector<TextBlock>& block = text[k];
      format_block(table, first, std::min(rows, first + kRowsPerBlock), sinks[0].delimiter,
                   block[0]);
      for (std::size_t s = 1; s < sinks.size(); ++s) {
        char* copy = block[s].reserve(block[0].size() + 1);
        std::replace_copy(block[0].data(), block[0].data() + block[0].size(), copy,
                          sinks[0].delimiter, sinks[s].delimiter);
        block[s].set_size(block[0].size());
      }
    });
    parallel_for(sinks.size(), static_cast<unsigned>(sinks.size()), [&](std::size_t s) {
      for (std::size_t k = 0; k < in_round; ++k)
        sinks[s].out->write(text[k][s].data(), static_cast<std::streamsize>(text[k][s].size()));
    });
  }
}

void write_header(std::ostream& out, const std::vector<std::string>& columns, char delimiter) {
  std::string header;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (c) header.push_back(delimiter);
    header += columns[c];
  }
  header.push_back('\n');
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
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
  write_header(file.stream(), table.columns, ',');
  write_rows(table, {{&file.stream(), ','}});
  file.commit();
}

void write_sto(const std::filesystem::path& path, const NumericTable& table,
               const std::string& name, const std::string& time_column, bool in_degrees) {
  AtomicFile file(path);
  write_storage_header(file.stream(), table, name, in_degrees);
  write_header(file.stream(), storage_labels(table, time_column), '\t');
  write_rows(table, {{&file.stream(), '\t'}});
  file.commit();
}

void write_csv_and_sto(const std::filesystem::path& csv_path, const std::filesystem::path& sto_path,
                       const NumericTable& table, const std::string& name,
                       const std::string& time_column, bool in_degrees) {
  // The numbers are formatted once and both files written side by side; neither is in place
  // before both were written.
  AtomicFile csv(csv_path);
  AtomicFile sto(sto_path);
  write_header(csv.stream(), table.columns, ',');
  write_storage_header(sto.stream(), table, name, in_degrees);
  write_header(sto.stream(), storage_labels(table, time_column), '\t');
  write_rows(table, {{&csv.stream(), ','}, {&sto.stream(), '\t'}});
  csv.commit();
  sto.commit();
}

void ensure_directory(const std::filesystem::path& folder) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error)
    throw InputError(location(folder.string()) + "cannot create folder: " + error.message());
}

}  // namespace jointload
