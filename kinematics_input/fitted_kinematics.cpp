#include "kinematics_input/fitted_kinematics.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "common/table.hpp"
#include "common/yaml_reader.hpp"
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

// The fields write_fit_fields (fit_report.hpp) writes for one fit. The reader uses degree and
// coefficients; the rest documents the fit and is known, so only a misspelt key is an error.
void mark_fit_statistics(const YamlNode& node) {
  for (const char* key : {"standard_errors", "ci95", "sigma", "r2", "percent_accuracy", "points",
                          "dof", "pinned_at_zero", "target_r2_reached"})
    node.has(key);
}

ChannelPolynomial read_polynomial(const YamlNode& node) {
  if (!node.is_map()) node.fail("expected a mapping with degree and coefficients");
  const YamlNode list = node.child("coefficients");
  if (!list.is_sequence() || list.size() == 0) list.fail("expected a list of numbers, c0 first");
  if (list.size() > kMaxPolynomialDegree + 1)
    list.fail("more than " + std::to_string(kMaxPolynomialDegree + 1) + " coefficients");
  const std::vector<double> c = list.numbers();
  if (const auto degree = node.optional("degree");
      degree && degree->integer() != static_cast<long>(c.size()) - 1)
    degree->fail("does not match the " + std::to_string(c.size()) + " coefficients");
  mark_fit_statistics(node);
  return to_channel_polynomial(c);
}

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
  const YamlDocument doc = YamlDocument::load(path);
  const YamlNode root = doc.root();
  if (!root.is_map()) root.fail("expected a fitted-kinematics mapping");
  if (const auto format = root.optional("format");
      format && format->text() != "jointload-fitted-kinematics-1")
    format->fail("'" + format->text() + "' is not jointload-fitted-kinematics-1");
  for (const char* key : {"source", "subject", "options", "abscissa"})
    root.has(key);  // written by `jointload fit` to document the run
  const YamlNode channels = root.child("channels");
  if (!channels.is_map()) channels.fail("expected a mapping of channel name to a fit");
  FittedKinematics k;
  for (const Channel c : kAllChannels)
    k.polynomials_[index(c)] = read_polynomial(channels.child(column_name(c)));
  // Optional contact ML channels (the compartment split uses them when both are there).
  const auto medial_ml = channels.optional("contact_medial_ml_mm");
  const auto lateral_ml = channels.optional("contact_lateral_ml_mm");
  if (medial_ml) k.contact_ml_[0] = read_polynomial(*medial_ml);
  if (lateral_ml) k.contact_ml_[1] = read_polynomial(*lateral_ml);
  k.has_contact_ml_ = medial_ml && lateral_ml;
  if (const auto range = root.optional("flexion_range_deg")) {
    if (!range->is_sequence() || range->size() != 2) range->fail("expected [low, high]");
    k.fitted_min_deg_ = range->at(0).number();
    k.fitted_max_deg_ = range->at(1).number();
    if (!(k.fitted_min_deg_ < k.fitted_max_deg_)) range->fail("low must be below high");
  }
  const YamlNode temporal = root.child("temporal");
  if (!temporal.is_map()) temporal.fail("expected a mapping with kind");
  const YamlNode kind = temporal.child("kind");
  if (kind.text() == "deep_knee_bend") {
    k.temporal_kind_ = TemporalKind::DeepKneeBend;
    k.max_flexion_deg_ = temporal.number("max_flexion_deg");
  } else if (kind.text() == "polynomial") {
    k.temporal_kind_ = TemporalKind::FittedPolynomial;
    temporal.has("abscissa");
    k.temporal_ = read_polynomial(temporal);
    k.time_span_s_ = temporal.positive("time_span_s");
    k.max_flexion_deg_ = temporal.number_or("max_flexion_deg", 0.0);
  } else {
    kind.fail("'" + kind.text() + "' is not deep_knee_bend or polynomial");
  }
  if (max_flexion_deg > 0.0) k.max_flexion_deg_ = max_flexion_deg;
  if (k.temporal_kind_ == TemporalKind::DeepKneeBend && !(k.max_flexion_deg_ > 0.0))
    temporal.child("max_flexion_deg").fail("must be positive");
  doc.check_unknown_keys();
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
