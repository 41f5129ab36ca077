#include "common/numeric_table.hpp"

#include <algorithm>
#include <cassert>

#include "common/error.hpp"

namespace jointload {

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

NumericTableView::NumericTableView(const NumericTable& table)
    : table_(&table), rows_(table.rows.size()) {}

NumericTableView::NumericTableView(std::vector<std::string> columns, const double* values,
                                   std::size_t rows, std::size_t width,
                                   std::vector<std::size_t> source, std::vector<double> divisor)
    : own_columns_(std::move(columns)),
      values_(values),
      rows_(rows),
      width_(width),
      source_(std::move(source)),
      divisor_(std::move(divisor)) {
  assert(source_.size() == own_columns_.size() && divisor_.size() == own_columns_.size());
  assert(std::all_of(source_.begin(), source_.end(), [&](std::size_t s) { return s < width_; }));
}

std::vector<double> NumericTableView::column(const std::string& name) const {
  const std::vector<std::string>& names = columns();
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (names[c] != name) continue;
    std::vector<double> out(rows_);
    for (std::size_t r = 0; r < rows_; ++r) out[r] = value(r, c);
    return out;
  }
  throw InputError("missing column '" + name + "'");  // the same error as NumericTable::column
}

NumericTable NumericTableView::to_table() const {
  if (table_) return *table_;
  NumericTable out;
  out.columns = columns();
  out.rows.resize(rows_);
  for (std::size_t r = 0; r < rows_; ++r) {
    out.rows[r].resize(out.columns.size());
    for (std::size_t c = 0; c < out.columns.size(); ++c) out.rows[r][c] = value(r, c);
  }
  return out;
}

}  // namespace jointload
