#pragma once
// One subject in full (Outten 2005 3.1: the sample normal knee to 120 deg): every unknown and
// derived load of the inverse model, the thesis's Figures 3.4-3.12 versus flexion AND versus time
// (3.1: flexion plots read better but look asymptotic where flexion is nearly stationary at
// t -> 1), the extensor ratios of Figs 4.1-4.2, loads.csv / loads.sto / summary.yaml
// (lowerlimb::write_inverse_outputs) and report.md with the key numbers beside the thesis's.
//
// Figure files (stem.png, stem.svg, stem.csv; each figure: left panel versus flexion, right panel
// versus time), signs as lowerlimb/conventions.hpp section 4 and the thesis's captions:
//   fig3_4_tf_forces        F_TF-1 (+ posterior on the femur), F_TF-2 (axial, + compression),
//                           F_TF-3 (+ medial on the femur)                        (BW)
//   fig3_5_knee_torques     T_TF-1 (+ valgus-inducing), T_TF-2 (+ internal tibial rotation) (BW m)
//   fig3_6_patellar_forces  F_Q, F_PL, F_PFn, F_PFml (+ medial on the femur)      (BW)
//   fig3_7_hip_forces       F_H-1 (+ posterior), F_H-2 (+ downward), F_H-3 (+ medial), on the femur
//   fig3_8_hip_torques      T_H-1 (+ abducting), T_H-2 (+ internal), T_H-3 (+ extending)  (BW m)
//   fig3_9_cruciate_strains, fig3_10_cruciate_forces (BW)     only bundles the subject has
//   fig3_11_collateral_strains, fig3_12_collateral_forces (BW; N without a body weight)
//   fig4_extensor_ratios    F_PL/F_Q and F_PFn/F_Q versus flexion (Gill & O'Connor 1996)
#include <filesystem>
#include <string>
#include <vector>

#include "common/output.hpp"
#include "common/output_folder.hpp"
#include "kinematics_input/subject.hpp"
#include "lowerlimb/inverse_run.hpp"
#include "plot/figures.hpp"
#include "report/inverse_figures.hpp"
#include "report/inverse_outputs.hpp"
#include "report/report.hpp"

namespace jointload::studies {

struct SampleStudy {
  kin::Subject subject;
  lowerlimb::InverseRun run;
  double seconds = 0.0;  // the inverse run's wall clock
};

// Loads the subject (lowerlimb::load_subject; `parameters_override` as there) and runs it.
SampleStudy run_sample_study(const std::string& subject_yaml, int frames,
                             const std::string& parameters_override = "");

struct SampleOutputOptions {
  bool plots = true;
  plot::FigureOptions figure;
  bool thesis_reference = false;  // the bundled sample normal subject: Outten 3.1's numbers
  std::string command = "jointload study sample";  // names the run in report.md's title
  std::vector<std::string> warnings;  // report/plausibility.hpp lines, listed in report.md
};

// loads.csv, loads.sto, summary.yaml, the figures (with plots) and report.md into `folder`, staged
// and put in place whole (common/output_folder.hpp); an input inside the folder is refused.
void write_sample_outputs(const SampleStudy& study, const std::filesystem::path& folder,
                          const SampleOutputOptions& options);
// The same into a folder the caller staged before the run (and commits: `out.commit()`).
void write_sample_outputs(const SampleStudy& study, OutputFolder& out,
                          const SampleOutputOptions& options);
// The same with `loads` = study.run.result.table() already made by the caller (built once).
void write_sample_outputs(const SampleStudy& study, const NumericTableView& loads,
                          OutputFolder& out, const SampleOutputOptions& options);

}  // namespace jointload::studies
