#include "kinematics_input/fitted_kinematics.hpp"

#include <algorithm>
#include <cmath>

#include <yaml-cpp/yaml.h>

#include "common/error.hpp"
#include "common/table.hpp"
#include "common/yaml_file.hpp"
#include "kinematics_input/opensim_storage.hpp"

namespace jointload::kin {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;
constexpr double kRadPerDeg = M_PI / 180.0;

ChannelPolynomial to_channel_polynomial(const std::vector<double>& coefficients) {
  ChannelPolynomial p;
  p.degree = static_cast<int>(coefficients.size()) - 1;
  for (std::size_t k = 0; k < coefficients.size(); ++k) p.coefficients[k] = coefficients[k];
  return p;
}

// Reads the fitted-kinematics YAML written by write_fitted_yaml (fit_report.hpp).
struct YamlReader {
  const std::string& source;

  [[noreturn]] void fail(const std::string& field, const YAML::Node& node,
                         const std::string& what) const {
    const long line = node.IsDefined() ? node.Mark().line + 1 : 0;
    throw InputError(location(source, line, field) + what);
  }
  double number(const std::string& field, const YAML::Node& node) const {
    double value = 0.0;
    if (!node.IsDefined() || node.IsNull()) fail(field, node, "missing");
    if (!node.IsScalar() || !parse_double(node.as<std::string>(), value))
      fail(field, node, "expected a finite number");
    return value;
  }
  std::string text(const std::string& field, const YAML::Node& node) const {
    if (!node.IsDefined() || node.IsNull()) fail(field, node, "missing");
    if (!node.IsScalar()) fail(field, node, "expected a text value");
    return node.as<std::string>();
  }
  ChannelPolynomial polynomial(const std::string& field, const YAML::Node& node) const {
    if (!node.IsDefined() || !node.IsMap()) fail(field, node, "missing or not a mapping");
    const YAML::Node list = node["coefficients"];
    const std::string list_field = field + ".coefficients";
    if (!list.IsDefined() || !list.IsSequence() || list.size() == 0)
      fail(list_field, list.IsDefined() ? list : node, "expected a list of numbers, c0 first");
    if (list.size() > kMaxPolynomialDegree + 1)
      fail(list_field, list,
           "more than " + std::to_string(kMaxPolynomialDegree + 1) + " coefficients");
    std::vector<double> c;
    for (std::size_t k = 0; k < list.size(); ++k)
      c.push_back(number(list_field + "[" + std::to_string(k) + "]", list[k]));
    const YAML::Node degree = node["degree"];
    if (degree.IsDefined() &&
        number(field + ".degree", degree) != static_cast<double>(c.size() - 1))
      fail(field + ".degree", degree,
           "does not match the " + std::to_string(c.size()) + " coefficients");
    return to_channel_polynomial(c);
  }
};

}  // namespace

ChannelState deep_knee_bend_flexion(double t, double max_flexion_deg) {
  const double amplitude = 0.5 * max_flexion_deg * kRadPerDeg;
  const double phase = M_PI * t;
  return {amplitude * (1.0 - std::cos(phase)), amplitude * M_PI * std::sin(phase),
          amplitude * M_PI * M_PI * std::cos(phase)};
}

FittedKinematics FittedKinematics::from_registration(const RegistrationTable& table,
                                                     double max_flexion_deg,
                                                     const FitOptions& options) {
  FittedKinematics k;
  const std::size_t frames = table.frames();
  if (frames == 0) throw InputError(location(table.source) + "no frames");
  if (options.rule == DegreeRule::Fixed) {
    // One residual degree of freedom beyond the free coefficients; a pin to the observation at
    // flexion 0 removes a coefficient and that frame alike.
    const std::size_t needed =
        static_cast<std::size_t>(std::max(options.degree, 0)) + (options.has_pinned_value ? 1 : 2);
    if (frames < needed)
      throw InputError(location(table.source, table.line_numbers.back(), "flexion_deg") +
                       "too few frames for degree " + std::to_string(options.degree) + ": " +
                       std::to_string(frames) + " rows (lines " +
                       std::to_string(table.line_numbers.front()) + "-" +
                       std::to_string(table.line_numbers.back()) + "), at least " +
                       std::to_string(needed) + " needed");
  }
  k.fits_.reserve(kChannelCount);
  for (const Channel c : kAllChannels) {
    const std::string context = table.source + ": column '" + column_name(c) + "'";
    k.fits_.push_back(fit_polynomial(table.flexion_deg, table.values(c), options, context));
    k.polynomials_[index(c)] = to_channel_polynomial(k.fits_.back().coefficients);
  }
  if (table.contact_medial_ml_mm && table.contact_lateral_ml_mm) {
    const std::pair<const char*, const std::vector<double>*> ml[2] = {
        {"contact_medial_ml_mm", &*table.contact_medial_ml_mm},
        {"contact_lateral_ml_mm", &*table.contact_lateral_ml_mm}};
    for (std::size_t i = 0; i < 2; ++i)
      k.contact_ml_[i] =
          to_channel_polynomial(fit_polynomial(table.flexion_deg, *ml[i].second, options,
                                               table.source + ": column '" + ml[i].first + "'")
                                    .coefficients);
    k.has_contact_ml_ = true;
  }
  k.fitted_min_deg_ = table.flexion_deg.front();
  k.fitted_max_deg_ = table.flexion_deg.back();
  k.max_flexion_deg_ = max_flexion_deg > 0.0 ? max_flexion_deg : table.flexion_deg.back();
  if (table.time_s) {
    const std::vector<double>& time = *table.time_s;
    const double span = time.back() - time.front();
    std::vector<double> tau(time.size());
    for (std::size_t i = 0; i < time.size(); ++i) tau[i] = (time[i] - time.front()) / span;
    FitOptions temporal_options = options;
    temporal_options.pin_extension = false;
    temporal_options.has_pinned_value = false;
    temporal_options.lookahead = std::max(2, options.lookahead);  // 1 - cos is odd about mid-time
    const std::string context = table.source + ": column 'time_s' (flexion_deg against time)";
    k.temporal_fit_ = fit_polynomial(tau, table.flexion_deg, temporal_options, context);
    k.has_temporal_fit_ = true;
    k.temporal_ = to_channel_polynomial(k.temporal_fit_.coefficients);
    k.temporal_kind_ = TemporalKind::FittedPolynomial;
    k.time_span_s_ = span;
  }
  return k;
}

FittedKinematics FittedKinematics::from_fitted_yaml(const std::string& path,
                                                    double max_flexion_deg) {
  const YAML::Node root = load_yaml_file(path);
  const YamlReader in{path};
  if (!root.IsMap()) throw InputError(location(path) + "expected a fitted-kinematics mapping");
  const YAML::Node channels = root["channels"];
  if (!channels.IsDefined() || !channels.IsMap())
    in.fail("channels", channels.IsDefined() ? channels : root, "missing or not a mapping");
  FittedKinematics k;
  for (const Channel c : kAllChannels) {
    const std::string field = std::string("channels.") + column_name(c);
    const YAML::Node node = channels[column_name(c)];
    if (!node.IsDefined()) in.fail(field, channels, "missing");
    k.polynomials_[index(c)] = in.polynomial(field, node);
  }
  const YAML::Node medial_ml = channels["contact_medial_ml_mm"];
  const YAML::Node lateral_ml = channels["contact_lateral_ml_mm"];
  if (medial_ml.IsDefined() && lateral_ml.IsDefined()) {
    k.contact_ml_[0] = in.polynomial("channels.contact_medial_ml_mm", medial_ml);
    k.contact_ml_[1] = in.polynomial("channels.contact_lateral_ml_mm", lateral_ml);
    k.has_contact_ml_ = true;
  }
  const YAML::Node range = root["flexion_range_deg"];
  if (range.IsDefined()) {
    if (!range.IsSequence() || range.size() != 2)
      in.fail("flexion_range_deg", range, "expected [low, high]");
    k.fitted_min_deg_ = in.number("flexion_range_deg[0]", range[0]);
    k.fitted_max_deg_ = in.number("flexion_range_deg[1]", range[1]);
  }
  const YAML::Node temporal = root["temporal"];
  if (!temporal.IsDefined() || !temporal.IsMap())
    in.fail("temporal", temporal.IsDefined() ? temporal : root, "missing or not a mapping");
  const std::string kind = in.text("temporal.kind", temporal["kind"]);
  if (kind == "deep_knee_bend") {
    k.temporal_kind_ = TemporalKind::DeepKneeBend;
    k.max_flexion_deg_ = in.number("temporal.max_flexion_deg", temporal["max_flexion_deg"]);
  } else if (kind == "polynomial") {
    k.temporal_kind_ = TemporalKind::FittedPolynomial;
    k.temporal_ = in.polynomial("temporal", temporal);
    k.time_span_s_ = in.number("temporal.time_span_s", temporal["time_span_s"]);
    const YAML::Node beta = temporal["max_flexion_deg"];
    k.max_flexion_deg_ = beta.IsDefined() ? in.number("temporal.max_flexion_deg", beta) : 0.0;
  } else {
    in.fail("temporal.kind", temporal["kind"],
            "'" + kind + "' is not deep_knee_bend or polynomial");
  }
  if (max_flexion_deg > 0.0) k.max_flexion_deg_ = max_flexion_deg;
  if (k.temporal_kind_ == TemporalKind::DeepKneeBend && !(k.max_flexion_deg_ > 0.0))
    in.fail("temporal.max_flexion_deg", temporal, "must be positive");
  return k;
}

FittedKinematics FittedKinematics::from_subject(const Subject& subject, const FitOptions& options) {
  if (!subject.fitted_path.empty())
    return from_fitted_yaml(subject.fitted_path, subject.max_flexion_deg);
  return from_registration(
      read_kinematics_table(subject.registration_path, 3, nullptr, subject.side),
      subject.max_flexion_deg, options);
}

ChannelState FittedKinematics::flexion(double t) const {
  if (temporal_kind_ == TemporalKind::DeepKneeBend)
    return deep_knee_bend_flexion(t, max_flexion_deg_);
  const PolynomialValue q = evaluate_polynomial(temporal_.coefficients.data(), temporal_.degree, t);
  return {q.value * kRadPerDeg, q.d1 * kRadPerDeg, q.d2 * kRadPerDeg};
}

void FittedKinematics::evaluate(double t, KinematicsState& out) const {
  out.flexion = flexion(t);
  const double x = out.flexion.value * kDegPerRad;
  const double x_dot = out.flexion.d_dt * kDegPerRad;
  const double x_ddot = out.flexion.d2_dt2 * kDegPerRad;
  for (std::size_t c = 0; c < kChannelCount; ++c) {
    const ChannelPolynomial& p = polynomials_[c];
    const PolynomialValue v = evaluate_polynomial(p.coefficients.data(), p.degree, x);
    const double k = scale_[c];
    out.channel[c] = {k * v.value, k * v.d1 * x_dot, k * (v.d2 * x_dot * x_dot + v.d1 * x_ddot)};
  }
}

void FittedKinematics::evaluate_at_flexion(
    double flexion_rad, std::array<FlexionDerivatives, kChannelCount>& out) const {
  const double x = flexion_rad * kDegPerRad;
  for (std::size_t c = 0; c < kChannelCount; ++c) {
    const ChannelPolynomial& p = polynomials_[c];
    const PolynomialValue v = evaluate_polynomial(p.coefficients.data(), p.degree, x);
    const double k = scale_[c];
    out[c] = {k * v.value, k * v.d1 * kDegPerRad, k * v.d2 * kDegPerRad * kDegPerRad};
  }
}

void FittedKinematics::set_polynomial(Channel c, const std::vector<double>& coefficients) {
  if (coefficients.empty() || coefficients.size() > kMaxPolynomialDegree + 1)
    throw InputError(std::string("channel '") + column_name(c) + "': between 1 and " +
                     std::to_string(kMaxPolynomialDegree + 1) + " coefficients expected, got " +
                     std::to_string(coefficients.size()));
  polynomials_[index(c)] = to_channel_polynomial(coefficients);
}

void FittedKinematics::contact_ml(double t, double& medial_m, double& lateral_m) const {
  const double x = flexion(t).value * kDegPerRad;
  medial_m =
      1e-3 *
      evaluate_polynomial(contact_ml_[0].coefficients.data(), contact_ml_[0].degree, x).value;
  lateral_m =
      1e-3 *
      evaluate_polynomial(contact_ml_[1].coefficients.data(), contact_ml_[1].degree, x).value;
}

void FittedKinematics::set_contact_ml(const std::vector<double>& medial_mm,
                                      const std::vector<double>& lateral_mm) {
  for (const std::vector<double>* c : {&medial_mm, &lateral_mm})
    if (c->empty() || c->size() > kMaxPolynomialDegree + 1)
      throw InputError("contact ML channels: between 1 and " +
                       std::to_string(kMaxPolynomialDegree + 1) + " coefficients expected");
  contact_ml_[0] = to_channel_polynomial(medial_mm);
  contact_ml_[1] = to_channel_polynomial(lateral_mm);
  has_contact_ml_ = true;
}

FittedKinematics::FittedKinematics() {
  for (const Channel c : kAllChannels) scale_[index(c)] = to_si(c);
}

}  // namespace jointload::kin
