// `jointload fit-surface`: bivariate articular-surface polynomial y = sum a_pq x^p z^q (Engin eq.
// 1).
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "app/command.hpp"
#include "common/error.hpp"
#include "common/output.hpp"
#include "common/table.hpp"
#include "common/yaml_writer.hpp"
#include "kinematics_input/fit_report.hpp"
#include "kinematics_input/surface_fit.hpp"

namespace jointload::app {
namespace {

struct SurfaceArguments {
  std::string points;
  std::string output;
  int degree = -1;
  std::string robust = "none";
  bool quiet = false;
};

std::string surface_yaml(const kin::SurfaceFit& fit, const std::string& source) {
  YamlWriter y;  // common/yaml_writer.hpp: quoted text, shortest exact numbers
  y.comment("jointload fit-surface output: y = sum a_pq x^p z^q, p + q <= degree, input units.");
  y.begin_map();
  y.key("format").value("jointload-surface-1");
  y.key("source").value(source);
  y.key("degree").value(fit.degree);
  y.key("terms").begin_flow_list();
  for (const auto& term : fit.terms) y.value("a" + std::to_string(term.p) + std::to_string(term.q));
  y.end_list();
  kin::write_fit_statistics(y, fit);
  y.end_map();
  return y.text();
}

void print_surface_report(const kin::SurfaceFit& fit, const std::string& points) {
  std::cout << "Surface fit of " << points << ": y = sum a_pq x^p z^q, degree " << fit.degree
            << ", sigma " << fit.sigma << ", r^2 " << fit.r2 << ", %R " << fit.percent_accuracy
            << ", " << fit.points << " points, " << fit.dof << " dof\n";
  if (fit.trials.size() > 1) {
    std::cout << "  degree table:";
    for (const auto& t : fit.trials) {
      std::cout << "  n=" << t.degree << " sigma=" << t.sigma;
      if (t.f_critical > 0.0)
        std::cout << " F=" << t.f_ratio << (t.f_ratio > t.f_critical ? ">" : "<=") << t.f_critical;
    }
    std::cout << '\n';
  }
  for (std::size_t t = 0; t < fit.terms.size(); ++t)
    std::cout << "  a" << fit.terms[t].p << fit.terms[t].q << " = " << fit.coefficients[t] << "  ["
              << fit.ci95[t][0] << ", " << fit.ci95[t][1] << "]\n";
}

void run_fit_surface(const SurfaceArguments& a) {
  kin::FitOptions options;
  if (a.degree >= 0) {
    options.rule = kin::DegreeRule::Fixed;
    options.degree = a.degree;
  }
  options.loss = kin::parse_robust_loss(a.robust);
  refuse_output_over_input(a.output, a.points);
  const Table table = read_csv(a.points);
  const kin::SurfaceFit fit = kin::fit_surface(table.numbers("x"), table.numbers("y"),
                                               table.numbers("z"), options, a.points);
  // No result holds a non-finite number (a degenerate point set gives nan coefficients).
  for (std::size_t t = 0; t < fit.terms.size(); ++t) {
    const std::string term = "a" + std::to_string(fit.terms[t].p) + std::to_string(fit.terms[t].q);
    require_finite(fit.coefficients[t], a.points + ": surface coefficient " + term);
    require_finite(fit.standard_errors[t], a.points + ": standard error of " + term);
  }
  require_finite(fit.sigma, a.points + ": surface sigma");
  if (!a.quiet) print_surface_report(fit, a.points);
  if (!a.output.empty()) {
    const std::string text = surface_yaml(fit, a.points);
    AtomicFile file(a.output);
    file.stream() << text;
    file.commit();
    if (!a.quiet) std::cout << "Wrote " << a.output << '\n';
  }
}

void setup(CLI::App& command) {
  auto args = std::make_shared<SurfaceArguments>();
  command.add_option("points", args->points, "CSV table of digitised points with columns x, y, z")
      ->required();
  command.add_option("--degree", args->degree, "fixed total degree (default: CHEPLS rule)");
  command.add_option("--robust", args->robust, "robust loss: none, huber:SCALE or cauchy:SCALE");
  command.add_option("-o,--output", args->output, "surface YAML to write");
  command.add_flag("-q,--quiet", args->quiet, "print nothing but errors");
  command.callback([args] { run_fit_surface(*args); });
}

const bool registered = register_command(
    "fit-surface", "fit an articular surface y = sum a_pq x^p z^q to points (Engin eq. 1)", 21,
    &setup);

}  // namespace
}  // namespace jointload::app
