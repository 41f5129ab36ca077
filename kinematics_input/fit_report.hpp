#pragma once
// Fitted-kinematics YAML (the `jointload fit` output, read back by
// FittedKinematics::from_fitted_yaml) and the readable fit report.
//
//   format: jointload-fitted-kinematics-1
//   source: reg.csv            # registration table fitted
//   subject: sample_normal     # when a subject was given
//   options: {degree_rule: chepls, robust: none, pin_extension: false}
//   abscissa: flexion_deg      # coefficients: c0 first, x = flexion in degrees, column units
//   flexion_range_deg: [0, 120]
//   temporal: {kind: deep_knee_bend, max_flexion_deg: 120}
//     # or {kind: polynomial, abscissa: normalised_time, time_span_s: 1.8, degree, coefficients}
//   channels:
//     femur_pos_x_mm:
//       degree: 2
//       coefficients: [c0, c1, c2]
//       standard_errors: [..]
//       ci95: [[low, high], ..]   # 95 % interval per coefficient
//       sigma: 0.41               # residual standard deviation, column units
//       r2: 0.998
//       percent_accuracy: 99.8    # %R = 100 r^2
//       points: 9             # points fitted (a pinned extension frame is left out)
//       dof: 6
//
// Written with common/yaml_writer.hpp (yaml-cpp's Emitter): numbers in the shortest form that
// reads back to the same double, text quoted, so any YAML reader parses it.
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "common/yaml_writer.hpp"
#include "kinematics_input/fitted_kinematics.hpp"
#include "kinematics_input/polynomial_fit.hpp"

namespace jointload::kin {

// The statistics a least-squares fit shares, in the order both fit files write them:
// coefficients, standard_errors, ci95, sigma, r2, percent_accuracy, points, dof. `Fit` is a
// PolynomialFit or a SurfaceFit (kinematics_input/surface_fit.hpp).
template <typename Fit>
void write_fit_statistics(YamlWriter& y, const Fit& fit) {
  y.key("coefficients").values(fit.coefficients);
  y.key("standard_errors").values(fit.standard_errors);
  y.key("ci95").begin_flow_list();
  for (const auto& interval : fit.ci95) y.values({interval[0], interval[1]});
  y.end_list();
  y.key("sigma").value(fit.sigma);
  y.key("r2").value(fit.r2);
  y.key("percent_accuracy").value(fit.percent_accuracy);
  y.key("points").value(fit.points);
  y.key("dof").value(fit.dof);
}

struct FitDescription {
  std::string source;   // registration table
  std::string subject;  // subject name, may be empty
  FitOptions options;
  // Extra fitted columns (the optional contact ML positions), written under `channels` too.
  std::vector<std::pair<std::string, PolynomialFit>> extra;
};

// Needs a FittedKinematics built from a table (with fit reports). Written atomically.
void write_fitted_yaml(const std::string& path, const FittedKinematics& kinematics,
                       const FitDescription& description);
std::string fitted_yaml(const FittedKinematics& kinematics, const FitDescription& description);

// One fit's keys (degree, coefficients, standard_errors, ci95, sigma, r2, ...) into the open map.
void write_fit_fields(YamlWriter& yaml, const PolynomialFit& fit);

// Readable report: one block per channel with degree, sigma, r^2, %R, the CHEPLS degree table and
// the coefficients with their 95 % intervals.
void print_fit_report(std::ostream& out, const FittedKinematics& kinematics,
                      const FitDescription& description);
void print_polynomial_fit(std::ostream& out, const std::string& name, const PolynomialFit& fit);

std::string to_string(DegreeRule rule);

}  // namespace jointload::kin
