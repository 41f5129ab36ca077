// The table writers (common/output.hpp) on a table of many blocks: write_csv, write_sto and
// write_csv_and_sto write the same numbers in full round-trip precision, the .sto body is the
// CSV's with tabs, and the bytes do not depend on how the rows fall into blocks and rounds.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <random>
#include <string>

#include "common/error.hpp"
#include "common/numeric_table.hpp"
#include "common/output.hpp"
#include "common/table.hpp"
#include "tests/common/scratch_folder.hpp"

namespace jointload {
namespace {

namespace fs = std::filesystem;

NumericTable random_table(std::size_t rows) {
  NumericTable t;
  t.columns = {"t", "a_N", "b_deg", "c"};
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (std::size_t r = 0; r < rows; ++r) {
    const double tiny = std::ldexp(uniform(random), -1000);  // subnormal-range values too
    t.add_row({static_cast<double>(r) / 7.0, uniform(random) * 1e6, tiny,
               r % 5 == 0 ? -0.0 : std::numeric_limits<double>::max() * uniform(random)});
  }
  return t;
}

std::string body_after_header(const std::string& text, const std::string& header_end) {
  return text.substr(text.find(header_end) + header_end.size());
}

TEST(TableWriters, ManyBlocksRoundTripAndTheStoBodyIsTheCsvWithTabs) {
  const fs::path root = testing::scratch_folder("table_writers", "many_blocks");
  const NumericTable table = random_table(20000);  // 79 blocks of 256 rows for the pipeline
  write_csv_and_sto(root / "both.csv", root / "both.sto", table, "test", "t", false);
  write_csv(root / "alone.csv", table);
  write_sto(root / "alone.sto", table, "test", "t", false);
  const std::string csv = read_text_file((root / "both.csv").string());
  const std::string sto = read_text_file((root / "both.sto").string());
  EXPECT_EQ(csv, read_text_file((root / "alone.csv").string()));
  EXPECT_EQ(sto, read_text_file((root / "alone.sto").string()));
  std::string tabbed = body_after_header(csv, "\n");
  for (char& c : tabbed)
    if (c == ',') c = '\t';
  EXPECT_EQ(body_after_header(body_after_header(sto, "endheader\n"), "\n"), tabbed);
  const Table back = read_csv((root / "both.csv").string());
  ASSERT_EQ(back.rows(), table.rows.size());
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    const std::vector<double> read = back.numbers(table.columns[c]);
    for (std::size_t r = 0; r < table.rows.size(); ++r)
      ASSERT_EQ(read[r], table.rows[r][c] == 0.0 ? 0.0 : table.rows[r][c]) << r << ", " << c;
  }
  EXPECT_NE(sto.find("nRows=20000\n"), std::string::npos);
}

// The writers' pipeline (one block formatted while another is written) hands every file its blocks
// in order whatever the number of workers, and a view over row-major values (common/
// numeric_table.hpp) writes the same bytes as the table holding the same numbers.
TEST(TableWriters, BytesDoNotDependOnThreadsOrOnTheTableKind) {
  const fs::path root = testing::scratch_folder("table_writers", "threads");
  const NumericTable table = random_table(20000);  // 79 blocks of 256 rows
  write_csv_and_sto(root / "1.csv", root / "1.sto", table, "test", "t", false, 1);
  const std::string csv = read_text_file((root / "1.csv").string());
  const std::string sto = read_text_file((root / "1.sto").string());
  for (const unsigned threads : {2u, 3u, 7u}) {
    const std::string stem = std::to_string(threads);
    write_csv_and_sto(root / (stem + ".csv"), root / (stem + ".sto"), table, "test", "t", false,
                      threads);
    EXPECT_EQ(read_text_file((root / (stem + ".csv")).string()), csv) << threads << " threads";
    EXPECT_EQ(read_text_file((root / (stem + ".sto")).string()), sto) << threads << " threads";
  }
  // The same numbers as row-major values with a column shown twice, once divided by 4 (exact in
  // binary): the view's columns are the table's "t", "a_N", "b_deg", "c", then "a_N" / 4.
  NumericTable wide = table;
  wide.columns.push_back("a_quarter");
  std::vector<double> values;
  for (std::vector<double>& row : wide.rows) {
    values.insert(values.end(), row.begin(), row.end());
    row.push_back(row[1] / 4.0);
  }
  const NumericTableView view(wide.columns, values.data(), table.rows.size(), 4, {0, 1, 2, 3, 1},
                              {1.0, 1.0, 1.0, 1.0, 4.0});
  write_csv_and_sto(root / "wide.csv", root / "wide.sto", wide, "test", "t", false);
  write_csv_and_sto(root / "view.csv", root / "view.sto", view, "test", "t", false, 3);
  EXPECT_EQ(read_text_file((root / "view.csv").string()),
            read_text_file((root / "wide.csv").string()));
  EXPECT_EQ(read_text_file((root / "view.sto").string()),
            read_text_file((root / "wide.sto").string()));
  const NumericTable back = view.to_table();
  EXPECT_EQ(back.columns, wide.columns);
  EXPECT_EQ(back.rows, wide.rows);
  EXPECT_EQ(view.column("a_quarter"), wide.column("a_quarter"));
}

// require_finite scans blocks of rows on every core and still names the first bad number.
TEST(TableWriters, RequireFiniteNamesTheFirstBadNumberOfALongTable) {
  NumericTable table = random_table(20000);
  for (auto& row : table.rows) row[3] = 1.0;
  table.rows[15000][2] = std::numeric_limits<double>::infinity();
  table.rows[9000][3] = std::nan("");
  table.rows[12000][1] = -std::numeric_limits<double>::infinity();
  try {
    require_finite(table, "loads");
    FAIL() << "no error";
  } catch (const NumericalError& e) {
    EXPECT_EQ(std::string(e.what()),
              "loads: row 9001 (t = " + format_number(9000.0 / 7.0) + "), 'c': nan is not finite");
  }
  try {  // NaN allowed in 'c': the next bad number is the -inf at row 12001
    require_finite(table, "loads", {"c"});
    FAIL() << "no error";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("row 12001"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'a_N': -inf is not finite"), std::string::npos);
  }
}

TEST(TableWriters, AnEmptyTableIsItsHeader) {
  const fs::path root = testing::scratch_folder("table_writers", "empty");
  NumericTable table;
  table.columns = {"t", "x"};
  write_csv(root / "e.csv", table);
  EXPECT_EQ(read_text_file((root / "e.csv").string()), "t,x\n");
}

}  // namespace
}  // namespace jointload
