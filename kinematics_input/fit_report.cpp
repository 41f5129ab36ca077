#include "kinematics_input/fit_report.hpp"

#include <cstdio>
#include <sstream>

#include "common/error.hpp"
#include "common/output.hpp"
#include "common/yaml_writer.hpp"

namespace jointload::kin {
namespace {

std::string fixed(double value, int decimals) { return format_fixed(value, decimals); }

std::string general(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

}  // namespace

std::string to_string(DegreeRule rule) {
  switch (rule) {
    case DegreeRule::Fixed:
      return "fixed";
    case DegreeRule::TargetR2:
      return "target_r2";
    case DegreeRule::Chepls:
      break;
  }
  return "chepls";
}

void write_fit_fields(YamlWriter& y, const PolynomialFit& fit) {
  y.key("degree").value(fit.degree);
  write_fit_statistics(y, fit);
  if (fit.pinned) y.key("pinned_at_zero").value(true);
  if (!fit.target_reached) y.key("target_r2_reached").value(false);
}

std::string fitted_yaml(const FittedKinematics& kinematics, const FitDescription& description) {
  if (kinematics.fits().size() != kChannelCount)
    throw std::logic_error("fitted_yaml needs kinematics fitted from a table");
  YamlWriter y;
  y.comment(
      "jointload fit output: polynomial fits of a registration table against flexion angle.\n"
      "coefficients: c0 first, abscissa flexion in degrees, value in the column's units.\n"
      "temporal: deep_knee_bend is Outten eq. 2.2.1; polynomial is flexion_deg against "
      "normalised time tau in [0, 1].");
  y.begin_map();
  y.key("format").value("jointload-fitted-kinematics-1");
  y.key("source").value(description.source);
  if (!description.subject.empty()) y.key("subject").value(description.subject);
  const FitOptions& o = description.options;
  y.key("options").begin_flow_map().key("degree_rule").value(to_string(o.rule));
  if (o.rule == DegreeRule::Fixed) y.key("degree").value(o.degree);
  if (o.rule == DegreeRule::TargetR2) y.key("target_r2").value(o.target_r2);
  y.key("robust").value(to_string(o.loss)).key("pin_extension").value(o.pin_extension);
  y.end_map();
  y.key("abscissa").value("flexion_deg");
  y.key("flexion_range_deg")
      .values({kinematics.fitted_min_flexion_deg(), kinematics.fitted_max_flexion_deg()});
  y.key("temporal").begin_map();
  if (kinematics.temporal_kind() == TemporalKind::DeepKneeBend) {
    y.key("kind").value("deep_knee_bend");
    y.key("max_flexion_deg").value(kinematics.max_flexion_deg());
  } else {
    y.key("kind").value("polynomial");
    y.key("abscissa").value("normalised_time");
    y.key("time_span_s").value(kinematics.time_span_s());
    y.key("max_flexion_deg").value(kinematics.max_flexion_deg());
    write_fit_fields(y, *kinematics.temporal_fit());
  }
  y.end_map();
  y.key("channels").begin_map();
  for (const Channel c : kAllChannels) {
    y.key(column_name(c)).begin_map();
    write_fit_fields(y, kinematics.fits()[index(c)]);
    y.end_map();
  }
  for (const auto& [name, fit] : description.extra) {
    y.key(name).begin_map();
    write_fit_fields(y, fit);
    y.end_map();
  }
  y.end_map();
  y.end_map();
  return y.text();
}

void write_fitted_yaml(const std::string& path, const FittedKinematics& kinematics,
                       const FitDescription& description) {
  const std::string text = fitted_yaml(kinematics, description);
  AtomicFile file(path);
  file.stream() << text;
  file.commit();
}

void print_polynomial_fit(std::ostream& out, const std::string& name, const PolynomialFit& fit) {
  out << name << ": degree " << fit.degree << ", sigma " << general(fit.sigma) << ", r^2 "
      << fixed(fit.r2, 5) << ", %R " << fixed(fit.percent_accuracy, 2) << ", " << fit.points
      << " points, " << fit.dof << " dof" << (fit.pinned ? ", c0 pinned" : "")
      << (fit.target_reached ? "" : ", TARGET r^2 NOT REACHED") << '\n';
  if (fit.trials.size() > 1 || fit.trials.front().f_critical > 0.0) {
    out << "    degree table:";
    for (const DegreeTrial& t : fit.trials) {
      out << "  n=" << t.degree << " sigma=" << general(t.sigma);
      if (t.f_critical > 0.0)
        out << " F=" << general(t.f_ratio) << (t.f_ratio > t.f_critical ? ">" : "<=")
            << general(t.f_critical);
    }
    out << '\n';
  }
  for (int j = 0; j <= fit.degree; ++j)
    out << "    c" << j << " = " << general(fit.coefficients[j]) << "  [" << general(fit.ci95[j][0])
        << ", " << general(fit.ci95[j][1]) << "]\n";
}

void print_fit_report(std::ostream& out, const FittedKinematics& kinematics,
                      const FitDescription& description) {
  out << "Fit of " << description.source
      << (description.subject.empty() ? "" : " (subject " + description.subject + ")")
      << " against flexion (deg); degree rule " << to_string(description.options.rule)
      << ", robust loss " << to_string(description.options.loss)
      << (description.options.pin_extension ? ", pinned at full extension" : "") << '\n';
  out << "Coefficients c0 first in the column's units; [95 % interval]; %R = 100 r^2.\n";
  for (const Channel c : kAllChannels)
    print_polynomial_fit(out, column_name(c), kinematics.fits()[index(c)]);
  for (const auto& [name, fit] : description.extra) print_polynomial_fit(out, name, fit);
  if (kinematics.temporal_fit() != nullptr)
    print_polynomial_fit(out, "flexion_deg(tau), tau = normalised time_s",
                         *kinematics.temporal_fit());
  else
    out << "Temporal function: deep knee bend, eq. 2.2.1, beta_max "
        << general(kinematics.max_flexion_deg()) << " deg\n";
}

}  // namespace jointload::kin
