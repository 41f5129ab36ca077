#include "stats/sensitivity.hpp"

#include <gtest/gtest.h>

#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "stats/input_distributions.hpp"

namespace jointload::stats {
namespace {

std::vector<double> as_vector(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

const char* kInputs = R"(inputs:
  - name: offset
    units: mm
    distribution: normal
    mean: 1.5
    sd: 2
  - name: stiffness
    units: N
    distribution: truncated_normal
    mean: 100
    sd: 30
    low: 80
    high: 200
  - name: angle
    units: deg
    distribution: uniform
    low: -5
    high: 10
  - name: strain
    units: percent
    distribution: lognormal
    mean: 2
    sd: 0.5
)";

std::string error_of(const std::string& yaml) {
  try {
    parse_input_distributions(yaml, "in.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(InputDistributions, ParsesEveryKindFromYaml) {
  const auto inputs = parse_input_distributions(kInputs, "in.yaml");
  ASSERT_EQ(inputs.size(), 4u);
  EXPECT_EQ(inputs[0].name, "offset");
  EXPECT_EQ(inputs[0].units, "mm");
  EXPECT_EQ(inputs[1].kind, DistributionKind::truncated_normal);
  EXPECT_EQ(inputs[1].low, 80.0);
  EXPECT_EQ(inputs[2].kind, DistributionKind::uniform);
  EXPECT_EQ(inputs[3].kind, DistributionKind::lognormal);
  EXPECT_STREQ(distribution_name(inputs[3].kind), "lognormal");
  // The same through a file.
  const auto file = std::filesystem::temp_directory_path() / "jointload_inputs_test.yaml";
  std::ofstream(file) << kInputs;
  EXPECT_EQ(read_input_distributions(file.string()).size(), 4u);
}

TEST(InputDistributions, ErrorsNameFileLineAndKey) {
  EXPECT_EQ(error_of("inputs:\n  - name: a\n    units: mm\n    distribution: normal\n"
                     "    mean: 0\n    sd: 1\n    sdd: 2\n"),
            "in.yaml:7: 'sdd': unknown key for a normal input");
  EXPECT_EQ(error_of("inputs:\n  - name: a\n    distribution: normal\n    mean: 0\n    sd: 1\n"),
            "in.yaml:2: 'units': missing");
  EXPECT_EQ(error_of("inputs:\n  - name: a\n    units: mm\n    distribution: normal\n"
                     "    mean: 0\n    sd: -1\n"),
            "in.yaml:6: 'sd': must be positive");
  EXPECT_EQ(error_of("inputs:\n  - name: a\n    units: mm\n    distribution: uniform\n"
                     "    low: 2\n    high: x\n"),
            "in.yaml:6: 'high': expected a finite number");
  EXPECT_EQ(error_of("inputs:\n  - name: a\n    units: mm\n    distribution: uniform\n"
                     "    low: 2\n    high: 1\n"),
            "in.yaml:6: 'high': must be greater than low");
  EXPECT_EQ(error_of("inputs:\n  - name: a\n    units: mm\n    distribution: gamma\n"),
            "in.yaml:4: 'distribution': 'gamma' is not one of normal, truncated_normal, "
            "uniform, lognormal");
  EXPECT_EQ(error_of("inputs:\n  - name: a\n    units: mm\n    distribution: lognormal\n"
                     "    mean: 0\n    sd: 1\n"),
            "in.yaml:5: 'mean': a lognormal input needs a positive mean");
  EXPECT_EQ(error_of("inputs:\n  - {name: a, units: mm, distribution: uniform, low: 0, high: 1}\n"
                     "  - {name: a, units: mm, distribution: uniform, low: 0, high: 1}\n"),
            "in.yaml:3: 'name': 'a' is listed twice");
  EXPECT_EQ(error_of("input:\n  - name: a\n"), "in.yaml:1: 'input': unknown key");
  // Issue 16: a key given twice in one map is an error (yaml-cpp alone keeps both).
  EXPECT_NE(error_of("inputs:\n  - name: a\n    units: mm\n    distribution: uniform\n"
                     "    low: 0\n    low: 1\n    high: 2\n")
                .find("in.yaml:6"),
            std::string::npos);
  EXPECT_EQ(error_of("inputs: [\n"), error_of("inputs: [\n"));  // a syntax error, with its line
  EXPECT_NE(error_of("inputs: [\n").find("in.yaml:"), std::string::npos);
}

// Sample moments against each distribution's closed form, within 4 Monte Carlo standard errors.
TEST(InputDistributions, SamplesHaveTheRequestedDistributions) {
  const auto inputs = parse_input_distributions(kInputs, "in.yaml");
  constexpr std::size_t kN = 40000;
  const Eigen::MatrixXd x = sample_inputs(inputs, kN, 7);
  const auto check = [&](int j, double mean, double sd) {
    const Eigen::VectorXd c = x.col(j);
    const double m = c.mean();
    const double s = std::sqrt((c.array() - m).square().sum() / (kN - 1));
    EXPECT_NEAR(m, mean, 4 * sd / std::sqrt(kN)) << inputs[static_cast<std::size_t>(j)].name;
    EXPECT_NEAR(s / sd, 1.0, 0.02) << inputs[static_cast<std::size_t>(j)].name;
  };
  check(0, 1.5, 2.0);
  // Truncated normal on [80, 200] of N(100, 30): alpha = -2/3, beta = 10/3.
  const boost::math::normal n01;
  const double a = -2.0 / 3, b = 10.0 / 3;
  const double z = boost::math::cdf(n01, b) - boost::math::cdf(n01, a);
  const double pa = boost::math::pdf(n01, a), pb = boost::math::pdf(n01, b);
  const double t_mean = 100 + 30 * (pa - pb) / z;
  const double t_var = 900 * (1 + (a * pa - b * pb) / z - std::pow((pa - pb) / z, 2));
  check(1, t_mean, std::sqrt(t_var));
  check(2, 2.5, 15.0 / std::sqrt(12.0));
  check(3, 2.0, 0.5);
  EXPECT_GE(x.col(1).minCoeff(), 80.0);
  EXPECT_LE(x.col(1).maxCoeff(), 200.0);
  EXPECT_GT(x.col(3).minCoeff(), 0.0);
  EXPECT_GE(x.col(2).minCoeff(), -5.0);
  // Far in the upper tail the truncated normal stays inside its bounds.
  InputDistribution tail;
  tail.kind = DistributionKind::truncated_normal;
  tail.mean = 0;
  tail.sd = 1;
  tail.low = 9;
  tail.high = 10;
  EXPECT_GE(tail.quantile(0.5), 9.0);
  EXPECT_LE(tail.quantile(0.5), 9.2);
}

TEST(InputDistributions, SamplesAreTheSameForAnyThreadCountAndPrefixStable) {
  const auto inputs = parse_input_distributions(kInputs, "in.yaml");
  const Eigen::MatrixXd one = sample_inputs(inputs, 500, 3, 1);
  EXPECT_EQ(one, sample_inputs(inputs, 500, 3, 2));
  EXPECT_EQ(one, sample_inputs(inputs, 500, 3, 5));
  EXPECT_EQ(one, sample_inputs(inputs, 800, 3, 2).topRows(500));  // more samples keep the first
  EXPECT_NE(one, sample_inputs(inputs, 500, 4, 1));
}

TEST(Sensitivity, PercentileBandsAreNodeWiseQuantiles) {
  // Curves y_i(x) = m(x) + s(x) z_i with z_i standard normal: the p-band is m + s Phi^-1(p).
  InputDistribution standard;
  const Eigen::MatrixXd z = sample_inputs({standard}, 20000, 11);
  Eigen::MatrixXd curves(z.rows(), 5);
  for (int q = 0; q < 5; ++q) curves.col(q) = (1.0 + q) + (0.5 + 0.25 * q) * z.col(0).array();
  const PercentileBands bands = percentile_bands(curves, {0.95, 0.05, 0.5});
  EXPECT_EQ(bands.probabilities, (std::vector<double>{0.05, 0.5, 0.95}));
  const boost::math::normal n01;
  for (int q = 0; q < 5; ++q) {
    const double s = 0.5 + 0.25 * q;
    for (int p = 0; p < 3; ++p) {
      const double expected = (1.0 + q) + s * boost::math::quantile(n01, bands.probabilities[p]);
      EXPECT_NEAR(bands.values(p, q), expected, 0.03 * s) << q << " " << p;
    }
    EXPECT_NEAR(bands.mean[q], 1.0 + q, 0.03 * s);
    EXPECT_NEAR(bands.sd[q] / s, 1.0, 0.02);
  }
  EXPECT_THROW(percentile_bands(curves.topRows(1)), InputError);
  const ScalarDistribution peak = scalar_distribution(as_vector(curves.col(0)));
  EXPECT_NEAR(peak.p975, 1.0 + 0.5 * 1.959964, 0.03);
  EXPECT_NEAR(peak.p025, 1.0 - 0.5 * 1.959964, 0.03);
  EXPECT_LT(peak.p05, peak.summary.median);
}

// A linear model with independent inputs: SRC_j = a_j sd_j / sd_y, R^2 = var(linear) / var(y),
// and the Sobol first-order indices equal SRC_j^2.
TEST(Sensitivity, RegressionAndSobolOfALinearModelMatchTheClosedForm) {
  const auto inputs = parse_input_distributions(kInputs, "in.yaml");
  std::vector<InputDistribution> with_noise = inputs;
  InputDistribution noise;
  noise.name = "noise";
  noise.sd = 3.0;
  with_noise.push_back(noise);
  const double coefficient[] = {2.0, -0.05, 0.3, 1.0};
  const Eigen::MatrixXd x = sample_inputs(with_noise, 20000, 21);
  Eigen::VectorXd y = x.col(4);
  for (int j = 0; j < 4; ++j) y += coefficient[j] * x.col(j);
  std::vector<double> sd(4);
  double linear_var = 0;
  for (int j = 0; j < 4; ++j) {
    const Eigen::VectorXd c = x.col(j);
    sd[j] = std::sqrt((c.array() - c.mean()).square().sum() / (c.size() - 1));
    linear_var += std::pow(coefficient[j] * sd[j], 2);
  }
  const double y_sd = std::sqrt(linear_var + 9.0);
  const RegressionRanking r = standardized_regression(x.leftCols(4), y);
  for (int j = 0; j < 4; ++j) {
    EXPECT_NEAR(r.src[j], coefficient[j] * sd[j] / y_sd, 0.01) << j;
    EXPECT_NEAR(r.coefficients[j], coefficient[j], 0.03 * std::abs(coefficient[j]) + 0.01) << j;
  }
  EXPECT_NEAR(r.r_squared, linear_var / (linear_var + 9.0), 0.01);
  EXPECT_EQ(r.order[0], 0u);  // offset: 2 mm/mm x 2 mm sd
  EXPECT_NEAR(r.intercept, 0.0, 0.2);

  // Sobol on the noise-free linear model: S_j = ST_j = (a_j sd_j)^2 / var.
  const SobolDesign design = sobol_design(inputs, 20000, 5);
  const Eigen::MatrixXd runs = design.runs_matrix();
  Eigen::VectorXd f = Eigen::VectorXd::Zero(runs.rows());
  for (int j = 0; j < 4; ++j) f += coefficient[j] * runs.col(j);
  const SobolIndices s = sobol_indices(design, f);
  for (int j = 0; j < 4; ++j) {
    const double expected = std::pow(coefficient[j] * sd[j], 2) / linear_var;
    EXPECT_NEAR(s.first_order[j], expected, 4 * s.first_order_se[j] + 0.005) << j;
    EXPECT_NEAR(s.total_order[j], expected, 4 * s.total_order_se[j] + 0.005) << j;
  }
  EXPECT_THROW(standardized_regression(Eigen::MatrixXd::Ones(10, 2), y.head(10)), InputError);
}

// The Ishigami function, f = sin x1 + a sin^2 x2 + b x3^4 sin x1 with x ~ U(-pi, pi), a = 7,
// b = 0.1 (Ishigami & Homma 1990): V = a^2/8 + b pi^4/5 + b^2 pi^8/18 + 1/2,
// V1 = (1 + b pi^4/5)^2 / 2, V2 = a^2/8, V3 = 0, and the total of x1 adds V13 = b^2 pi^8 (1/18 -
// 1/50) (Saltelli et al. 2010): S = (0.3139, 0.4424, 0), ST = (0.5576, 0.4424, 0.2437).
TEST(Sensitivity, SobolIndicesOfTheIshigamiFunction) {
  std::vector<InputDistribution> inputs(3);
  for (InputDistribution& d : inputs) {
    d.kind = DistributionKind::uniform;
    d.low = -M_PI;
    d.high = M_PI;
  }
  constexpr double a = 7.0, b = 0.1;
  const double pi4 = std::pow(M_PI, 4), pi8 = std::pow(M_PI, 8);
  const double v = a * a / 8 + b * pi4 / 5 + b * b * pi8 / 18 + 0.5;
  const double v1 = 0.5 * std::pow(1 + b * pi4 / 5, 2), v2 = a * a / 8;
  const double v13 = b * b * pi8 * (1.0 / 18 - 1.0 / 50);
  const double first[] = {v1 / v, v2 / v, 0.0};
  const double total[] = {(v1 + v13) / v, v2 / v, v13 / v};
  EXPECT_NEAR(first[0], 0.3139, 5e-5);  // the literature's values
  EXPECT_NEAR(first[1], 0.4424, 5e-5);
  EXPECT_NEAR(total[2], 0.2437, 5e-5);

  constexpr std::size_t kBase = 50000;  // 250 000 runs
  const SobolDesign design = sobol_design(inputs, kBase, 2024);
  EXPECT_EQ(design.runs(), kBase * 5);
  const Eigen::MatrixXd runs = design.runs_matrix();
  Eigen::VectorXd f(runs.rows());
  for (Eigen::Index i = 0; i < runs.rows(); ++i)
    f[i] = std::sin(runs(i, 0)) + a * std::pow(std::sin(runs(i, 1)), 2) +
           b * std::pow(runs(i, 2), 4) * std::sin(runs(i, 0));
  const SobolIndices s = sobol_indices(design, f);
  EXPECT_NEAR(s.variance / v, 1.0, 0.02);
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(s.first_order[j], first[j], 4 * s.first_order_se[j]) << "S" << j + 1;
    EXPECT_NEAR(s.total_order[j], total[j], 4 * s.total_order_se[j]) << "ST" << j + 1;
    EXPECT_LT(s.first_order_se[j], 0.01);
    std::printf(
        "[ ishigami ] S%d = %.4f (se %.4f, exact %.4f)  ST%d = %.4f (se %.4f, exact %.4f)\n", j + 1,
        s.first_order[j], s.first_order_se[j], first[j], j + 1, s.total_order[j],
        s.total_order_se[j], total[j]);
  }
  EXPECT_EQ(s.order, (std::vector<std::size_t>{1, 0, 2}));
  // The same design for any thread count.
  const SobolDesign again = sobol_design(inputs, kBase, 2024, 3);
  EXPECT_EQ(again.a, design.a);
  EXPECT_EQ(again.b, design.b);
  EXPECT_THROW(sobol_indices(design, f.head(10)), InputError);
}

}  // namespace
}  // namespace jointload::stats
