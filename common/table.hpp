#pragma once
// Delimited text tables as read from user files, and the bounded text-file reader every input
// parser uses.
//
// CSV rules (RFC 4180 plus what spreadsheets and lab systems write):
//  - Encoding: UTF-8 (or ASCII); a leading UTF-8 byte-order mark is skipped. A NUL byte anywhere
//    means the file is not text: InputError "FILE: not a text file (NUL byte at offset N)".
//  - Line ends: LF, CRLF or CR alone (the Grand Challenge load-cell files use CR), mixed freely.
//  - Blank lines are skipped; a line whose first non-blank character is '#' is a comment.
//  - The first other line is the header: one name per column, non-empty, no name twice.
//  - Delimiter: comma, semicolon or tab. Unless CsvOptions::delimiter names one, it is the one of
//    the three that occurs most often (outside quotes) in the header line; comma on a tie or when
//    none occurs (a one-column table). Decimal commas are not read (numbers use '.').
//  - A field may be double-quoted: inside quotes the delimiter, line ends and '#' are text and ""
//    is one '"'. Blanks around a field (and around a quoted field's quotes) are dropped; blanks
//    inside quotes are kept. A quote left open at the end of the file is an error naming the line
//    where it opened.
//  - Every row has exactly as many cells as the header.
// Numbers (parse_double, Table::number) are read locale-free with std::from_chars in full: an
// optional leading '+', no trailing text, NaN and infinities rejected.
//
// Every accessor that can fail throws InputError naming the file, the line and the column, so a bad
// input file is reported in one line.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace jointload {

class Table {
 public:
  std::string source;                           // file name used in messages
  std::vector<std::string> columns;             // header
  std::vector<std::vector<std::string>> cells;  // cells[row][column], text after unquoting
  std::vector<long> line_numbers;               // file line where each row starts (1-based)

  std::size_t rows() const { return cells.size(); }
  bool has_column(const std::string& name) const { return column_index(name) >= 0; }
  // -1 when absent.
  int column_index(const std::string& name) const;
  // Throws "FILE: missing column 'name'" when absent.
  int require_column(const std::string& name) const;
  // Finite number in a cell; throws naming file, line and column when empty, not a number or
  // NaN/inf.
  double number(std::size_t row, int column) const;
  std::vector<double> numbers(const std::string& column_name) const;
  const std::string& text(std::size_t row, int column) const { return cells[row][column]; }
};

struct CsvOptions {
  char delimiter = 0;  // ',', ';' or '\t'; 0 = detect from the header line (rule above)
};

// Parses CSV text by the rules above. Throws InputError on a missing header, an empty or repeated
// column name, an unterminated quote, text after a closing quote, ragged rows or a NUL byte.
Table parse_csv(const std::string& text, const std::string& source, const CsvOptions& options = {});
// Reads (read_text_file) and parses a CSV file.
Table read_csv(const std::string& path, const CsvOptions& options = {});

// Largest input file read_text_file accepts by default: 1 GiB, or the JOINTLOAD_MAX_INPUT_BYTES
// environment variable (a whole number of bytes) when set.
std::uint64_t default_max_input_bytes();

// Reads a whole text file into a string, never more than max_bytes: throws InputError naming the
// path when it cannot be opened, is a folder, is larger than max_bytes (checked before reading for
// a regular file, while reading for a device or pipe) or holds a NUL byte (reading stops at the
// first chunk that has one, so /dev/zero fails at once).
std::string read_text_file(const std::string& path);
std::string read_text_file(const std::string& path, std::uint64_t max_bytes);
// The same bounds for a binary file (a C3D): NUL bytes are data there.
std::string read_binary_file(const std::string& path);

// Throws InputError "SOURCE: not a text file (NUL byte at offset N)" when `text` holds a NUL.
void require_text(const std::string& text, const std::string& source);

// Splits text into lines at LF, CRLF or CR (line terminators removed; a final terminator does not
// start an empty line). A leading UTF-8 byte-order mark is dropped.
std::vector<std::string> split_lines(const std::string& text);

// Parses a finite double in full, locale-free (std::from_chars; optional leading '+'). Returns
// false on failure, leaving `value` unspecified.
bool parse_double(const std::string& text, double& value);
// Parses a whole decimal integer in full (optional sign); false when not one or out of range.
bool parse_integer(const std::string& text, long long& value);

}  // namespace jointload
