#include "report/inverse_outputs.hpp"

#include <cmath>
#include <filesystem>

#include "common/output.hpp"
#include "lowerlimb/inverse_model.hpp"
#include "report/run_outputs.hpp"

namespace jointload::report {

std::vector<std::string> subject_input_files(const kin::Subject& subject) {
  std::vector<std::string> files = {subject.source_file};
  if (!subject.registration_path.empty()) files.push_back(subject.registration_path);
  if (!subject.fitted_path.empty()) files.push_back(subject.fitted_path);
  files.push_back(lowerlimb::default_model_path());
  files.push_back(lowerlimb::default_parameters_path());
  if (!subject.parameters_path.empty()) files.push_back(subject.parameters_path);
  return files;
}

void write_inverse_outputs(const lowerlimb::InverseRun& run, const kin::Subject& subject,
                           const std::filesystem::path& folder) {
  write_inverse_outputs(run, subject, run.result.table(), folder);
}

void write_inverse_outputs(const lowerlimb::InverseRun& run, const kin::Subject& subject,
                           const NumericTableView& loads, const std::filesystem::path& folder) {
  RunOutputInfo info;
  info.heading =
      "jointload inverse: peak of every loads.csv column (signs: lowerlimb/conventions.hpp)";
  info.sto_name = "jointload inverse " + subject.name;
  info.time_column = "t";
  info.located_by = {"flexion_deg", "t"};
  info.header = {{"subject", subject.name},
                 {"subject_file", std::filesystem::path(subject.source_file).filename().string()},
                 {"side", kin::to_string(subject.side)},
                 {"facing", kin::to_string(subject.facing)}};
  if (!subject.provenance.empty()) info.header.emplace_back("provenance", subject.provenance);
  info.numbers = {{"body_weight_N", run.body_weight_N}};
  write_run_outputs(run.result, loads, info, folder);
}

}  // namespace jointload::report
