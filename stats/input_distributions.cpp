#include "stats/input_distributions.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <boost/math/distributions/lognormal.hpp>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <set>
#include <string>

#include "common/error.hpp"
#include "common/parallel.hpp"
#include "common/table.hpp"
#include "common/yaml_reader.hpp"
#include "stats/random_stream.hpp"

namespace jointload::stats {

namespace {

long line_of(const YAML::Node& node) { return node.Mark().line + 1; }

// The whole YAML reading of the distribution file, in one place (so it can move onto the
// project's checked YAML reader without touching anything else).
std::vector<InputDistribution> distributions_from_yaml(const YAML::Node& root,
                                                       const std::string& source) {
  if (!root.IsMap()) throw InputError(location(source, 1) + "expected a map with 'inputs'");
  for (const auto& entry : root) {
    const std::string key = entry.first.as<std::string>();
    if (key != "inputs")
      throw InputError(location(source, line_of(entry.first), key) + "unknown key");
  }
  const YAML::Node list = root["inputs"];
  if (!list) throw InputError(location(source, 1, "inputs") + "missing");
  if (!list.IsSequence() || list.size() == 0)
    throw InputError(location(source, line_of(list), "inputs") + "expected a non-empty list");

  std::vector<InputDistribution> inputs;
  std::set<std::string> names;
  for (const YAML::Node& item : list) {
    const long item_line = line_of(item);
    if (!item.IsMap())
      throw InputError(location(source, item_line, "inputs") + "each input must be a map");
    const auto text = [&](const char* key) {
      const YAML::Node v = item[key];
      if (!v) throw InputError(location(source, item_line, key) + "missing");
      if (!v.IsScalar() || v.Scalar().empty())
        throw InputError(location(source, line_of(v), key) + "expected a name");
      return v.Scalar();
    };
    const auto number = [&](const char* key) {
      const YAML::Node v = item[key];
      if (!v) throw InputError(location(source, item_line, key) + "missing");
      double value = 0;
      if (!v.IsScalar() || !parse_double(v.Scalar(), value))
        throw InputError(location(source, line_of(v), key) + "expected a finite number");
      return value;
    };
    InputDistribution d;
    d.name = text("name");
    d.units = text("units");
    const std::string kind = text("distribution");
    std::vector<std::string> allowed = {"name", "units", "distribution"};
    if (kind == "normal" || kind == "truncated_normal" || kind == "lognormal") {
      d.kind = kind == "normal"             ? DistributionKind::normal
               : kind == "truncated_normal" ? DistributionKind::truncated_normal
                                            : DistributionKind::lognormal;
      d.mean = number("mean");
      d.sd = number("sd");
      allowed.insert(allowed.end(), {"mean", "sd"});
      if (!(d.sd > 0))
        throw InputError(location(source, line_of(item["sd"]), "sd") + "must be positive");
      if (d.kind == DistributionKind::lognormal && !(d.mean > 0))
        throw InputError(location(source, line_of(item["mean"]), "mean") +
                         "a lognormal input needs a positive mean");
    } else if (kind == "uniform") {
      d.kind = DistributionKind::uniform;
    } else {
      throw InputError(location(source, line_of(item["distribution"]), "distribution") + "'" +
                       kind + "' is not one of normal, truncated_normal, uniform, lognormal");
    }
    if (d.kind == DistributionKind::uniform || d.kind == DistributionKind::truncated_normal) {
      d.low = number("low");
      d.high = number("high");
      allowed.insert(allowed.end(), {"low", "high"});
      if (!(d.low < d.high))
        throw InputError(location(source, line_of(item["high"]), "high") +
                         "must be greater than low");
    }
    for (const auto& entry : item) {
      const std::string key = entry.first.as<std::string>();
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
        throw InputError(location(source, line_of(entry.first), key) + "unknown key for a " + kind +
                         " input");
    }
    if (!names.insert(d.name).second)
      throw InputError(location(source, line_of(item["name"]), "name") + "'" + d.name +
                       "' is listed twice");
    if (d.kind == DistributionKind::truncated_normal && std::isnan(d.quantile(0.5)))
      throw InputError(location(source, item_line, d.name) + "truncation leaves no probability");
    inputs.push_back(std::move(d));
  }
  return inputs;
}

}  // namespace

const char* distribution_name(DistributionKind kind) {
  switch (kind) {
    case DistributionKind::normal:
      return "normal";
    case DistributionKind::truncated_normal:
      return "truncated_normal";
    case DistributionKind::uniform:
      return "uniform";
    case DistributionKind::lognormal:
      return "lognormal";
  }
  return "?";
}

double InputDistribution::quantile(double p) const {
  const boost::math::normal standard;
  switch (kind) {
    case DistributionKind::normal:
      return mean + sd * boost::math::quantile(standard, p);
    case DistributionKind::uniform:
      return low + p * (high - low);
    case DistributionKind::truncated_normal: {
      // Inverse CDF of the normal restricted to [low, high], in whichever tail keeps precision.
      const double a = (low - mean) / sd, b = (high - mean) / sd;
      if (a > 0) {  // both bounds above the mean: work with upper-tail probabilities
        const double qa = boost::math::cdf(boost::math::complement(standard, a));
        const double qb = boost::math::cdf(boost::math::complement(standard, b));
        const double q = qa - p * (qa - qb);
        return std::clamp(mean + sd * boost::math::quantile(boost::math::complement(standard, q)),
                          low, high);
      }
      const double pa = boost::math::cdf(standard, a), pb = boost::math::cdf(standard, b);
      if (!(pb > pa)) return std::nan("");
      return std::clamp(mean + sd * boost::math::quantile(standard, pa + p * (pb - pa)), low, high);
    }
    case DistributionKind::lognormal: {
      const double sigma2 = std::log1p(sd * sd / (mean * mean));
      const boost::math::lognormal lognormal(std::log(mean) - 0.5 * sigma2, std::sqrt(sigma2));
      return boost::math::quantile(lognormal, p);
    }
  }
  return std::nan("");
}

std::vector<InputDistribution> parse_input_distributions(const std::string& yaml_text,
                                                         const std::string& source) {
  return distributions_from_yaml(YamlDocument::parse(yaml_text, source).root().raw(), source);
}

std::vector<InputDistribution> read_input_distributions(const std::string& path) {
  return distributions_from_yaml(YamlDocument::load(path).root().raw(), path);
}

Eigen::MatrixXd sample_inputs(const std::vector<InputDistribution>& inputs, std::size_t samples,
                              std::uint64_t seed, unsigned threads) {
  Eigen::MatrixXd out(static_cast<Eigen::Index>(samples), static_cast<Eigen::Index>(inputs.size()));
  parallel_for(samples, threads, [&](std::size_t i) {
    std::mt19937_64 engine = random_stream(seed, i);
    for (std::size_t j = 0; j < inputs.size(); ++j)
      out(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          inputs[j].quantile(uniform_open01(engine));
  });
  return out;
}

}  // namespace jointload::stats
