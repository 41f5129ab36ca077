#pragma once
// Monte Carlo sensitivity of the inverse model (`jointload study sensitivity`): how much the loads
// depend on the population-based inputs (ligament attachments, stiffnesses and reference strains,
// contact positions, patellar angles, segment parameters; Engin's report asks for exactly this).
//
// Inputs. A distributions YAML (stats/input_distributions.hpp; default
// data/sensitivity/outten2005_inputs.yaml). Each input's NAME says what it perturbs and its UNITS
// how (a sample value x):
//   - a registration channel column (patellar_ligament_angle_deg, patella_tilt_deg,
//     contact_medial_ap_mm, contact_lateral_ap_mm, femur_pos_x_mm ...): x is added to the fitted
//     channel at every flexion (units: the column's, deg or mm);
//   - a parameter path of data/parameters/outten2005.yaml (dots between keys, a trailing index for
//     a list component: ligaments.ACL_anteromedial.femoral_m.0, thigh.mass_kg,
//     intercondylar_distance_m):
//       units mm       x / 1000 added to a metre parameter (attachments, contact distances);
//       units percent  on an extension_ratio: x percentage points of reference strain added
//                      (L0 = L_extension / ratio, so the strain at extension is ratio - 1);
//                      on anything else: the parameter times (1 + x / 100);
//       units deg      x added to a degree parameter;
//       other units    x added, the units must be those of the parameter's suffix (N, kg, m).
// Each sample's changes are layered over the subject's parameters (model::CompileOptions::
// generated_parameters) and the model is compiled and run for that sample alone.
//
// Runs. Sample i takes its inputs from stats::sample_inputs(seed) row i, so every result is the
// same for any thread count (common/parallel.hpp); the runs use every core.
//
// Results: per load curve (tf_axial_bw, tf_medial_bw, tf_lateral_bw, quadriceps_bw,
// patellar_ligament_bw, pf_normal_bw, hip_resultant_bw) the 5/25/50/75/95 percentile bands against
// flexion; per curve the distribution of its peak (maximum over the run); and the standardised
// regression coefficients of each peak on the inputs (stats/sensitivity.hpp), ranked.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "kinematics_input/subject.hpp"
#include "plot/figures.hpp"
#include "stats/input_distributions.hpp"
#include "stats/sensitivity.hpp"

namespace jointload::studies {

struct SensitivityOptions {
  std::size_t samples = 1000;
  std::uint64_t seed = 1;
  unsigned threads = 0;       // 0: every core
  int frames = 51;            // inverse-model time samples per run
  std::string distributions;  // empty: default_distributions_path()
  std::string parameters_override;
  std::ostream* progress = nullptr;
};

// data_dir()/sensitivity/outten2005_inputs.yaml
std::string default_distributions_path();

struct SensitivityResult {
  kin::Subject subject;
  std::string distributions_file;
  std::vector<stats::InputDistribution> inputs;
  Eigen::MatrixXd samples;          // samples x inputs, in the inputs' units
  std::vector<double> flexion_deg;  // the run's frames (the same for every sample)
  std::vector<std::string> curve_names;
  std::vector<Eigen::MatrixXd> curves;  // per curve: samples x frames
  Eigen::MatrixXd peaks;                // samples x curves
  std::vector<stats::PercentileBands> bands;
  std::vector<stats::ScalarDistribution> peak_distributions;
  std::vector<stats::RegressionRanking> rankings;  // per curve: its peak on the inputs
  double seconds = 0.0;
  unsigned threads = 1;
};

// Throws InputError naming the distributions file and the input for a name that is neither a
// channel nor a parameter, or units that do not fit it; a failing sample stops the study with its
// error, prefixed by the sample number.
SensitivityResult run_sensitivity_study(const std::string& subject_yaml,
                                        const SensitivityOptions& options);

// samples.csv (inputs and peaks per sample), bands_<curve>.csv via the band figures, peaks.yaml
// (distributions and rankings), with plots the figures sensitivity_bands and
// tornado_<curve> for tf_axial_bw and quadriceps_bw, and report.md, into `folder`.
void write_sensitivity_outputs(const SensitivityResult& result, const std::filesystem::path& folder,
                               bool plots, const plot::FigureOptions& figure = {});

}  // namespace jointload::studies
