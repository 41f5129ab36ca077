#include "kinematics_input/coordinate_map.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "common/error.hpp"
#include "common/spelling.hpp"
#include "common/table.hpp"
#include "common/yaml_reader.hpp"
#include "kinematics_input/registration_table.hpp"

namespace jointload::kin {
namespace {

std::vector<std::string> registration_columns() {
  std::vector<std::string> out;
  for (const char* name : required_registration_columns()) out.emplace_back(name);
  for (const char* name : optional_registration_columns()) out.emplace_back(name);
  return out;
}

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// "unknown KIND 'word' (did you mean 'near'?)"
std::string unknown(const std::string& kind, const std::string& word,
                    const std::vector<std::string>& valid) {
  const std::string near = closest_name(word, valid);
  return "unknown " + kind + " '" + word + "'" +
         (near.empty() ? "" : " (did you mean '" + near + "'?)");
}

long line_of(const YAML::Node& node) { return node.Mark().line + 1; }

double finite_number(const YAML::Node& node, const std::string& source, const std::string& field) {
  double value = 0.0;
  if (!node.IsScalar() || !parse_double(node.Scalar(), value))
    throw InputError(location(source, line_of(node), field) + "expected a finite number");
  return value;
}

SourceUnit parse_unit(const YAML::Node& node, const std::string& column, const std::string& source,
                      const std::string& field) {
  const std::string text = node.IsScalar() ? node.Scalar() : "";
  const bool angle = ends_with(column, "_deg");
  const bool length = ends_with(column, "_mm");
  if (angle && text == "deg") return SourceUnit::Degrees;
  if (angle && text == "rad") return SourceUnit::Radians;
  if (length && text == "m") return SourceUnit::Metres;
  if (length && text == "mm") return SourceUnit::Millimetres;
  if (column == "time_s" && text == "s") return SourceUnit::Seconds;
  const char* allowed = angle ? "deg or rad" : length ? "m or mm" : "s";
  throw InputError(location(source, line_of(node), field) + "unit '" + text + "' for column '" +
                   column + "': expected " + allowed);
}

CoordinateSource parse_entry(const std::string& column, const YAML::Node& node,
                             const std::string& source) {
  static const std::vector<std::string> kEntryKeys = {"coordinate", "unit", "scale", "offset",
                                                      "value"};
  if (!node.IsMap())
    throw InputError(location(source, line_of(node), column) +
                     "expected {coordinate: LABEL, unit, scale, offset} or {value: NUMBER}");
  CoordinateSource entry;
  entry.line = line_of(node);
  entry.unit = ends_with(column, "_deg")  ? SourceUnit::FileAngle
               : ends_with(column, "_mm") ? SourceUnit::Metres
                                          : SourceUnit::Seconds;
  std::set<std::string> seen;
  for (const auto& item : node) {
    const std::string key = item.first.as<std::string>();
    const std::string field = column + "." + key;
    if (!seen.insert(key).second)
      throw InputError(location(source, line_of(item.first), field) + "key given twice");
    if (key == "coordinate") {
      if (!item.second.IsScalar() || item.second.Scalar().empty())
        throw InputError(location(source, line_of(item.second), field) + "expected a column label");
      entry.coordinate = item.second.Scalar();
    } else if (key == "unit") {
      entry.unit = parse_unit(item.second, column, source, field);
    } else if (key == "scale") {
      entry.scale = finite_number(item.second, source, field);
      if (entry.scale == 0.0)
        throw InputError(location(source, line_of(item.second), field) + "scale 0 loses the data");
    } else if (key == "offset") {
      entry.offset = finite_number(item.second, source, field);
    } else if (key == "value") {
      entry.value = finite_number(item.second, source, field);
    } else {
      throw InputError(location(source, line_of(item.first), column) +
                       unknown("key", key, kEntryKeys));
    }
  }
  if (entry.coordinate.empty() == !entry.value.has_value())
    throw InputError(location(source, entry.line, column) +
                     "give exactly one of 'coordinate' and 'value'");
  return entry;
}

}  // namespace

CoordinateMap parse_coordinate_map(const std::string& yaml_text, const std::string& source) {
  const YAML::Node root = YamlDocument::parse(yaml_text, source).root().raw();
  if (!root.IsMap())
    throw InputError(location(source) +
                     "expected a map of registration columns, e.g. flexion_deg: {coordinate: "
                     "knee_angle_r}");
  const std::vector<std::string> valid = registration_columns();
  CoordinateMap map;
  map.source = source;
  for (const auto& item : root) {
    const std::string column = item.first.as<std::string>();
    const long line = line_of(item.first);
    if (std::find(valid.begin(), valid.end(), column) == valid.end())
      throw InputError(location(source, line) + unknown("registration column", column, valid));
    // A column given twice is a duplicate key, refused when the document is parsed.
    map.columns[column] = parse_entry(column, item.second, source);
  }
  return map;
}

CoordinateMap read_coordinate_map(const std::string& path) {
  return parse_coordinate_map(read_text_file(path), path);
}

CoordinateMap default_coordinate_map(Side side) {
  CoordinateMap map;
  const std::string coordinate = side == Side::Left ? "knee_angle_l" : "knee_angle_r";
  map.source = "built-in coordinate map (flexion_deg = " + coordinate + ", flexion positive)";
  CoordinateSource flexion;
  flexion.coordinate = coordinate;
  map.columns["flexion_deg"] = flexion;
  return map;
}

}  // namespace jointload::kin
