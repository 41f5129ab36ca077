// Fitted kinematics: exact derivatives against finite differences (time and flexion), the two
// temporal functions, SI conversion, and the fitted-YAML round trip.
#include "kinematics_input/fitted_kinematics.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "common/error.hpp"
#include "kinematics_input/fit_report.hpp"

namespace jointload::kin {
namespace {

const std::string kData = std::string(JOINTLOAD_SOURCE_DIR) + "/tests/kinematics_input/data/";

RegistrationTable table_without_time() {
  RegistrationTable t = read_registration(kData + "registration_9.csv");
  t.time_s.reset();
  return t;
}

void expect_time_derivatives(const FittedKinematics& k, double t) {
  const double h = 1e-5;
  KinematicsState at, plus, minus;
  k.evaluate(t, at);
  k.evaluate(t + h, plus);
  k.evaluate(t - h, minus);
  auto check = [&](const ChannelState& a, const ChannelState& p, const ChannelState& m,
                   const char* what) {
    const double d1 = (p.value - m.value) / (2 * h);
    const double d2 = (p.d_dt - m.d_dt) / (2 * h);
    EXPECT_NEAR(a.d_dt, d1, 1e-6 * (1.0 + std::abs(d1))) << what << " t=" << t;
    EXPECT_NEAR(a.d2_dt2, d2, 1e-6 * (1.0 + std::abs(d2))) << what << " t=" << t;
  };
  check(at.flexion, plus.flexion, minus.flexion, "flexion");
  for (const Channel c : kAllChannels) check(at[c], plus[c], minus[c], column_name(c));
}

TEST(FittedKinematics, TimeDerivativesMatchFiniteDifferencesDeepKneeBend) {
  const FittedKinematics k = FittedKinematics::from_registration(table_without_time(), 120.0);
  ASSERT_EQ(k.temporal_kind(), TemporalKind::DeepKneeBend);
  for (const double t : {0.05, 0.37, 0.5, 0.81, 0.97}) expect_time_derivatives(k, t);
}

TEST(FittedKinematics, TimeDerivativesMatchFiniteDifferencesFittedTemporal) {
  const FittedKinematics k =
      FittedKinematics::from_registration(read_registration(kData + "registration_9.csv"), 120.0);
  ASSERT_EQ(k.temporal_kind(), TemporalKind::FittedPolynomial);
  EXPECT_EQ(k.time_span_s(), 2.0);
  for (const double t : {0.05, 0.37, 0.5, 0.81, 0.97}) expect_time_derivatives(k, t);
  // The fixture's times were made from the deep-knee-bend function: the fitted flexion(t) is close.
  for (const double t : {0.0, 0.25, 0.5, 0.75, 1.0})
    EXPECT_NEAR(k.flexion(t).value, deep_knee_bend_flexion(t, 120.0).value, 1.5 * M_PI / 180.0)
        << t;
}

TEST(FittedKinematics, FlexionDerivativesMatchFiniteDifferences) {
  const FittedKinematics k = FittedKinematics::from_registration(table_without_time(), 120.0);
  const double h = 1e-6;
  for (const double flexion : {0.1, 0.9, 1.7}) {
    std::array<FlexionDerivatives, kChannelCount> at, plus, minus;
    k.evaluate_at_flexion(flexion, at);
    k.evaluate_at_flexion(flexion + h, plus);
    k.evaluate_at_flexion(flexion - h, minus);
    for (std::size_t c = 0; c < kChannelCount; ++c) {
      const double d1 = (plus[c].value - minus[c].value) / (2 * h);
      const double d2 = (plus[c].d_dflexion - minus[c].d_dflexion) / (2 * h);
      EXPECT_NEAR(at[c].d_dflexion, d1, 1e-6 * (1.0 + std::abs(d1)));
      EXPECT_NEAR(at[c].d2_dflexion2, d2, 1e-6 * (1.0 + std::abs(d2)));
    }
  }
}

TEST(FittedKinematics, ValuesAreSiAndFollowTheFits) {
  const RegistrationTable table = table_without_time();
  const FittedKinematics k = FittedKinematics::from_registration(table, 120.0);
  ASSERT_EQ(k.fits().size(), kChannelCount);
  std::array<FlexionDerivatives, kChannelCount> out;
  for (std::size_t r = 0; r < table.frames(); ++r) {
    k.evaluate_at_flexion(table.flexion_deg[r] * M_PI / 180.0, out);
    for (const Channel c : kAllChannels) {
      const PolynomialFit& fit = k.fits()[index(c)];
      EXPECT_NEAR(out[index(c)].value, to_si(c) * fit(table.flexion_deg[r]), 1e-12);
      // Within 4 residual sigmas of the registered value.
      EXPECT_NEAR(out[index(c)].value / to_si(c), table.values(c)[r], 4.0 * fit.sigma + 1e-9)
          << column_name(c) << " row " << r;
    }
  }
  // At t = 1 the deep knee bend reaches beta_max, at rest.
  KinematicsState s;
  k.evaluate(1.0, s);
  EXPECT_NEAR(s.flexion.value, 120.0 * M_PI / 180.0, 1e-14);
  EXPECT_NEAR(s.flexion.d_dt, 0.0, 1e-12);
}

TEST(FittedKinematics, FittedYamlRoundTrips) {
  const FittedKinematics fitted =
      FittedKinematics::from_registration(read_registration(kData + "registration_9.csv"), 120.0);
  const std::string path =
      (std::filesystem::temp_directory_path() / "jointload_kin_roundtrip.yaml").string();
  FitDescription description;
  description.source = "registration_9.csv";
  write_fitted_yaml(path, fitted, description);
  const FittedKinematics read = FittedKinematics::from_fitted_yaml(path);
  std::filesystem::remove(path);
  EXPECT_EQ(read.temporal_kind(), TemporalKind::FittedPolynomial);
  for (const Channel c : kAllChannels) {
    ASSERT_EQ(read.polynomial(c).degree, fitted.polynomial(c).degree);
    for (int j = 0; j <= fitted.polynomial(c).degree; ++j)
      EXPECT_EQ(read.polynomial(c).coefficients[j], fitted.polynomial(c).coefficients[j]);
  }
  KinematicsState a, b;
  for (const double t : {0.2, 0.6, 0.9}) {
    fitted.evaluate(t, a);
    read.evaluate(t, b);
    EXPECT_EQ(a.flexion.value, b.flexion.value);
    for (const Channel c : kAllChannels) EXPECT_EQ(a[c].d2_dt2, b[c].d2_dt2);
  }
}

// Issue 16: a misspelt key of a fitted-kinematics file is an error naming it and the closest key.
TEST(FittedKinematics, MisspeltKeysInAFittedFileAreErrors) {
  const FittedKinematics fitted =
      FittedKinematics::from_registration(read_registration(kData + "registration_9.csv"), 120.0);
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "jointload_kin_misspelt.yaml";
  FitDescription description;
  description.source = "registration_9.csv";
  write_fitted_yaml(path.string(), fitted, description);
  std::string text = read_text_file(path.string());
  const auto at = text.find("flexion_range_deg:");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 18, "flexion_rang_deg:");
  std::ofstream(path) << text;
  try {
    FittedKinematics::from_fitted_yaml(path.string());
    ADD_FAILURE() << "a misspelt key was accepted";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("'flexion_rang_deg': unknown key"), std::string::npos) << message;
    EXPECT_NE(message.find("'flexion_range_deg'"), std::string::npos) << message;
  }
  std::filesystem::remove(path);
}

// The optional contact ML columns become channels when both are there (registration_9.csv has
// only contact_medial_ml_mm): fitted, read back from a fitted YAML, evaluated in metres.
TEST(FittedKinematics, ContactMlChannelsComeAsAPair) {
  RegistrationTable table = table_without_time();
  ASSERT_TRUE(table.contact_medial_ml_mm.has_value());
  ASSERT_FALSE(table.contact_lateral_ml_mm.has_value());
  EXPECT_FALSE(FittedKinematics::from_registration(table, 120.0).has_contact_ml());
  std::vector<double> lateral;
  for (const double b : table.flexion_deg) lateral.push_back(21.0 - 0.02 * b);
  table.contact_lateral_ml_mm = lateral;
  const FittedKinematics fitted = FittedKinematics::from_registration(table, 120.0);
  ASSERT_TRUE(fitted.has_contact_ml());
  double medial_m = 0, lateral_m = 0;
  fitted.contact_ml(0.5, medial_m, lateral_m);
  const double b = fitted.flexion(0.5).value * 180.0 / M_PI;
  EXPECT_NEAR(lateral_m, 1e-3 * (21.0 - 0.02 * b), 1e-12);
  FitDescription description;
  description.source = "registration_9.csv";
  const std::pair<const char*, const std::vector<double>*> ml[2] = {
      {"contact_medial_ml_mm", &*table.contact_medial_ml_mm}, {"contact_lateral_ml_mm", &lateral}};
  for (const auto& [name, values] : ml)
    description.extra.emplace_back(name, fit_polynomial(table.flexion_deg, *values, {}, name));
  const std::string path =
      (std::filesystem::temp_directory_path() / "jointload_kin_ml.yaml").string();
  write_fitted_yaml(path, fitted, description);
  const FittedKinematics read = FittedKinematics::from_fitted_yaml(path);
  std::filesystem::remove(path);
  ASSERT_TRUE(read.has_contact_ml());
  double medial_read = 0, lateral_read = 0;
  read.contact_ml(0.5, medial_read, lateral_read);
  EXPECT_NEAR(medial_read, medial_m, 1e-12);
  EXPECT_NEAR(lateral_read, lateral_m, 1e-12);
}

TEST(FittedKinematics, FromSubjectAndEditedPolynomials) {
  FittedKinematics k = FittedKinematics::from_subject(read_subject(kData + "subject_9.yaml"));
  EXPECT_EQ(k.max_flexion_deg(), 120.0);
  k.set_polynomial(Channel::ContactMedialAp, {2.0, -0.05});
  std::array<FlexionDerivatives, kChannelCount> out;
  k.evaluate_at_flexion(M_PI / 2, out);
  EXPECT_NEAR(out[index(Channel::ContactMedialAp)].value, 1e-3 * (2.0 - 0.05 * 90.0), 1e-12);
  EXPECT_NEAR(out[index(Channel::ContactMedialAp)].d_dflexion, 1e-3 * -0.05 * 180.0 / M_PI, 1e-12);
  EXPECT_THROW(k.set_polynomial(Channel::PatellaTilt, {}), InputError);
}

TEST(FittedKinematics, TooFewFramesForAFixedDegreeNamesRowsAndColumn) {
  FitOptions options;
  options.rule = DegreeRule::Fixed;
  options.degree = 8;
  try {
    FittedKinematics::from_registration(table_without_time(), 120.0, options);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("registration_9.csv:12: 'flexion_deg': too few frames for degree 8: 9 "
                           "rows (lines 4-12), at least 10 needed"),
              std::string::npos)
        << message;
  }
}

}  // namespace
}  // namespace jointload::kin
