#pragma once
// The one peak finder: extremes of a table column, optionally over the rows a filter keeps
// (e.g. a flexion window). Ties keep the first row.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "common/numeric_table.hpp"
#include "common/output.hpp"  // users format the peaks they find

namespace jointload {

struct ColumnExtremes {
  double max = 0.0, min = 0.0;
  std::size_t max_row = 0, min_row = 0;
  // The larger in magnitude of max and min (max when they tie): "the peak" of a signed load.
  double peak() const;
  std::size_t peak_row() const;
  bool found = false;  // false when no row was kept
};

// Throws InputError naming the column and the available columns when it is absent.
ColumnExtremes column_extremes(const NumericTableView& table, const std::string& column,
                               const std::function<bool(std::size_t row)>& keep = {});
// Every column's extremes, in column order, in one pass over the rows (the same result as
// column_extremes per column; a long table is read once, row by row).
std::vector<ColumnExtremes> all_column_extremes(const NumericTableView& table);

}  // namespace jointload
