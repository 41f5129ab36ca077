#include "common/peaks.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"

namespace jointload {

double ColumnExtremes::peak() const { return std::abs(max) >= std::abs(min) ? max : min; }

std::size_t ColumnExtremes::peak_row() const {
  return std::abs(max) >= std::abs(min) ? max_row : min_row;
}

ColumnExtremes column_extremes(const NumericTableView& table, const std::string& column,
                               const std::function<bool(std::size_t row)>& keep) {
  const std::vector<std::string>& columns = table.columns();
  const auto it = std::find(columns.begin(), columns.end(), column);
  if (it == columns.end()) {
    std::string available;
    for (const std::string& c : columns) available += (available.empty() ? "" : ", ") + c;
    throw InputError("'" + column + "': no such column (columns: " + available + ")");
  }
  const std::size_t c = static_cast<std::size_t>(it - columns.begin());
  ColumnExtremes e;
  for (std::size_t r = 0; r < table.row_count(); ++r) {
    if (keep && !keep(r)) continue;
    const double v = table.value(r, c);
    if (!e.found || v > e.max) e.max = v, e.max_row = r;
    if (!e.found || v < e.min) e.min = v, e.min_row = r;
    e.found = true;
  }
  return e;
}

std::vector<ColumnExtremes> all_column_extremes(const NumericTableView& table) {
  std::vector<ColumnExtremes> extremes(table.columns().size());
  for (std::size_t r = 0; r < table.row_count(); ++r) {
    for (std::size_t c = 0; c < extremes.size(); ++c) {
      ColumnExtremes& e = extremes[c];
      const double v = table.value(r, c);
      if (!e.found || v > e.max) e.max = v, e.max_row = r;
      if (!e.found || v < e.min) e.min = v, e.min_row = r;
      e.found = true;
    }
  }
  return extremes;
}

}  // namespace jointload
