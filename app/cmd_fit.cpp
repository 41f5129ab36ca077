// `jointload fit`: polynomial fits of a registration table against flexion angle (issue 4).
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "app/command.hpp"
#include "common/error.hpp"
#include "common/output.hpp"
#include "kinematics_input/coordinate_map.hpp"
#include "kinematics_input/fit_report.hpp"
#include "kinematics_input/fitted_kinematics.hpp"
#include "kinematics_input/opensim_storage.hpp"
#include "kinematics_input/registration_table.hpp"
#include "kinematics_input/subject.hpp"

namespace jointload::app {
namespace {

struct FitArguments {
  std::string registration;
  std::string subject;
  std::string output;
  int degree = -1;
  double target_r2 = -1.0;
  int max_degree = kin::kMaxPolynomialDegree;
  std::string robust = "none";
  bool pin_extension = false;
  std::string coordinate_map;
  bool quiet = false;
};

// Every number the fitted YAML would hold must be finite; names the channel and the number.
void require_finite_fit(const kin::PolynomialFit& fit, const std::string& what,
                        double flexion_span_deg) {
  const std::string where =
      what + " (flexion_deg spans " + format_number(flexion_span_deg) + " deg)";
  for (std::size_t j = 0; j < fit.coefficients.size(); ++j) {
    const std::string c = "c" + std::to_string(j);
    require_finite(fit.coefficients[j], where + ": coefficient " + c);
    require_finite(fit.standard_errors[j], where + ": standard error of " + c);
    require_finite(fit.ci95[j][0], where + ": 95 % interval of " + c);
    require_finite(fit.ci95[j][1], where + ": 95 % interval of " + c);
  }
  require_finite(fit.sigma, where + ": sigma");
  require_finite(fit.r2, where + ": r^2");
}

void run_fit(const FitArguments& a) {
  for (const std::string& input : {a.registration, a.subject, a.coordinate_map})
    refuse_output_over_input(a.output, input);
  kin::FitOptions options;
  if (a.degree >= 0) {
    options.rule = kin::DegreeRule::Fixed;
    options.degree = a.degree;
  } else if (a.target_r2 >= 0.0) {
    if (!(a.target_r2 > 0.0 && a.target_r2 <= 1.0))
      throw InputError(location("", 0, "--target-r2") + "must be in (0, 1]");
    options.rule = kin::DegreeRule::TargetR2;
    options.target_r2 = a.target_r2;
  }
  if (a.max_degree < 1 || a.max_degree > kin::kMaxPolynomialDegree)
    throw InputError(location("", 0, "--max-degree") + "must be in 1..10");
  options.max_degree = a.max_degree;
  options.loss = kin::parse_robust_loss(a.robust);
  options.pin_extension = a.pin_extension;

  double max_flexion_deg = 0.0;
  kin::Side side = kin::Side::Right;
  kin::FitDescription description;
  description.source = a.registration;
  description.options = options;
  if (!a.subject.empty()) {
    const kin::Subject subject = kin::read_subject(a.subject);
    max_flexion_deg = subject.max_flexion_deg;
    description.subject = subject.name;
    side = subject.side;
  }
  std::optional<kin::CoordinateMap> map;
  if (!a.coordinate_map.empty()) map = kin::read_coordinate_map(a.coordinate_map);
  const kin::RegistrationTable table =
      kin::read_kinematics_table(a.registration, 3, map ? &*map : nullptr, side);
  // Compute everything first; the output file is written only when every fit succeeded.
  const kin::FittedKinematics kinematics =
      kin::FittedKinematics::from_registration(table, max_flexion_deg, options);
  const std::pair<const char*, const std::optional<std::vector<double>>*> extra_columns[] = {
      {"contact_medial_ml_mm", &table.contact_medial_ml_mm},
      {"contact_lateral_ml_mm", &table.contact_lateral_ml_mm}};
  for (const auto& [name, values] : extra_columns)
    if (values->has_value())
      description.extra.emplace_back(name,
                                     kin::fit_polynomial(table.flexion_deg, **values, options,
                                                         table.source + ": column '" + name + "'"));
  const double span = table.flexion_deg.back() - table.flexion_deg.front();
  for (const kin::Channel c : kin::kAllChannels)
    require_finite_fit(kinematics.fits()[kin::index(c)],
                       table.source + ": fit of '" + kin::column_name(c) + "'", span);
  if (kinematics.temporal_fit())
    require_finite_fit(*kinematics.temporal_fit(), table.source + ": temporal fit of flexion_deg",
                       span);
  for (const auto& [name, fit] : description.extra)
    require_finite_fit(fit, table.source + ": fit of '" + name + "'", span);
  const std::string parent = std::filesystem::path(a.output).parent_path().string();
  if (!parent.empty()) ensure_directory(parent);
  kin::write_fitted_yaml(a.output, kinematics, description);
  if (a.quiet) return;
  kin::print_fit_report(std::cout, kinematics, description);
  std::cout << "Wrote " << a.output << '\n';
}

void setup(CLI::App& command) {
  auto args = std::make_shared<FitArguments>();
  command
      .add_option("registration", args->registration,
                  "registration table: CSV with the registration columns, or an OpenSim .mot/.sto "
                  "file (the same column labels, or an IK result through --coordinate-map)")
      ->required();
  command.add_option("--subject", args->subject,
                     "subject YAML: its max_flexion_deg is beta_max of the temporal function");
  command.add_option("-o,--output", args->output, "fitted-kinematics YAML to write")->required();
  auto* degree = command.add_option("--degree", args->degree, "fixed polynomial degree (0-10)");
  auto* target = command.add_option("--target-r2", args->target_r2,
                                    "lowest degree whose r^2 reaches this target");
  degree->excludes(target);
  command.add_option("--max-degree", args->max_degree,
                     "highest degree tried by the automatic rules (default 10)");
  command.add_option("--robust", args->robust,
                     "robust loss: none, huber:SCALE or cauchy:SCALE "
                     "(scale in the column's units)");
  command.add_option("--coordinate-map", args->coordinate_map,
                     "YAML map from an OpenSim .mot's coordinates (knee_angle_r ...) to the "
                     "registration columns, with units and signs (default: knee_angle_r or _l, "
                     "by --subject's side, as flexion_deg)");
  command.add_flag("-q,--quiet", args->quiet, "print nothing but errors");
  command.add_flag("--pin-extension", args->pin_extension,
                   "fix each polynomial's constant term to the frame at flexion 0");
  command.callback([args] { run_fit(*args); });
}

const bool registered = register_command(
    "fit", "fit registration kinematics as polynomials in flexion angle (CHEPLS degree rule)", 20,
    &setup);

}  // namespace
}  // namespace jointload::app
