#pragma once
// Monte Carlo sensitivity of Engin's 2-D forward knee model (`jointload study
// forward-sensitivity`): what the report's p. 133 asks for, "the influence of the variations of
// initial strain of the ligaments and their attachment sites ... on the response of the model".
//
// Inputs. A distributions YAML (stats/input_distributions.hpp; default
// data/sensitivity/engin1982_forward_inputs.yaml). A NAME is a field path of the forward case
// (lowerlimb/forward_case.hpp; its YAML keys joined by '.', a trailing index for a coordinate of a
// point) and UNITS say how a sample value x acts on it:
//   model.ligaments.L.tibia.0|1, model.ligaments.L.femur.0|1   (L = MC, LC, AC, PC)
//                                  mm: x / 1000 m added to the insertion (x', y') or origin (x, y)
//   model.ligaments.L.initial_strain
//                                  percent: x percentage points of strain at the start pose
//                                  (lowerlimb/forward_knee_static.hpp: the run starts from the
//                                  static equilibrium of the pre-strained ligaments)
//   model.ligaments.L.stiffness_N_per_m2, model.tibia_mass_kg, model.tibia_inertia_kgm2,
//   load.amplitude_N, load.duration_s
//                                  percent: the value times (1 + x / 100)
//   initial_contact.femur_x_m, initial_contact.tibia_x_m
//                                  mm: x / 1000 m added
// Runs. Sample i takes row i of stats::sample_inputs(seed), so results are the same for any thread
// count (common/parallel.hpp). Every sample runs the case with its stop rule, without the
// case's hyperextension stop (stop.hyperextension_limit_deg, which would censor the turning time
// of the samples that extend furthest).
//
// Results: per sample the scalar outputs (turning time, maximum extension, peak contact force and
// peak ligament tensions; forward_run.hpp's summary), their distributions and standardised
// regression rankings on the inputs; the flexion angle and contact force against time on a grid
// of `nodes` times from 0 to the earliest end of any sample (so every sample covers the grid), as
// 5/25/50/75/95 percentile bands. A sample whose run stops early (solver failure, a contact that
// would pull) stops the study with its message, prefixed by the sample number.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "plot/figures.hpp"
#include "stats/input_distributions.hpp"
#include "stats/sensitivity.hpp"

namespace jointload::studies {

struct ForwardSensitivityOptions {
  std::size_t samples = 1000;
  std::uint64_t seed = 1;
  unsigned threads = 0;       // 0: every core
  int nodes = 101;            // time grid of the bands
  std::string distributions;  // empty: default_forward_distributions_path()
};

// data_dir()/sensitivity/engin1982_forward_inputs.yaml
std::string default_forward_distributions_path();

struct ForwardSensitivityResult {
  std::string case_file;
  std::string distributions_file;
  std::vector<stats::InputDistribution> inputs;
  Eigen::MatrixXd samples;                // samples x inputs, in the inputs' units
  std::vector<std::string> output_names;  // turning_time_s, min_flexion_deg, peak_contact_N, ...
  Eigen::MatrixXd outputs;                // samples x outputs
  std::vector<double> nominal_outputs;    // the case itself, unperturbed
  std::vector<stats::ScalarDistribution> distributions;
  std::vector<stats::RegressionRanking> rankings;  // per output, on the inputs
  std::vector<double> time_s;                      // the bands' grid
  std::vector<std::string> curve_names;            // flexion_deg, contact_N
  std::vector<Eigen::MatrixXd> curves;             // per curve: samples x nodes
  std::vector<stats::PercentileBands> bands;
  double seconds = 0.0;
  unsigned threads = 1;
};

// Throws InputError naming the distributions file and the input for a name that is not a field
// above, or units that do not fit it.
ForwardSensitivityResult run_forward_sensitivity_study(const std::string& case_yaml,
                                                       const ForwardSensitivityOptions& options);

// samples.csv (inputs and outputs per sample), bands.csv (the grid's percentiles of both curves),
// peaks.yaml (distributions and rankings), with plots the figures forward_sensitivity_bands,
// tornado_turning_time_s and tornado_peak_contact_N, and report.md, into `folder`.
void write_forward_sensitivity_outputs(const ForwardSensitivityResult& result,
                                       const std::filesystem::path& folder, bool plots,
                                       const plot::FigureOptions& figure = {});

}  // namespace jointload::studies
