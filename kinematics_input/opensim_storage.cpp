#include "kinematics_input/opensim_storage.hpp"

#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <filesystem>
#include <new>
#include <unordered_map>

#include "common/error.hpp"
#include "common/output.hpp"
#include "common/table.hpp"

namespace jointload::kin {
namespace {

constexpr double kDegreesPerRadian = 180.0 / M_PI;

std::string lower(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

// Runs of spaces and tabs separate fields (OpenSim: strtok on " \t" and stream >>).
std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::size_t p = 0;
  while (true) {
    p = line.find_first_not_of(" \t", p);
    if (p == std::string::npos) return out;
    const std::size_t end = line.find_first_of(" \t", p);
    out.push_back(line.substr(p, end == std::string::npos ? std::string::npos : end - p));
    if (end == std::string::npos) return out;
    p = end;
  }
}

// A whole number in 0..INT_MAX (OpenSim keeps these in an int).
int header_count(const std::string& value, const std::string& source, long line,
                 const char* field) {
  long long n = 0;
  if (!parse_integer(value, n) || n < 0 || n > INT_MAX)
    throw InputError(location(source, line, field) + "'" + value +
                     "' is not a whole number from 0 to " + std::to_string(INT_MAX));
  return static_cast<int>(n);
}

bool is_mot(const std::string& source) {
  return lower(std::filesystem::path(source).extension().string()) == ".mot";
}

}  // namespace

int StorageTable::column_index(const std::string& label) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == label) return static_cast<int>(i);
  return -1;
}

StorageTable parse_storage(const std::string& text, const std::string& source) {
  require_text(text, source);
  StorageTable table;
  table.source = source;
  const std::vector<std::string> lines = split_lines(text);
  std::size_t next = 0;  // index of the line after endheader
  bool header_done = false;
  bool first_line = true;
  int declared_rows = -1, declared_columns = -1;
  long degrees_line = 0;  // line of the inDegrees / Angles statement
  for (; next < lines.size() && !header_done; ++next) {
    const long line_number = static_cast<long>(next) + 1;
    const std::string line = trim(lines[next]);
    if (line.empty()) continue;
    const std::size_t delim = line.find_first_of(" \t=");
    const std::string key = lower(line.substr(0, delim));
    const std::size_t rest_at =
        delim == std::string::npos ? delim : line.find_first_not_of(" \t=", delim);
    const std::string value = rest_at == std::string::npos ? "" : line.substr(rest_at);
    if (key == "endheader") {
      header_done = true;
    } else if (key == "name") {
      table.name = value;
    } else if (key == "nrows" || key == "nr" || key == "datarows") {
      declared_rows = header_count(value, source, line_number, "nRows");
    } else if (key == "ncolumns" || key == "nc" || key == "datacolumns") {
      declared_columns = header_count(value, source, line_number, "nColumns");
    } else if (key == "version") {
      table.version = header_count(value, source, line_number, "version");
    } else if (key == "indegrees") {
      const std::string answer = lower(value);
      if (answer != "yes" && answer != "y" && answer != "no" && answer != "n")
        throw InputError(location(source, line_number, "inDegrees") + "'" + value +
                         "' is not yes, y, no or n");
      table.in_degrees = answer[0] == 'y';
      table.in_degrees_given = true;
      degrees_line = line_number;
      table.angle_unit_reason =
          "inDegrees=" + value + " (line " + std::to_string(line_number) + ")";
    } else if (key == "angles" && (lower(line) == "angles are in degrees." ||
                                   lower(line) == "angles are in radians.")) {
      table.in_degrees = lower(line) == "angles are in degrees.";
      table.in_degrees_given = true;
      degrees_line = line_number;
      table.angle_unit_reason = "'" + line + "' (line " + std::to_string(line_number) + ")";
    } else if (first_line) {
      table.name = line;
    }
    first_line = false;
  }
  if (!header_done) throw InputError(location(source) + "no 'endheader' line");

  // OpenSim: a version-0 .mot is in degrees whatever its header says.
  if (table.version < 1 && is_mot(source)) {
    if (table.in_degrees_given && !table.in_degrees)
      throw InputError(location(source, degrees_line, "inDegrees") +
                       "a version-0 .mot file says radians, but OpenSim reads version-0 .mot files "
                       "in degrees; add 'version=1' to the header to have it read in radians");
    if (!table.in_degrees_given)
      table.angle_unit_reason =
          "version-0 .mot file without inDegrees: degrees, as OpenSim reads it";
    table.in_degrees = true;
  } else if (!table.in_degrees_given) {
    table.angle_unit_reason = "no inDegrees line: radians, as OpenSim reads it";
  }

  long labels_line = 0;
  for (; next < lines.size(); ++next) {
    const long line_number = static_cast<long>(next) + 1;
    std::vector<std::string> cells = fields(lines[next]);
    if (cells.empty()) continue;
    if (table.columns.empty()) {
      std::unordered_map<std::string, std::size_t> first_at;
      for (std::size_t c = 0; c < cells.size(); ++c) {
        const auto [at, fresh] = first_at.emplace(cells[c], c);
        if (!fresh)
          throw InputError(location(source, line_number, cells[c]) +
                           "column label appears twice (columns " + std::to_string(at->second + 1) +
                           " and " + std::to_string(c + 1) + ")");
      }
      table.columns = std::move(cells);
      labels_line = line_number;
      continue;
    }
    if (cells.size() != table.columns.size())
      throw InputError(location(source, line_number) + "expected " +
                       std::to_string(table.columns.size()) + " columns, found " +
                       std::to_string(cells.size()));
    std::vector<double> row(cells.size());
    for (std::size_t c = 0; c < cells.size(); ++c)
      if (!parse_double(cells[c], row[c]))
        throw InputError(location(source, line_number, table.columns[c]) + "'" + cells[c] +
                         "' is not a finite number");
    table.rows.push_back(std::move(row));
    table.line_numbers.push_back(line_number);
  }
  if (table.columns.empty())
    throw InputError(location(source) + "no column labels after endheader");
  if (declared_columns >= 0 && declared_columns != static_cast<int>(table.columns.size()))
    throw InputError(location(source, labels_line, "nColumns") + "header says " +
                     std::to_string(declared_columns) + " columns, the label line has " +
                     std::to_string(table.columns.size()));
  if (declared_rows >= 0 && declared_rows != static_cast<long>(table.rows.size()))
    throw InputError(location(source, 0, "nRows") + "header says " + std::to_string(declared_rows) +
                     " rows, the file has " + std::to_string(table.rows.size()));
  return table;
}

StorageTable read_storage(const std::string& path) {
  const std::string text = read_text_file(path);
  try {
    return parse_storage(text, path);
  } catch (const std::bad_alloc&) {
    throw InputError(location(path) + "out of memory parsing its " + std::to_string(text.size()) +
                     " bytes");
  }
}

namespace {

bool is_angle_column(const std::string& name) {
  return name.size() > 4 && name.compare(name.size() - 4, 4, "_deg") == 0;
}

// The values of registration column `column` from `entry`, in the column's unit.
std::vector<double> mapped_values(const StorageTable& storage, const CoordinateMap& map,
                                  const std::string& column, const CoordinateSource& entry) {
  std::vector<double> out(storage.rows.size());
  if (entry.value) {
    std::fill(out.begin(), out.end(), *entry.value);
    return out;
  }
  const int index = storage.column_index(entry.coordinate);
  if (index < 0)
    throw InputError(location(storage.source) + "no column '" + entry.coordinate + "' (" +
                     location(map.source, entry.line, column) + "maps it to '" + column + "')");
  double factor = 1.0;
  switch (entry.unit) {
    case SourceUnit::FileAngle:
      factor = storage.in_degrees ? 1.0 : kDegreesPerRadian;
      break;
    case SourceUnit::Radians:
      factor = kDegreesPerRadian;
      break;
    case SourceUnit::Metres:
      factor = 1000.0;
      break;
    case SourceUnit::Degrees:
    case SourceUnit::Millimetres:
    case SourceUnit::Seconds:
      break;
  }
  for (std::size_t r = 0; r < out.size(); ++r) {
    out[r] = entry.scale * (factor * storage.rows[r][index]) + entry.offset;
    if (!std::isfinite(out[r]))
      throw InputError(location(storage.source, storage.line_numbers[r], entry.coordinate) +
                       "mapped to '" + column + "' it is not finite");
  }
  return out;
}

// The built-in map's flexion must become positive somewhere: else the model counts it negative.
void require_positive_flexion(const std::vector<double>& flexion, const StorageTable& storage,
                              const CoordinateMap& map) {
  if (flexion.empty() || *std::max_element(flexion.begin(), flexion.end()) > 0.0) return;
  const std::string& coordinate = map.columns.at("flexion_deg").coordinate;
  throw InputError(location(storage.source, 0, coordinate) +
                   "flexion is never positive under the " + map.source +
                   "; gait2392-family models count knee flexion negative: give a coordinate map "
                   "with flexion_deg: {coordinate: " +
                   coordinate + ", scale: -1}");
}

}  // namespace

RegistrationTable registration_from_storage(const StorageTable& storage, std::size_t min_frames,
                                            const CoordinateMap* map, Side side) {
  CoordinateMap fallback;
  const bool use_default = !map && storage.column_index("flexion_deg") < 0;
  if (use_default) {
    fallback = default_coordinate_map(side);
    if (storage.column_index(fallback.columns.at("flexion_deg").coordinate) >= 0) map = &fallback;
  }
  // Re-express as a CSV table so the registration checks (and their messages) are shared.
  Table table;
  table.source = storage.source;
  table.line_numbers = storage.line_numbers;
  std::vector<std::vector<double>> columns;
  auto add = [&](const std::string& name, std::vector<double> values) {
    table.columns.push_back(name);
    columns.push_back(std::move(values));
  };
  std::vector<std::string> wanted;
  for (const char* name : required_registration_columns()) wanted.emplace_back(name);
  for (const char* name : optional_registration_columns()) wanted.emplace_back(name);
  const std::size_t required_count = required_registration_columns().size();
  for (std::size_t w = 0; w < wanted.size(); ++w) {
    const std::string& name = wanted[w];
    if (map && map->columns.count(name)) {
      add(name, mapped_values(storage, *map, name, map->columns.at(name)));
      if (map == &fallback && name == "flexion_deg")
        require_positive_flexion(columns.back(), storage, *map);
      continue;
    }
    int index = storage.column_index(name);
    if (index < 0 && name == "time_s" && !storage.columns.empty() &&
        lower(storage.columns[0]) == "time")
      index = 0;
    if (index < 0) {
      if (w < required_count && map)
        throw InputError(location(storage.source) + "missing column '" + name +
                         "': the file has no column of that name and the " +
                         (map == &fallback ? map->source : "coordinate map " + map->source) +
                         " gives none (a map file entry such as " + name +
                         ": {coordinate: LABEL} or {value: NUMBER} supplies it)");
      continue;  // registration_from_table names a missing required column
    }
    std::vector<double> values(storage.rows.size());
    const double factor = is_angle_column(name) && !storage.in_degrees ? kDegreesPerRadian : 1.0;
    for (std::size_t r = 0; r < values.size(); ++r) values[r] = factor * storage.rows[r][index];
    add(name, std::move(values));
  }
  for (std::size_t r = 0; r < storage.rows.size(); ++r) {
    std::vector<std::string> cells;
    cells.reserve(columns.size());
    for (const auto& column : columns) cells.push_back(format_number(column[r]));
    table.cells.push_back(std::move(cells));
  }
  return registration_from_table(table, min_frames);
}

RegistrationTable read_kinematics_table(const std::string& path, std::size_t min_frames,
                                        const CoordinateMap* map, Side side) {
  const std::string ext = lower(std::filesystem::path(path).extension().string());
  if (ext == ".mot" || ext == ".sto")
    return registration_from_storage(read_storage(path), min_frames, map, side);
  if (map)
    throw InputError(location(path) +
                     "a coordinate map applies to an OpenSim .mot/.sto file, not to a CSV table");
  return read_registration(path, min_frames);
}

}  // namespace jointload::kin
