#pragma once
// The output set of an inverse run (lowerlimb/inverse_run.hpp): loads.csv, loads.sto, summary.yaml
// and the audit tables, and the input files a subject's results depend on (for report hashes).
#include <filesystem>
#include <string>
#include <vector>

#include "kinematics_input/subject.hpp"
#include "lowerlimb/inverse_run.hpp"

namespace jointload::report {

// The files a subject's results depend on, for report hashes: the subject YAML, its registration
// table or fitted YAML, the model description, its parameters and the subject's parameter file.
std::vector<std::string> subject_input_files(const kin::Subject& subject);

// Writes loads.csv, loads.sto, summary.yaml (every column's unit, frame and sign convention, and
// its peaks) and, when the run has them, audit_bodies.csv and audit_loads.csv into `folder` (a
// run's staging folder, common/output_folder.hpp).
void write_inverse_outputs(const lowerlimb::InverseRun& run, const kin::Subject& subject,
                           const std::filesystem::path& folder);
// The same with `loads` = run.result.table() already made by the caller.
void write_inverse_outputs(const lowerlimb::InverseRun& run, const kin::Subject& subject,
                           const NumericTableView& loads, const std::filesystem::path& folder);

}  // namespace jointload::report
