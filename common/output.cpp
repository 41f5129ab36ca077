#include "common/output.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <mutex>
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

// Rows [first, last) of `table`, numbers separated by `delimiter`, each row ending in a newline.
// The view's two kinds get their own loop (no per-number test of which kind it is).
void format_block(const NumericTableView& table, std::size_t first, std::size_t last,
                  char delimiter, TextBlock& block) {
  const std::size_t width = table.columns().size();
  char* const start = block.reserve(1 + (last - first) * width * (kMaxNumberChars + 1));
  char* at = start;
  const auto format_rows = [&](const auto& value) {
    for (std::size_t r = first; r < last; ++r) {
      for (std::size_t c = 0; c < width; ++c) {
        if (c) *at++ = delimiter;
        at = put_number(at, value(r, c));
      }
      *at++ = '\n';
    }
  };
  if (const NumericTable* rows = table.table())
    format_rows([rows](std::size_t r, std::size_t c) { return rows->rows[r][c]; });
  else
    format_rows([&table](std::size_t r, std::size_t c) { return table.value(r, c); });
  block.set_size(static_cast<std::size_t>(at - start));
}

// One file receiving the table's rows with its delimiter.
struct RowSink {
  std::ostream* out;
  char delimiter;
};

// The rows of `table` into every sink, the numbers formatted once, as a pipeline: each worker
// (one per core) takes the next block of consecutive rows, formats it (the first sink's text; the
// others get a copy with their delimiter, as a number's text holds none), then writes it to each
// sink as soon as the block before it is in that sink. So one worker formats while another
// writes, no core waits for a whole round, and the text in memory is a block per worker (blocks
// are small enough to stay in cache between formatting and the kernel's copy). The bytes do not
// depend on the thread count: every sink receives the blocks in order.
void write_rows(const NumericTableView& table, const std::vector<RowSink>& sinks,
                unsigned threads) {
  constexpr std::size_t kRowsPerBlock = 256;
  const std::size_t rows = table.row_count();
  const std::size_t blocks = (rows + kRowsPerBlock - 1) / kRowsPerBlock;
  std::mutex mutex;
  std::condition_variable block_written;
  std::vector<std::size_t> blocks_in_sink(sinks.size(), 0);  // guarded by mutex
  std::atomic<std::size_t> next_block{0};
  const std::size_t block_room =
      1 + std::min(rows, kRowsPerBlock) * table.columns().size() * (kMaxNumberChars + 1);
  const unsigned workers = worker_count(threads, blocks);
  parallel_for(workers, workers, [&](std::size_t) {
    // Allocated before taking a block: nothing below throws while another worker may be waiting
    // for this worker's block.
    std::vector<TextBlock> text(sinks.size());
    for (TextBlock& t : text) t.reserve(block_room);
    for (std::size_t k = next_block++; k < blocks; k = next_block++) {
      const std::size_t first = k * kRowsPerBlock;
      format_block(table, first, std::min(rows, first + kRowsPerBlock), sinks[0].delimiter,
                   text[0]);
      for (std::size_t s = 1; s < sinks.size(); ++s) {
        char* copy = text[s].reserve(text[0].size() + 1);
        std::replace_copy(text[0].data(), text[0].data() + text[0].size(), copy, sinks[0].delimiter,
                          sinks[s].delimiter);
        text[s].set_size(text[0].size());
      }
      for (std::size_t s = 0; s < sinks.size(); ++s) {
        {
          std::unique_lock<std::mutex> lock(mutex);
          block_written.wait(lock, [&] { return blocks_in_sink[s] == k; });
        }
        // Alone on this sink until blocks_in_sink[s] moves on (a failed write sets the stream's
        // state, which the file's commit() reports).
        sinks[s].out->write(text[s].data(), static_cast<std::streamsize>(text[s].size()));
        {
          const std::lock_guard<std::mutex> lock(mutex);
          blocks_in_sink[s] = k + 1;
        }
        block_written.notify_all();
      }
    }
  });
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

std::vector<std::string> storage_labels(const NumericTableView& table,
                                        const std::string& time_column) {
  std::vector<std::string> labels = table.columns();
  for (auto& column : labels) column = column == time_column ? "time" : storage_label(column);
  return labels;
}

void write_storage_header(std::ostream& out, const NumericTableView& table, const std::string& name,
                          bool in_degrees) {
  out << storage_name_line(name) << "\nversion=1\nnRows=" << table.row_count()
      << "\nnColumns=" << table.columns().size() << "\ninDegrees=" << (in_degrees ? "yes" : "no")
      << "\nendheader\n";
}

}  // namespace

void require_finite(const NumericTableView& table, const std::string& what,
                    const std::vector<std::string>& nan_columns) {
  const std::vector<std::string>& columns = table.columns();
  std::vector<bool> may_be_nan(columns.size(), false);
  for (std::size_t c = 0; c < columns.size(); ++c)
    may_be_nan[c] =
        std::find(nan_columns.begin(), nan_columns.end(), columns[c]) != nan_columns.end();
  // Blocks of rows on every core; parallel_for rethrows the lowest failing block's error and a
  // block stops at its first bad number, so the error names the first one, as a serial scan would.
  constexpr std::size_t kRowsPerBlock = 4096;
  const std::size_t rows = table.row_count();
  parallel_for((rows + kRowsPerBlock - 1) / kRowsPerBlock, 0, [&](std::size_t b) {
    for (std::size_t r = b * kRowsPerBlock; r < std::min(rows, (b + 1) * kRowsPerBlock); ++r) {
      for (std::size_t c = 0; c < columns.size(); ++c) {
        const double value = table.value(r, c);
        if (std::isfinite(value) || (may_be_nan[c] && std::isnan(value))) continue;
        std::string where = what + ": row " + std::to_string(r + 1);
        if (c > 0 && std::isfinite(table.value(r, 0)))
          where += " (" + columns[0] + " = " + format_number(table.value(r, 0)) + ")";
        throw NumericalError(where + ", '" + columns[c] + "': " + non_finite_text(value) +
                             " is not finite");
      }
    }
  });
}

void require_finite(double value, const std::string& what) {
  if (!std::isfinite(value))
    throw NumericalError(what + ": " + non_finite_text(value) + " is not finite");
}

void write_csv(const std::filesystem::path& path, const NumericTableView& table, unsigned threads) {
  AtomicFile file(path);
  write_header(file.stream(), table.columns(), ',');
  write_rows(table, {{&file.stream(), ','}}, threads);
  file.commit();
}

void write_sto(const std::filesystem::path& path, const NumericTableView& table,
               const std::string& name, const std::string& time_column, bool in_degrees) {
  AtomicFile file(path);
  write_storage_header(file.stream(), table, name, in_degrees);
  write_header(file.stream(), storage_labels(table, time_column), '\t');
  write_rows(table, {{&file.stream(), '\t'}}, 0);
  file.commit();
}

void write_csv_and_sto(const std::filesystem::path& csv_path, const std::filesystem::path& sto_path,
                       const NumericTableView& table, const std::string& name,
                       const std::string& time_column, bool in_degrees, unsigned threads) {
  // The numbers are formatted once and both files written side by side; neither is in place
  // before both were written.
  AtomicFile csv(csv_path);
  AtomicFile sto(sto_path);
  write_header(csv.stream(), table.columns(), ',');
  write_storage_header(sto.stream(), table, name, in_degrees);
  write_header(sto.stream(), storage_labels(table, time_column), '\t');
  write_rows(table, {{&csv.stream(), ','}, {&sto.stream(), '\t'}}, threads);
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
