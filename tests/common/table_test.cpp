#include "common/table.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "common/output.hpp"
#include "common/spelling.hpp"

namespace jointload {
namespace {

TEST(Table, ParsesHeaderCommentsAndNumbers) {
  const Table t = parse_csv("# comment\na, b\n1, 2.5\n\n3,4\n", "mem.csv");
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.columns[1], "b");
  EXPECT_DOUBLE_EQ(t.numbers("b")[0], 2.5);
  EXPECT_EQ(t.line_numbers[1], 5);
}

TEST(Table, ErrorsNameFileLineAndColumn) {
  const Table t = parse_csv("a,b\n1,nan\n", "x.csv");
  try {
    t.numbers("b");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "x.csv:2: 'b': 'nan' is not a finite number");
  }
  EXPECT_THROW(t.numbers("c"), InputError);
  EXPECT_THROW(parse_csv("a,b\n1\n", "r.csv"), InputError);
  EXPECT_THROW(read_csv("/nonexistent/file.csv"), InputError);
}

TEST(Output, NumbersRoundTripAndFilesAreAtomic) {
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(-0.0), "0");
  double back = 0;
  ASSERT_TRUE(parse_double(format_number(1.0 / 3.0), back));
  EXPECT_EQ(back, 1.0 / 3.0);
  const auto dir = std::filesystem::temp_directory_path() / "jointload_output_test";
  ensure_directory(dir);
  {
    AtomicFile f(dir / "never.csv");
    f.stream() << "half";
  }  // not committed
  EXPECT_FALSE(std::filesystem::exists(dir / "never.csv"));
  EXPECT_TRUE(std::filesystem::is_empty(dir));  // no temporary file left
  NumericTable table{{"t_s", "x_m"}, {}};
  table.add_row({0.0, 1.5});
  write_sto(dir / "a.sto", table, "test", "t_s", false);
  const Table back_table = parse_csv(read_text_file((dir / "a.sto").string()).substr(0), "a.sto");
  EXPECT_FALSE(back_table.columns.empty());
  std::filesystem::remove_all(dir);
}

// Formatting once for both files (write_csv_and_sto), in blocks on every core, gives the bytes
// of the separate writers, over several blocks and for a run of one row.
TEST(Output, CsvAndStoFromOneFormattingEqualTheSeparateWriters) {
  const auto dir = std::filesystem::temp_directory_path() / "jointload_output_blocks_test";
  ensure_directory(dir);
  for (const std::size_t rows : {std::size_t{1}, std::size_t{5000}}) {
    NumericTable table{{"t_s", "x m", "y_N"}, {}};
    for (std::size_t r = 0; r < rows; ++r)
      table.add_row({r * 0.01, std::sin(double(r)) * 1e-7, -1.0 / (1.0 + r)});
    write_csv(dir / "a.csv", table);
    write_sto(dir / "a.sto", table, "run", "t_s", true);
    write_csv_and_sto(dir / "b.csv", dir / "b.sto", table, "run", "t_s", true);
    EXPECT_EQ(read_text_file((dir / "a.csv").string()), read_text_file((dir / "b.csv").string()));
    EXPECT_EQ(read_text_file((dir / "a.sto").string()), read_text_file((dir / "b.sto").string()));
    const Table back = read_csv((dir / "b.csv").string());
    ASSERT_EQ(back.rows(), rows);
    EXPECT_EQ(back.numbers("y_N")[rows - 1], table.rows[rows - 1][2]);
  }
  std::filesystem::remove_all(dir);
}

// Issue 16: a missing column is one exception type and message, whichever table it is asked of.
TEST(Output, AMissingColumnIsTheSameInputErrorForEveryTable) {
  NumericTable numbers{{"t_s", "x_m"}, {}};
  numbers.add_row({0.0, 1.5});
  EXPECT_EQ(numbers.column("x_m"), std::vector<double>{1.5});
  const Table text = parse_csv("t_s,x_m\n0,1.5\n", "t.csv");
  for (const auto& ask : std::vector<std::function<void()>>{[&] { numbers.column("y_m"); },
                                                            [&] { text.numbers("y_m"); }}) {
    try {
      ask();
      ADD_FAILURE() << "no error for a missing column";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("missing column 'y_m'"), std::string::npos) << e.what();
    } catch (...) {
      ADD_FAILURE() << "a missing column threw something other than InputError";
    }
  }
}

// ---- Issue 16: the CSV reader accepts what spreadsheets and lab systems write ----

// The registration-style header with three columns, in every accepted dialect, reads the same.
void expect_three_rows(const Table& t) {
  ASSERT_EQ(t.columns.size(), 3u) << t.source;
  EXPECT_EQ(t.columns[0], "flexion_deg") << t.source;
  ASSERT_EQ(t.rows(), 3u) << t.source;
  EXPECT_EQ(t.numbers("flexion_deg")[2], 60.0) << t.source;
  EXPECT_EQ(t.numbers("b")[1], -2.5) << t.source;
}

TEST(Table, SkipsAUtf8ByteOrderMark) {
  expect_three_rows(
      parse_csv("\xEF\xBB\xBF"
                "flexion_deg,b,c\n0,1,2\n30,-2.5,3\n60,4,5\n",
                "bom.csv"));
}

TEST(Table, ReadsCrOnlyCrLfAndMixedLineEnds) {
  expect_three_rows(parse_csv("flexion_deg,b,c\r0,1,2\r30,-2.5,3\r60,4,5\r", "cr.csv"));
  expect_three_rows(parse_csv("flexion_deg,b,c\r\n0,1,2\r\n30,-2.5,3\r\n60,4,5", "crlf.csv"));
  const Table mixed =
      parse_csv("# c\rflexion_deg,b,c\n0,1,2\r\n\r30,-2.5,3\r60,4,5\n", "mixed.csv");
  expect_three_rows(mixed);
  EXPECT_EQ(mixed.line_numbers[0], 3);  // CR, LF and CRLF each end one line
  EXPECT_EQ(mixed.line_numbers[1], 5);
}

TEST(Table, DetectsSemicolonAndTabDelimitersFromTheHeader) {
  expect_three_rows(parse_csv("flexion_deg;b;c\n0;1;2\n30;-2.5;3\n60;4;5\n", "semi.csv"));
  expect_three_rows(parse_csv("flexion_deg\tb\tc\n0\t1\t2\n30\t-2.5\t3\n60\t4\t5\n", "tab.csv"));
  // A header with commas inside quotes is still semicolon-separated.
  const Table t = parse_csv("\"a,b,c\";d\n1;2\n", "q.csv");
  ASSERT_EQ(t.columns.size(), 2u);
  EXPECT_EQ(t.columns[0], "a,b,c");
}

TEST(Table, ReadsQuotedFieldsByRfc4180) {
  const Table t = parse_csv(
      "name,\"value, N\",note\n"
      "\"Smith, J.\",1,\"said \"\"hi\"\"\"\n"
      "  \"two\nlines\"  ,2,\"# not a comment\"\n"
      "plain, 3 ,\"\"\n",
      "quotes.csv");
  ASSERT_EQ(t.rows(), 3u);
  EXPECT_EQ(t.columns[1], "value, N");
  EXPECT_EQ(t.text(0, 0), "Smith, J.");
  EXPECT_EQ(t.text(0, 2), "said \"hi\"");
  EXPECT_EQ(t.text(1, 0), "two\nlines");  // a newline inside quotes is text
  EXPECT_EQ(t.text(1, 2), "# not a comment");
  EXPECT_EQ(t.line_numbers[2], 5);  // the quoted newline counted as a file line
  EXPECT_EQ(t.number(2, 1), 3.0);
  EXPECT_EQ(t.text(2, 2), "");
}

// Message of the InputError that parsing `text` throws ("" when none).
std::string csv_error(const std::string& text) {
  try {
    parse_csv(text, "bad.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Table, RejectsBrokenQuotesNamingTheLine) {
  EXPECT_EQ(csv_error("a,b\n1,2\n\"3,4\n5,6\n"), "bad.csv:3: quoted field is never closed");
  EXPECT_EQ(csv_error("a,b\n\"1\"x,2\n"), "bad.csv:2: text after the closing quote of a field");
}

TEST(Table, RejectsDuplicateColumnNamesNamingBothPositions) {
  EXPECT_EQ(csv_error("# x\nt_s,force_N,moment,force_N\n1,2,3,4\n"),
            "bad.csv:2: 'force_N': column name appears twice (columns 2 and 4)");
}

TEST(Table, RejectsNulBytesAsNotText) {
  EXPECT_EQ(csv_error(std::string("a,b\n1,\0\n", 8)),
            "bad.csv: not a text file (NUL byte at offset 6)");
  EXPECT_EQ(csv_error(std::string("\xFF\xFE"
                                  "a\0,\0",
                                  6)),
            "bad.csv: UTF-16 text: save the file as UTF-8");
  EXPECT_EQ(csv_error(std::string("\xFE\xFF\0a", 4)),
            "bad.csv: UTF-16 text: save the file as UTF-8");
}

TEST(Table, NumbersAreParsedInFullWithoutLocale) {
  double v = 0;
  EXPECT_TRUE(parse_double("+6", v));
  EXPECT_EQ(v, 6.0);
  EXPECT_TRUE(parse_double("-1.5e-3", v));
  EXPECT_EQ(v, -1.5e-3);
  EXPECT_TRUE(parse_double(".5", v));
  EXPECT_EQ(v, 0.5);
  for (const char* bad : {"", "+", "+-1", "++1", " 1", "1 ", "1,5", "0x10", "1e400", "inf", "-inf",
                          "nan", "NaN", "infinity", "1.2.3", "5x"})
    EXPECT_FALSE(parse_double(bad, v)) << bad;
  long long n = 0;
  EXPECT_TRUE(parse_integer("2147483647", n));
  EXPECT_EQ(n, 2147483647);
  for (const char* bad : {"1e3", "1.0", "99999999999999999999", "", "+"})
    EXPECT_FALSE(parse_integer(bad, n)) << bad;
}

TEST(Table, DecimalCommaGivesAHint) {
  const Table t = parse_csv("a;b\n1,5;2\n", "eu.csv");
  try {
    t.number(0, 0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(
        e.what(),
        "eu.csv:2: 'a': '1,5' is not a finite number (decimal commas are not read: use '.')");
  }
}

TEST(Table, ExplicitDelimiterOverridesDetection) {
  CsvOptions options;
  options.delimiter = ',';
  const Table t = parse_csv("a;b,c\n1;2,3\n", "x.csv", options);
  ASSERT_EQ(t.columns.size(), 2u);
  EXPECT_EQ(t.columns[0], "a;b");
  options.delimiter = '|';
  EXPECT_THROW(parse_csv("a|b\n", "x.csv", options), InputError);
}

class TextFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("jointload_text_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const auto path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
  }
  std::string error_of(const std::string& path, std::uint64_t limit) {
    try {
      read_text_file(path, limit);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  std::filesystem::path dir_;
};

TEST_F(TextFileTest, RefusesAFileAboveTheLimitBeforeReading) {
  const std::string path = write("big.csv", std::string(2000, 'a'));
  EXPECT_EQ(read_text_file(path, 2000).size(), 2000u);
  EXPECT_EQ(error_of(path, 1999), path +
                                      ": file of 2000 bytes is larger than the input limit of 1999 "
                                      "bytes (JOINTLOAD_MAX_INPUT_BYTES changes it)");
}

TEST_F(TextFileTest, StopsAtOnceOnADeviceOfZeros) {
  // /dev/zero never ends: the first chunk's NUL stops the read instead of growing to the limit.
  EXPECT_EQ(error_of("/dev/zero", std::uint64_t{1} << 40),
            "/dev/zero: not a text file (NUL byte at offset 0)");
  EXPECT_EQ(error_of("/dev/urandom", 1u << 20).rfind("/dev/urandom: not a text file", 0), 0u);
}

TEST_F(TextFileTest, NamesAFolderAndAMissingFile) {
  EXPECT_EQ(error_of(dir_.string(), 100), dir_.string() + ": is a folder, not a file");
  EXPECT_EQ(error_of((dir_ / "none.csv").string(), 100),
            (dir_ / "none.csv").string() + ": cannot open file");
}

TEST_F(TextFileTest, EnvironmentSetsTheDefaultLimit) {
  const std::string path = write("t.csv", "a\n1\n");
  ::setenv("JOINTLOAD_MAX_INPUT_BYTES", "3", 1);
  EXPECT_THROW(read_csv(path), InputError);
  ::setenv("JOINTLOAD_MAX_INPUT_BYTES", "lots", 1);
  EXPECT_THROW(default_max_input_bytes(), InputError);
  ::unsetenv("JOINTLOAD_MAX_INPUT_BYTES");
  EXPECT_EQ(default_max_input_bytes(), std::uint64_t{1} << 30);
  EXPECT_EQ(read_csv(path).rows(), 1u);
}

TEST(Table, SplitLinesHandlesEveryLineEnd) {
  EXPECT_EQ(split_lines("a\rb\r\nc\nd"), (std::vector<std::string>{"a", "b", "c", "d"}));
  EXPECT_EQ(split_lines("\xEF\xBB\xBFx\n\n"), (std::vector<std::string>{"x", ""}));
  EXPECT_TRUE(split_lines("").empty());
}

// ---- Issue 16: non-finite results never reach a file silently ----

TEST(Output, RequireFiniteNamesRowTimeAndColumn) {
  NumericTable t{{"t_s", "force_N", "strain"}, {}};
  t.add_row({0.0, 1.0, std::nan("")});
  t.add_row({0.5, std::numeric_limits<double>::infinity(), 0.1});
  try {
    require_finite(t, "loads", {"strain"});  // strain documents NaN; the inf is the first bad cell
    FAIL();
  } catch (const NumericalError& e) {
    EXPECT_STREQ(e.what(), "loads: row 2 (t_s = 0.5), 'force_N': inf is not finite");
  }
  try {
    require_finite(t, "loads");
    FAIL();
  } catch (const NumericalError& e) {
    EXPECT_STREQ(e.what(), "loads: row 1 (t_s = 0), 'strain': nan is not finite");
  }
  t.rows[1][1] = 2.0;
  EXPECT_NO_THROW(require_finite(t, "loads", {"strain"}));
  EXPECT_THROW(require_finite(-std::numeric_limits<double>::infinity(), "x"), NumericalError);
  EXPECT_NO_THROW(require_finite(1e308, "x"));
}

TEST(Output, StorageHeaderCannotBeSplitByTheName) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("jointload_sto_header_" + std::to_string(::getpid()));
  ensure_directory(dir);
  NumericTable table{{"t_s", "x\nm"}, {}};
  table.add_row({0.0, 1.5});
  for (const std::string name : {"evil\nendheader\nfoo\tbar", "nRows=99", "  endheader", ""}) {
    write_sto(dir / "a.sto", table, name, "t_s", false);
    const std::vector<std::string> lines = split_lines(read_text_file((dir / "a.sto").string()));
    ASSERT_EQ(lines.size(), 8u) << name;  // name, version, nRows, nColumns, inDegrees, endheader,
    EXPECT_EQ(lines[5], "endheader");     // labels, one row
    EXPECT_EQ(lines[6], "time\tx_m");
    EXPECT_EQ(lines[0].find_first_of("\t\r\n"), std::string::npos);
  }
  write_sto(dir / "a.sto", table, "evil\nendheader\nfoo", "t_s", false);
  EXPECT_EQ(split_lines(read_text_file((dir / "a.sto").string()))[0], "evil endheader foo");
  write_sto(dir / "a.sto", table, "nRows=99", "t_s", false);
  EXPECT_EQ(split_lines(read_text_file((dir / "a.sto").string()))[0], "jointload nRows=99");
  std::filesystem::remove_all(dir);
}

// ---- Closest names for messages ----

TEST(Spelling, ClosestNameWithinALimit) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  const std::vector<std::string> commands = {"inverse", "fit",   "fit-surface",
                                             "forward", "stats", "study"};
  EXPECT_EQ(closest_name("invrse", commands), "inverse");
  EXPECT_EQ(closest_name("stat", commands), "stats");
  EXPECT_EQ(closest_name("fitsurface", commands), "fit-surface");
  EXPECT_EQ(closest_name("xyzzy", commands), "");
}

}  // namespace
}  // namespace jointload
