#pragma once
// Tables of numbers with named columns (units in the names: _deg, _mm, _N, _bw ...), as the result
// writers (common/output.hpp) and the report code read them.
//
// NumericTable owns its numbers, one vector per row. NumericTableView reads a table by (row,
// column) without owning it: either a NumericTable (the implicit conversion lets every reader take
// a view) or a row-major block of values whose table columns are source columns divided by a
// factor. The second kind is how a long run's loads table (physical columns, then each normalised
// column as a physical one divided by the body weight) is checked, summarised and written without
// building it as one vector per row: 100,000 frames x 100 columns would be 80 MB in 100,000
// allocations, of numbers the run already holds. A column with factor 1 is its source value exactly
// (x / 1.0 == x in IEEE arithmetic), so a view gives the same doubles as the table built from the
// same values. The viewed data must outlive the view.
#include <cstddef>
#include <string>
#include <vector>

namespace jointload {

struct NumericTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;

  void add_row(std::vector<double> row);  // asserts the width
  // Throws InputError "missing column 'name'" (as Table::require_column) when absent.
  std::vector<double> column(const std::string& name) const;
};

class NumericTableView {
 public:
  NumericTableView(const NumericTable& table);  // NOLINT(google-explicit-constructor): any reader
  // Column c of row r is values[r * width + source[c]] / divisor[c]; the column names, sources and
  // divisors are copied (they are small), `values` is not.
  NumericTableView(std::vector<std::string> columns, const double* values, std::size_t rows,
                   std::size_t width, std::vector<std::size_t> source, std::vector<double> divisor);

  const std::vector<std::string>& columns() const {
    return table_ ? table_->columns : own_columns_;
  }
  std::size_t row_count() const { return rows_; }
  double value(std::size_t row, std::size_t column) const {
    return table_ ? table_->rows[row][column]
                  : values_[row * width_ + source_[column]] / divisor_[column];
  }
  // The table of a NumericTable view, or nullptr (the writers' fast path reads its rows directly).
  const NumericTable* table() const { return table_; }
  // Throws InputError "missing column 'name'" (as NumericTable::column) when absent.
  std::vector<double> column(const std::string& name) const;
  // A NumericTable with the same numbers (for code that needs one, e.g. the figures).
  NumericTable to_table() const;

 private:
  const NumericTable* table_ = nullptr;
  std::vector<std::string> own_columns_;
  const double* values_ = nullptr;
  std::size_t rows_ = 0;
  std::size_t width_ = 0;
  std::vector<std::size_t> source_;
  std::vector<double> divisor_;
};

}  // namespace jointload
