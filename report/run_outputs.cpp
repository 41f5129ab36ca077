#include "report/run_outputs.hpp"

#include <algorithm>

#include "common/output.hpp"
#include "common/peaks.hpp"

namespace jointload::report {
namespace {

void write_audit_csv(const std::filesystem::path& path, const NumericTable& table,
                     const std::vector<std::string>& body_names,
                     const std::vector<std::string>& load_names) {
  AtomicFile file(path);
  std::ostream& out = file.stream();
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    const std::string& name = table.columns[c];
    out << (c ? "," : "") << (name == "body_id" ? "body" : name == "load_id" ? "load" : name);
  }
  out << '\n';
  for (const auto& row : table.rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      const std::string& name = table.columns[c];
      out << (c ? "," : "");
      if (name == "body_id")
        out << body_names.at(static_cast<std::size_t>(row[c]));
      else if (name == "load_id")
        out << load_names.at(static_cast<std::size_t>(row[c]));
      else
        out << format_number(row[c]);
    }
    out << '\n';
  }
  file.commit();
}

}  // namespace

void write_run_outputs(const model::RunResult& result, const RunOutputInfo& info,
                       const std::filesystem::path& folder) {
  write_run_outputs(result, result.table(), info, folder);
}

void write_run_outputs(const model::RunResult& result, const NumericTableView& loads,
                       const RunOutputInfo& info, const std::filesystem::path& folder) {
  // No result file holds a non-finite number: an overflow is an error naming frame and quantity.
  require_finite(loads, "loads");
  if (!result.audit_bodies.columns.empty()) {
    require_finite(result.audit_bodies, "audit_bodies");
    require_finite(result.audit_loads, "audit_loads");
  }
  require_finite(result.max_condition_estimate, "largest condition estimate");
  std::vector<std::vector<double>> located;
  for (const std::string& name : info.located_by) located.push_back(loads.column(name));
  YamlWriter y;
  y.comment(info.heading);
  y.begin_map();
  for (const auto& [key, text] : info.header) y.key(key).value(text);
  y.key("model").value(result.model_name);
  for (const auto& [key, number] : info.numbers) y.key(key).value(number);
  y.key("frames").value(result.frames);
  y.key("max_condition_estimate").value(result.max_condition_estimate);
  y.key("warnings").value(result.warnings.size());
  if (result.has_column("tf_lift_off")) {
    // Compartment lift-off (lowerlimb/compartment_split.hpp): frames where a contact would pull.
    const std::vector<double> code = result.column("tf_lift_off");
    std::size_t medial = 0, lateral = 0;
    for (const double c : code) {
      medial += (static_cast<int>(c) & 1) != 0;
      lateral += (static_cast<int>(c) & 2) != 0;
    }
    y.key("lift_off_frames_medial").value(medial);
    y.key("lift_off_frames_lateral").value(lateral);
  }
  y.key("columns").begin_map();
  for (const model::OutputColumn& c : result.schema.columns) {
    y.key(c.name).begin_flow_map().key("unit").value(c.unit);
    if (!c.frame.empty()) y.key("frame").value(c.frame);
    if (!c.meaning.empty()) y.key("meaning").value(c.meaning);
    if (!c.normalised_name().empty() && result.body_weight_N > 0.0)
      y.key("normalised").value(c.normalised_name());
    y.end_map();
  }
  y.end_map();
  y.key("peaks").begin_map();
  const std::vector<ColumnExtremes> extremes = all_column_extremes(loads);
  for (std::size_t c = 0; c < loads.columns().size(); ++c) {
    const std::string& name = loads.columns()[c];
    if (std::find(info.located_by.begin(), info.located_by.end(), name) != info.located_by.end())
      continue;
    const ColumnExtremes& e = extremes[c];
    y.key(name).begin_flow_map().key("peak").value(e.peak());
    for (std::size_t l = 0; l < located.size(); ++l)
      y.key(info.located_by[l] == "t" ? "t_at_peak" : info.located_by[l] + "_at_peak")
          .value(located[l][e.peak_row()]);
    y.key("max").value(e.max);
    for (std::size_t l = 0; l < located.size(); ++l)
      y.key(info.located_by[l] == "t" ? "t_at_max" : info.located_by[l] + "_at_max")
          .value(located[l][e.max_row]);
    y.key("min").value(e.min);
    for (std::size_t l = 0; l < located.size(); ++l)
      y.key(info.located_by[l] == "t" ? "t_at_min" : info.located_by[l] + "_at_min")
          .value(located[l][e.min_row]);
    y.end_map();
  }
  y.end_map();
  y.end_map();
  write_csv_and_sto(folder / "loads.csv", folder / "loads.sto", loads, info.sto_name,
                    info.time_column, info.time_in_degrees);
  {
    AtomicFile file(folder / "summary.yaml");
    file.stream() << y.text();
    file.commit();
  }
  if (!result.audit_bodies.columns.empty()) {
    write_audit_csv(folder / "audit_bodies.csv", result.audit_bodies, result.audit_body_names, {});
    write_audit_csv(folder / "audit_loads.csv", result.audit_loads, result.audit_body_names,
                    result.audit_load_names);
  }
}

}  // namespace jointload::report
