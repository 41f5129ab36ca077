#pragma once
// Fitted kinematics: every registration channel as a polynomial in flexion angle (Outten 2.2.2),
// flexion as a function of time, and exact first and second derivatives of both.
//
// Time. t is the deep-knee-bend time in [0, 1] (the thesis treats it as seconds; derivatives are
// per unit t). Flexion follows Outten eq. 2.2.1,
//   theta_flex(t) = (beta_max / 2)(pi / 180)(1 - cos(pi t)),  beta_max = max_flexion_deg,
// or, when the registration table has `time_s`, a polynomial flexion_deg(tau) fitted with the same
// degree rule (look-ahead 2, see FitOptions::lookahead, no pin), tau = (time_s - first time) /
// (last time - first time) in [0, 1], and t = tau.
//
// Channels. value(t) = k p(x), x = theta_flex(t) in degrees, p the channel's polynomial in the
// column's units, k = to_si(channel). Chain rule, with x' = dx/dt:
//   d/dt = k p'(x) x',   d2/dt2 = k (p''(x) x'^2 + p'(x) x'').
// Everything out of evaluate() is SI: rad, m, rad/s, m/s, per s^2.
//
// Model/Data: a FittedKinematics is constant once built (thread-safe to share); evaluate() writes
// into a caller-owned KinematicsState and never allocates.
#include <array>
#include <string>
#include <vector>

#include "kinematics_input/channel.hpp"
#include "kinematics_input/polynomial_fit.hpp"
#include "kinematics_input/registration_table.hpp"
#include "kinematics_input/subject.hpp"

namespace jointload::kin {

struct ChannelState {
  double value = 0.0, d_dt = 0.0, d2_dt2 = 0.0;
};

struct KinematicsState {
  ChannelState flexion;                             // rad, rad/s, rad/s^2
  std::array<ChannelState, kChannelCount> channel;  // SI, indexed by index(Channel)
  const ChannelState& operator[](Channel c) const { return channel[index(c)]; }
};

// Value and derivatives with respect to flexion angle in radians (SI per rad, per rad^2).
struct FlexionDerivatives {
  double value = 0.0, d_dflexion = 0.0, d2_dflexion2 = 0.0;
};

// A channel's polynomial in the column's units, abscissa flexion in degrees, c0 first.
struct ChannelPolynomial {
  int degree = 0;
  std::array<double, kMaxPolynomialDegree + 1> coefficients{};
};

enum class TemporalKind { DeepKneeBend, FittedPolynomial };

class FittedKinematics {
 public:
  // Every channel zero, deep-knee-bend temporal function with beta_max 0.
  FittedKinematics();
  // Fits every channel (and flexion(time) when the table has time_s) with `options`.
  // `max_flexion_deg` is beta_max of the deep-knee-bend function; <= 0 takes the table's last
  // flexion. Keeps the full fit reports (fits()).
  static FittedKinematics from_registration(const RegistrationTable& table, double max_flexion_deg,
                                            const FitOptions& options = {});
  // Reads a `jointload fit` output. `max_flexion_deg` > 0 overrides the file's beta_max.
  static FittedKinematics from_fitted_yaml(const std::string& path, double max_flexion_deg = 0.0);
  // The subject's registration table (CSV or .mot/.sto, fitted with `options`) or its fitted
  // YAML; beta_max from the subject.
  static FittedKinematics from_subject(const Subject& subject, const FitOptions& options = {});

  // Allocation-free; t is clamped to [0, 1] only by the caller's choice (no clamping here).
  void evaluate(double t, KinematicsState& out) const;
  // Flexion and its time derivatives (rad).
  ChannelState flexion(double t) const;
  // Channels at a flexion angle (rad), with derivatives with respect to flexion (SI per rad).
  void evaluate_at_flexion(double flexion_rad,
                           std::array<FlexionDerivatives, kChannelCount>& out) const;

  const ChannelPolynomial& polynomial(Channel c) const { return polynomials_[index(c)]; }
  // Replaces a channel's polynomial (column units, flexion in degrees, c0 first); the rollback
  // study edits the contact channels this way. Throws InputError for an empty or too long list.
  void set_polynomial(Channel c, const std::vector<double>& coefficients);

  TemporalKind temporal_kind() const { return temporal_kind_; }
  double max_flexion_deg() const { return max_flexion_deg_; }
  // flexion_deg(tau) coefficients when temporal_kind() == FittedPolynomial.
  const ChannelPolynomial& temporal_polynomial() const { return temporal_; }
  // Duration of the table's time_s span (s); 0 for the deep-knee-bend function.
  double time_span_s() const { return time_span_s_; }
  // Flexion range the channels were fitted over (deg).
  double fitted_min_flexion_deg() const { return fitted_min_deg_; }
  double fitted_max_flexion_deg() const { return fitted_max_deg_; }

  // Full reports of the fits when built from a table (empty when read from YAML).
  const std::vector<PolynomialFit>& fits() const { return fits_; }

  // Optional channels: the ML position of the medial and lateral contacts (the registration's
  // contact_medial_ml_mm / contact_lateral_ml_mm, image-frame Tib 3 components like
  // femur_pos_z_mm, 0 = plateau midpoint), fitted like the others when the table has both
  // columns (or read from a fitted YAML's channels); one without the other is not used (the
  // model then takes its parameters, and says so).
  bool has_contact_ml() const { return has_contact_ml_; }
  // Medial and lateral ML positions at time t [m, image frame, not mirrored].
  void contact_ml(double t, double& medial_m, double& lateral_m) const;
  const ChannelPolynomial& contact_ml_polynomial(int side) const {
    return contact_ml_[static_cast<std::size_t>(side)];
  }
  // Replaces them (column units, c0 first); the sensitivity study perturbs them this way.
  void set_contact_ml(const std::vector<double>& medial_mm, const std::vector<double>& lateral_mm);
  const PolynomialFit* temporal_fit() const { return has_temporal_fit_ ? &temporal_fit_ : nullptr; }

 private:
  std::array<ChannelPolynomial, kChannelCount> polynomials_{};
  std::array<double, kChannelCount> scale_{};  // to_si per channel
  TemporalKind temporal_kind_ = TemporalKind::DeepKneeBend;
  double max_flexion_deg_ = 0.0;
  ChannelPolynomial temporal_{};
  double time_span_s_ = 0.0;
  double fitted_min_deg_ = 0.0, fitted_max_deg_ = 0.0;
  std::vector<PolynomialFit> fits_;
  bool has_temporal_fit_ = false;
  PolynomialFit temporal_fit_;
  bool has_contact_ml_ = false;
  std::array<ChannelPolynomial, 2> contact_ml_{};  // medial, lateral; mm against flexion deg
};

// Outten eq. 2.2.1 and its first two derivatives (rad, per unit t).
ChannelState deep_knee_bend_flexion(double t, double max_flexion_deg);

}  // namespace jointload::kin
