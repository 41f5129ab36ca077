#pragma once
// Result files. Each file is written into a private temporary file beside it (created with
// O_EXCL under an unpredictable name ".NAME.jointload-PID-XXXXXX", so no other run shares it and
// no symlink placed there is followed) and renamed into place on commit(): an interrupted or failed
// run never leaves a half-written result behind, and the rename replaces a symlink at the
// destination rather than writing through it. Numbers are written in the shortest form that reads
// back to the same double (std::to_chars), so runs are byte-reproducible.
#include <filesystem>
#include <fstream>  // users write files next to their results
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "common/data_folder.hpp"  // data_dir(), used with the writers by most commands
#include "common/numeric_table.hpp"

namespace jointload {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path path);
  ~AtomicFile();  // removes the temporary file when commit() was never reached
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  void commit();  // flush, close and rename into place; throws on I/O failure

 private:
  std::filesystem::path path_;
  std::filesystem::path temporary_;
  std::unique_ptr<std::streambuf> buffer_;
  std::ostream out_{nullptr};
  int fd_ = -1;
  bool committed_ = false;
};

// Refuses (InputError) an output file that is `input` itself (the same path, a hard link or a
// symlink to it): writing it would destroy the input. Commands call it for every input file
// before computing anything, e.g. `fit X.csv -o X.csv`.
void refuse_output_over_input(const std::filesystem::path& output,
                              const std::filesystem::path& input);

std::string format_number(double value);
// `value` with `digits` significant digits (printf %.*g; zero, also -0, as "0"): for messages,
// captions and reports, never for result files (those keep format_number's full precision).
std::string format_significant(double value, int digits);
// `value` with `decimals` decimals (printf %.*f), with a leading '+' when `sign` (report tables).
std::string format_fixed(double value, int decimals, bool sign = false);

// `threads` format and write the rows (0: every core); the bytes are the same for any count.
void write_csv(const std::filesystem::path& path, const NumericTableView& table,
               unsigned threads = 0);

// Throws NumericalError at the first NaN or infinity in `table` outside `nan_columns` (columns
// whose documentation says NaN means "not defined here"), naming `what`, the 1-based row, the first
// column's value in that row (the time or angle it belongs to), the column (the quantity) and the
// value: "loads: row 12 (t_s = 0.11), 'quadriceps_bw': inf is not finite". Writers of result files
// call it before writing, so a non-finite number never reaches a file silently.
void require_finite(const NumericTableView& table, const std::string& what,
                    const std::vector<std::string>& nan_columns = {});
// Same for one named value ("fit: 'femur_pos_x_mm' coefficient 2: nan is not finite").
void require_finite(double value, const std::string& what);

// OpenSim storage file (.sto / .mot): header block ending in "endheader", then tab-separated
// columns. OpenSim expects the first column to be time, named "time". No text can split the header
// or add a line to it: the name line has every control character (newline, tab, CR ...) replaced by
// a space and is prefixed with "jointload " when it would read as a header key; column labels have
// spaces and control characters replaced by underscores (OpenSim splits labels at blanks).
void write_sto(const std::filesystem::path& path, const NumericTableView& table,
               const std::string& name, const std::string& time_column, bool in_degrees);

// write_csv and write_sto of the same table, its numbers formatted once.
void write_csv_and_sto(const std::filesystem::path& csv_path, const std::filesystem::path& sto_path,
                       const NumericTableView& table, const std::string& name,
                       const std::string& time_column, bool in_degrees, unsigned threads = 0);

// Creates the folder (and parents); throws InputError naming it when that fails.
void ensure_directory(const std::filesystem::path& folder);

}  // namespace jointload
