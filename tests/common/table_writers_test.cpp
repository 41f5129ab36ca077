// The table writers (common/output.hpp) on a table of many blocks: write_csv, write_sto and
// write_csv_and_sto write the same numbers in full round-trip precision, the .sto body is the
// CSV's with tabs, and the bytes do not depend on how the rows fall into blocks and rounds.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <random>
#include <string>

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
  const NumericTable table = random_table(20000);  // 10 blocks of 2048 rows, several rounds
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

TEST(TableWriters, AnEmptyTableIsItsHeader) {
  const fs::path root = testing::scratch_folder("table_writers", "empty");
  NumericTable table;
  table.columns = {"t", "x"};
  write_csv(root / "e.csv", table);
  EXPECT_EQ(read_text_file((root / "e.csv").string()), "t,x\n");
}

}  // namespace
}  // namespace jointload
