#pragma once
// Curve-wise comparison of a cohort's groups (`jointload study compare --spm`): statistical
// parametric mapping of the whole metric curve over a common flexion grid instead of one peak per
// subject (stats/spm.hpp, Pataky 2012), checked by a permutation test on the same curves
// (stats/permutation.hpp, Nichols & Holmes 2002).
//
// Grid. Every subject's metric curve (studies/cohort_study.hpp: the frames in the cohort's
// flexion range) is resampled by linear interpolation onto `nodes` equally spaced flexion angles
// from the largest first flexion to the smallest last flexion over the subjects (the range they
// all cover; no extrapolation). A subject whose flexion does not increase frame to frame is an
// InputError naming it.
//
// Test. Two groups: two-sample t (first minus second, pooled variance, df = n1 + n2 - 2), RFT
// inference two-tailed at alpha; three or more: one-way ANOVA F. The permutation test uses the
// same statistic, exhaustive when the relabellings number at most `permutations`, else that many
// random ones from `seed` (the same result for any thread count).
//
// Outputs (write_cohort_spm_outputs, into the study's folder): curves_<metric>.csv (the subject x
// node matrix, stats/curve_export.hpp wide layout), spm.yaml (field, smoothness, thresholds,
// clusters with their flexion ranges and p-values, RFT and permutation side by side) and, with
// plots, spm_<metric> (mean +- SD curves, SPM{t} with threshold and shaded clusters; RFT) and
// spm_<metric>_permutation (the same field at the permutation threshold).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "plot/figures.hpp"
#include "report/report.hpp"
#include "stats/curve_export.hpp"
#include "stats/permutation.hpp"
#include "stats/spm.hpp"
#include "studies/cohort_study.hpp"

namespace jointload::studies {

struct CohortSpmOptions {
  int nodes = 101;
  double alpha = 0.05;
  std::size_t permutations = 10000;
  std::uint64_t seed = 1;
  unsigned threads = 0;  // 0: every core
};

struct CohortSpm {
  CohortSpmOptions options;
  stats::CurveSet curves;  // subjects x nodes, cohort order
  std::vector<std::string> group_names;
  std::vector<stats::Curves> groups;  // the rows of `curves` by group
  stats::SpmResult rft;
  stats::PermutationResult permutation;
};

// Throws InputError when the subjects share no flexion range, for fewer than 2 nodes, and as
// stats/spm.hpp for groups too small or fields without variance.
CohortSpm run_cohort_spm(const CohortResult& result, const CohortSpmOptions& options);

// A cluster's start and end on the flexion grid (deg).
struct ClusterSpan {
  double start_deg = 0.0, end_deg = 0.0;
};
ClusterSpan cluster_span(const std::vector<double>& grid, const stats::Cluster& cluster);

// The files above into `folder`; figures and key numbers are added to `report`.
void write_cohort_spm_outputs(const CohortSpm& spm, const std::string& metric,
                              const std::filesystem::path& folder, bool plots,
                              const plot::FigureOptions& figure, report::RunReport& report);

}  // namespace jointload::studies
