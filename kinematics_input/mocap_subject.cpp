#include "kinematics_input/mocap_subject.hpp"

#include <algorithm>
#include <array>
#include <set>

#include <yaml-cpp/yaml.h>

#include "common/error.hpp"
#include "common/table.hpp"
#include "common/yaml_reader.hpp"
#include "kinematics_input/rigid_fit.hpp"

namespace jointload::kin {
namespace {

// Reads one YAML mapping: every key read is recorded, and finish() rejects the others, so a
// misspelt key is an error rather than silently ignored. (The lead's checked reader can take this
// over: all keys of the subject are read in parse_mocap_subject below.)
class MapReader {
 public:
  MapReader(const std::string& source, const YAML::Node& node, std::string path)
      : source_(source), node_(node), path_(std::move(path)) {
    if (!node_.IsMap()) fail(path_, node_, "expected a mapping of keys");
  }

  [[noreturn]] void fail(const std::string& field, const YAML::Node& node,
                         const std::string& what) const {
    const long line =
        (node.IsDefined() && node.Mark().line >= 0) ? node.Mark().line + 1 : line_of(node_);
    throw InputError(location(source_, line, field) + what);
  }
  std::string field(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }

  // The value of `key`, or an undefined node when absent or null.
  YAML::Node optional(const std::string& key) {
    read_.insert(key);
    const YAML::Node n = node_[key];
    return present(n) ? n : YAML::Node(YAML::NodeType::Undefined);
  }
  static bool present(const YAML::Node& n) { return n.IsDefined() && !n.IsNull(); }
  YAML::Node require(const std::string& key) {
    const YAML::Node n = optional(key);
    if (!present(n)) fail(field(key), node_, "missing");
    return n;
  }
  bool has(const std::string& key) { return present(optional(key)); }

  std::string text(const std::string& key) {
    const YAML::Node n = require(key);
    if (!n.IsScalar()) fail(field(key), n, "expected a text value");
    return n.as<std::string>();
  }
  std::string optional_text(const std::string& key) { return has(key) ? text(key) : ""; }
  double number(const std::string& key) {
    const YAML::Node n = require(key);
    double v = 0.0;
    if (!n.IsScalar() || !parse_double(n.as<std::string>(), v))
      fail(field(key), n, "expected a finite number");
    return v;
  }
  double positive(const std::string& key) {
    const double v = number(key);
    if (!(v > 0.0)) fail(field(key), node_[key], "must be positive");
    return v;
  }
  std::optional<double> optional_positive(const std::string& key) {
    if (!has(key)) return std::nullopt;
    return positive(key);
  }
  std::vector<std::string> names(const std::string& key, std::size_t min_count) {
    const YAML::Node n = require(key);
    if (!n.IsSequence()) fail(field(key), n, "expected a list of marker names");
    std::vector<std::string> out;
    for (const YAML::Node& item : n) {
      if (!item.IsScalar() || item.as<std::string>().empty())
        fail(field(key), item, "expected a marker name");
      const std::string name = item.as<std::string>();
      if (std::find(out.begin(), out.end(), name) != out.end())
        fail(field(key), item, "marker '" + name + "' listed twice");
      out.push_back(name);
    }
    if (out.size() < min_count)
      fail(field(key), n, "needs at least " + std::to_string(min_count) + " markers");
    return out;
  }

  void finish() const {
    for (const auto& kv : node_) {
      const std::string key = kv.first.as<std::string>();
      if (read_.count(key)) continue;
      const std::string near =
          closest_name(key, std::vector<std::string>(read_.begin(), read_.end()));
      fail(field(key), kv.first,
           near.empty() ? "unknown key (see kinematics_input/mocap_subject.hpp)"
                        : "unknown key (did you mean '" + near + "'?)");
    }
  }
  const std::string& source() const { return source_; }

 private:
  static long line_of(const YAML::Node& n) {
    return (n.IsDefined() && n.Mark().line >= 0) ? n.Mark().line + 1 : 0;
  }
  const std::string& source_;
  const YAML::Node node_;
  std::string path_;
  std::set<std::string> read_;
};

template <typename Enum, std::size_t N>
Enum choice(MapReader& in, const std::string& key,
            const std::array<std::pair<const char*, Enum>, N>& options) {
  const YAML::Node node = in.require(key);
  const std::string value = in.text(key);
  std::string list;
  for (const auto& [name, e] : options) {
    if (value == name) return e;
    list += (list.empty() ? "" : " | ") + std::string(name);
  }
  in.fail(in.field(key), node, "'" + value + "' is not one of " + list);
}

LegMarkers read_leg(MapReader& parent, const std::string& key) {
  LegMarkers leg;
  if (!parent.has(key)) return leg;
  MapReader in(parent.source(), parent.require(key), key);
  leg.present = true;
  leg.thigh = in.names("thigh", 3);
  leg.shank = in.names("shank", 3);
  leg.foot = in.names("foot", 3);
  if (leg.foot.size() > kMaxClusterMarkers || leg.thigh.size() > kMaxClusterMarkers ||
      leg.shank.size() > kMaxClusterMarkers)
    in.fail(key, YAML::Node(),
            "a cluster has more than " + std::to_string(kMaxClusterMarkers) + " markers");
  leg.heel = in.text("heel");
  leg.toe = in.text("toe");
  for (const std::string* m : {&leg.heel, &leg.toe})
    if (std::find(leg.foot.begin(), leg.foot.end(), *m) == leg.foot.end())
      in.fail(in.field(m == &leg.heel ? "heel" : "toe"), YAML::Node(),
              "'" + *m + "' is not one of the foot markers");
  if (in.has("foot_plane")) {
    leg.foot_plane = in.names("foot_plane", 3);
    if (leg.foot_plane.size() != 3)
      in.fail(in.field("foot_plane"), YAML::Node(), "needs exactly 3 markers");
    for (const std::string& m : leg.foot_plane)
      if (std::find(leg.foot.begin(), leg.foot.end(), m) == leg.foot.end())
        in.fail(in.field("foot_plane"), YAML::Node(), "'" + m + "' is not one of the foot markers");
  }
  leg.patella = in.optional_text("patella");
  in.finish();
  return leg;
}

}  // namespace

const char* to_string(Sex sex) { return sex == Sex::Male ? "male" : "female"; }
const char* to_string(HipMethod m) { return m == HipMethod::Harrington ? "harrington" : "score"; }
const char* to_string(AnkleMethod m) { return m == AnkleMethod::Sara ? "sara" : "score"; }
const char* to_string(KneePlacement p) {
  return p == KneePlacement::Patella ? "patella" : "hip_projection";
}
const char* to_string(AnklePlacement p) {
  return p == AnklePlacement::FootPlane ? "foot_plane" : "knee_projection";
}

MocapSubject parse_mocap_subject(const std::string& yaml_text, const std::string& source) {
  const YAML::Node root = YamlDocument::parse(yaml_text, source).root().raw();
  MapReader in(source, root, "");
  MocapSubject s;
  s.source_file = source;
  s.name = in.text("name");
  s.mass_kg = in.positive("mass_kg");
  s.height_m = in.positive("height_m");
  s.sex =
      choice(in, "sex", std::array{std::pair{"male", Sex::Male}, std::pair{"female", Sex::Female}});
  s.side = choice(in, "side",
                  std::array{std::pair{"right", Side::Right}, std::pair{"left", Side::Left}});

  {
    MapReader p(source, in.require("pelvis"), "pelvis");
    s.pelvis.right_asis = p.text("right_asis");
    s.pelvis.left_asis = p.text("left_asis");
    s.pelvis.right_psis = p.text("right_psis");
    s.pelvis.left_psis = p.text("left_psis");
    if (p.has("cluster")) {
      s.pelvis.cluster = p.names("cluster", 3);
      if (s.pelvis.cluster.size() > kMaxClusterMarkers)
        p.fail("pelvis.cluster", YAML::Node(),
               "more than " + std::to_string(kMaxClusterMarkers) + " markers");
      for (const std::string* m :
           {&s.pelvis.right_asis, &s.pelvis.left_asis, &s.pelvis.right_psis, &s.pelvis.left_psis})
        if (std::find(s.pelvis.cluster.begin(), s.pelvis.cluster.end(), *m) ==
            s.pelvis.cluster.end())
          p.fail("pelvis.cluster", YAML::Node(), "must include the landmark '" + *m + "'");
    } else {
      s.pelvis.cluster = {s.pelvis.right_asis, s.pelvis.left_asis, s.pelvis.right_psis,
                          s.pelvis.left_psis};
    }
    p.finish();
  }

  s.right = read_leg(in, "right");
  s.left = read_leg(in, "left");
  if (!s.leg(s.side).present)
    in.fail(s.side == Side::Right ? "right" : "left", YAML::Node(),
            "missing: the markers of the leg of interest (side: " + std::string(to_string(s.side)) +
                ")");

  {
    MapReader h(source, in.require("hip_centre"), "hip_centre");
    s.hip_method = choice(h, "method",
                          std::array{std::pair{"harrington", HipMethod::Harrington},
                                     std::pair{"score", HipMethod::Score}});
    if (h.has("leg_length_m")) {
      if (s.hip_method != HipMethod::Harrington)
        h.fail("hip_centre.leg_length_m", YAML::Node(), "only the harrington method uses it");
      s.leg_length_m = h.positive("leg_length_m");
    }
    h.finish();
  }
  {
    MapReader k(source, in.require("knee_centre"), "knee_centre");
    choice(k, "method", std::array{std::pair{"sara", 0}});
    const YAML::Node list = k.require("placement");
    if (!list.IsSequence() || list.size() == 0)
      k.fail("knee_centre.placement", list, "expected a list of rules: patella, hip_projection");
    for (const YAML::Node& item : list) {
      const std::string v = item.IsScalar() ? item.as<std::string>() : "";
      if (v == "patella")
        s.knee_placement.push_back(KneePlacement::Patella);
      else if (v == "hip_projection")
        s.knee_placement.push_back(KneePlacement::HipProjection);
      else
        k.fail("knee_centre.placement", item, "'" + v + "' is not patella | hip_projection");
    }
    k.finish();
  }
  {
    MapReader a(source, in.require("ankle_centre"), "ankle_centre");
    s.ankle_method = choice(
        a, "method",
        std::array{std::pair{"sara", AnkleMethod::Sara}, std::pair{"score", AnkleMethod::Score}});
    if (s.ankle_method == AnkleMethod::Sara) {
      const YAML::Node list = a.require("placement");
      if (!list.IsSequence() || list.size() == 0)
        a.fail("ankle_centre.placement", list,
               "expected a list of rules: foot_plane, knee_projection");
      for (const YAML::Node& item : list) {
        const std::string v = item.IsScalar() ? item.as<std::string>() : "";
        if (v == "foot_plane") {
          if (s.leg(s.side).foot_plane.empty())
            a.fail("ankle_centre.placement", item, "foot_plane needs the leg's foot_plane markers");
          s.ankle_placement.push_back(AnklePlacement::FootPlane);
        } else if (v == "knee_projection") {
          s.ankle_placement.push_back(AnklePlacement::KneeProjection);
        } else {
          a.fail("ankle_centre.placement", item, "'" + v + "' is not foot_plane | knee_projection");
        }
      }
    } else if (a.has("placement")) {
      a.fail("ankle_centre.placement", YAML::Node(), "only the sara method is placed on an axis");
    }
    a.finish();
  }

  if (in.has("reference_shape")) {
    const YAML::Node n = in.require("reference_shape");
    const std::string v = n.IsScalar() ? n.as<std::string>() : "";
    double frame = 0.0;
    if (v == "mean") {
      s.reference_frame = -1;
    } else if (parse_double(v, frame) && frame >= 0.0 && frame == static_cast<int>(frame)) {
      s.reference_frame = static_cast<int>(frame);
    } else {
      in.fail("reference_shape", n, "expected mean or a frame number (0-based)");
    }
  }

  if (in.has("force_plates")) {
    const YAML::Node plates = in.require("force_plates");
    if (!plates.IsMap())
      in.fail("force_plates", plates, "expected {FP1: left | right | none, ...}");
    for (const auto& kv : plates) {
      const std::string plate = kv.first.as<std::string>();
      const std::string v = kv.second.IsScalar() ? kv.second.as<std::string>() : "";
      PlateAssignment a{plate, std::nullopt};
      if (v == "right")
        a.foot = Side::Right;
      else if (v == "left")
        a.foot = Side::Left;
      else if (v != "none")
        in.fail("force_plates." + plate, kv.second, "'" + v + "' is not left | right | none");
      s.force_plates.push_back(a);
    }
  }

  if (in.has("conditioning")) {
    MapReader c(source, in.require("conditioning"), "conditioning");
    s.marker_cutoff_hz = c.optional_positive("marker_cutoff_hz");
    s.force_cutoff_hz = c.optional_positive("force_cutoff_hz");
    s.force_threshold_N = c.optional_positive("force_threshold_N");
    s.max_gap_s = c.optional_positive("max_gap_s");
    c.finish();
  }

  if (in.has("vertical_axis"))
    s.vertical_axis = choice(in, "vertical_axis",
                             std::array{std::pair{"x", 0}, std::pair{"y", 1}, std::pair{"z", 2}});
  s.provenance = in.optional_text("provenance");
  in.finish();
  return s;
}

MocapSubject read_mocap_subject(const std::string& path) {
  return parse_mocap_subject(read_text_file(path), path);
}

int find_marker(const MarkerTrajectories& trial, const std::string& name) {
  const int exact = trial.index(name);
  if (exact >= 0) return exact;
  int found = -1;
  const std::string suffix = ":" + name;
  for (std::size_t i = 0; i < trial.names.size(); ++i) {
    const std::string& label = trial.names[i];
    if (label.size() > suffix.size() &&
        label.compare(label.size() - suffix.size(), suffix.size(), suffix) == 0) {
      if (found >= 0) return -1;  // ambiguous
      found = static_cast<int>(i);
    }
  }
  return found;
}

}  // namespace jointload::kin
