#pragma once
// The output set every model run writes (inverse, kane, mocap): loads.csv (physical columns, then
// the *_bw / *_bwm copies), loads.sto (OpenSim storage, first column the time), summary.yaml
// (each column's unit, frame and sign convention from the model description, and its peak with
// where it occurs) and, when the run has them, the Newton-Euler audit tables audit_bodies.csv and
// audit_loads.csv. Written into a run's staging folder (common/output_folder.hpp).
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "common/yaml_writer.hpp"
#include "model/run_result.hpp"

namespace jointload::report {

struct RunOutputInfo {
  std::string heading;      // summary.yaml's first comment line
  std::string sto_name;     // the .sto header's name line
  std::string time_column;  // first column of the .sto ("t", "time_s")
  bool time_in_degrees = false;
  // Columns the peaks are located by ("flexion_deg", "t"): each peak reports them at its row.
  std::vector<std::string> located_by;
  // Keys written at the top of summary.yaml before the columns and peaks (subject, side ...).
  std::vector<std::pair<std::string, std::string>> header;
  std::vector<std::pair<std::string, double>> numbers;  // e.g. body_weight_N
};

void write_run_outputs(const model::RunResult& result, const RunOutputInfo& info,
                       const std::filesystem::path& folder);
// The same with `loads` = result.table() already made by the caller (a long run's table is
// large: it is built once per run).
void write_run_outputs(const model::RunResult& result, const NumericTableView& loads,
                       const RunOutputInfo& info, const std::filesystem::path& folder);

}  // namespace jointload::report
