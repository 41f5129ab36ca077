#pragma once
// Group comparison of inverse-model results (Outten 2005 2.2.1 / 3.2: 7 normal vs 7 TKA knees,
// maximum axial tibiofemoral force over 0-90 deg of a deep knee bend; Fig 3.13).
//
// Cohort YAML (data/cohorts/outten2005.yaml is the bundled one):
//   name: outten2005
//   description: "..."                 # optional free text
//   metric: tf_axial_bw                # optional; any column of the inverse loads table
//                                      # (lowerlimb/inverse_run.hpp); default tf_axial_bw
//   flexion_range_deg: [0, 90]         # optional; default: every frame of the run
//   groups:                            # two or more groups, in the order to report them
//     normal: [../subjects/cohort_normal_01.yaml, ...]   # subject YAMLs, relative to this file
//     tka: [...]
// A subject's group is the cohort group that lists it (its own `group:` field is not used).
//
// Metric per subject: the MAXIMUM (signed, not absolute) of the metric column over the frames
// whose flexion lies in flexion_range_deg (inclusive, 1e-9 deg slack), with the flexion and t at
// which it occurs. The group statistics and every test are studies/group_comparison.hpp's, in
// group order (two groups: first minus second).
//
// Runs are independent and parallel (studies/parallel.hpp); each subject's result depends only on
// its own files, so the results are identical for every thread count.
#include <filesystem>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include "common/output.hpp"
#include "plot/figures.hpp"
#include "stats/group_comparison.hpp"

namespace jointload::studies {

struct CohortGroup {
  std::string name;
  std::vector<std::string> subject_files;  // resolved paths
};

struct Cohort {
  std::string name;
  std::string description;
  std::string source_file;
  std::string metric = "tf_axial_bw";
  double flexion_min_deg = -std::numeric_limits<double>::infinity();
  double flexion_max_deg = std::numeric_limits<double>::infinity();
  std::vector<CohortGroup> groups;
};

// Throws InputError naming the file, line and field for a missing or malformed field, fewer than
// two groups, an empty or repeated group, or a subject file listed twice. Subject files are only
// checked for existence here (they are read when the study runs).
Cohort read_cohort(const std::string& path);
// data_dir()/cohorts/outten2005.yaml
std::string default_cohort_path();

struct MetricPeak {
  double value = 0.0;
  double flexion_deg = 0.0;
  double t = 0.0;
};

// Maximum of `metric` over the rows with flexion_deg in [min, max]. Throws InputError naming the
// metric (and listing the table's columns) when there is no such column, and when no row lies in
// the range.
MetricPeak max_over_flexion_range(const NumericTable& loads, const std::string& metric,
                                  double flexion_min_deg, double flexion_max_deg);

struct CohortOptions {
  std::string metric;                // empty: the cohort's
  unsigned threads = 0;              // 0: every core
  int frames = 101;                  // inverse-model time samples per subject
  std::ostream* progress = nullptr;  // one line per finished subject; nullptr: silent
};

struct CohortSubjectResult {
  std::string name;                      // the subject YAML's `name`
  std::string group;                     // the cohort group
  std::string file;                      // subject YAML
  std::vector<std::string> input_files;  // subject YAML, registration / fitted file, parameters
  MetricPeak peak;
  std::vector<double> flexion_deg, t, metric_values;  // the metric curve over the range
  std::vector<std::string> warnings;                  // from the inverse run
};

struct CohortResult {
  Cohort cohort;
  std::string metric;
  std::vector<CohortSubjectResult> subjects;  // cohort order: group by group, as listed
  stats::GroupComparison comparison;
  double seconds = 0.0;  // wall clock of the runs
  unsigned threads = 1;  // workers used
};

// Runs the inverse model for every subject. A subject that fails stops the study with its error,
// prefixed by the subject file (the lowest-listed failing subject when several fail).
CohortResult run_cohort_study(const Cohort& cohort, const CohortOptions& options);

// The metric values as groups, in cohort order.
stats::NamedGroups metric_groups(const CohortResult& result);

struct CohortSpm;  // studies/cohort_spm.hpp

struct CohortOutputOptions {
  bool plots = true;
  const CohortSpm* spm = nullptr;  // with --spm: its outputs join the study's (cohort_spm.hpp)
  plot::FigureOptions figure;
  bool thesis_reference = false;  // the bundled cohort: print Outten's numbers beside ours
};

// Writes the set into `folder` (staged and put in place whole, common/output_folder.hpp; an input
// inside the folder is refused): subjects.csv (subject, group, metric, value, flexion_at_max_deg,
// t_at_max, file), stats.yaml (studies/group_comparison.hpp keys, shortest exact numbers; the same
// as `jointload stats subjects.csv --digits 0` apart from the heading), and with plots the box plot
// cohort_box (Fig 3.13; its caption gives the Welch p for two groups, else Kruskal-Wallis and
// ANOVA p) and cohort_curves (the metric versus flexion of every subject, named in the legend,
// one panel per group on one shared y axis), then report.md.
void write_cohort_outputs(const CohortResult& result, const std::filesystem::path& folder,
                          const CohortOutputOptions& options);

// Axis label for a loads column: "tf_axial_bw" -> "Axial tibiofemoral force (BW)" for the
// columns the studies use, else "<column> (<unit from its suffix>)".
std::string metric_label(const std::string& column);
// Unit from a column's suffix: _bw "BW", _bwm "BW m", _N "N", _Nm "N m", _deg, _mm, _strain "-";
// "" for none.
std::string metric_unit(const std::string& column);

}  // namespace jointload::studies
