#include "model/compile.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "common/error.hpp"
#include "common/output.hpp"
#include "common/table.hpp"
#include "model/builtin_elements.hpp"
#include "model/ligament_set.hpp"
#include "model/segment_inertia.hpp"

namespace jointload::model {
namespace fs = std::filesystem;
namespace {

// Scalar expressions: numbers, $references, + - * / and parentheses (recursive descent).
class Expression {
 public:
  Expression(const std::string& text, const YamlNode& where,
             const std::function<double(const std::string&)>& reference)
      : text_(text), where_(where), reference_(reference) {}

  double evaluate() {
    const double value = sum();
    skip_space();
    if (at_ < text_.size()) fail("unexpected '" + text_.substr(at_) + "'");
    return value;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    where_.fail("in '" + text_ + "': " + what);
  }
  void skip_space() {
    while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_]))) ++at_;
  }
  bool accept(char c) {
    skip_space();
    if (at_ < text_.size() && text_[at_] == c) {
      ++at_;
      return true;
    }
    return false;
  }
  double sum() {
    double value = product();
    for (;;) {
      if (accept('+'))
        value += product();
      else if (accept('-'))
        value -= product();
      else
        return value;
    }
  }
  double product() {
    double value = factor();
    for (;;) {
      if (accept('*')) {
        value *= factor();
      } else if (accept('/')) {
        const double divisor = factor();
        if (divisor == 0.0) fail("division by zero");
        value /= divisor;
      } else {
        return value;
      }
    }
  }
  double factor() {
    if (accept('-')) return -factor();
    if (accept('+')) return factor();
    if (accept('(')) {
      const double value = sum();
      if (!accept(')')) fail("missing ')'");
      return value;
    }
    skip_space();
    if (accept('$')) {
      const std::size_t start = at_;
      while (at_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[at_])) ||
                                    text_[at_] == '_' || text_[at_] == '.'))
        ++at_;
      if (at_ == start) fail("'$' without a parameter name");
      return reference_(text_.substr(start, at_ - start));
    }
    const std::size_t start = at_;
    while (at_ < text_.size() && (std::isdigit(static_cast<unsigned char>(text_[at_])) ||
                                  text_[at_] == '.' || text_[at_] == 'e' || text_[at_] == 'E' ||
                                  ((text_[at_] == '-' || text_[at_] == '+') && at_ > start &&
                                   (text_[at_ - 1] == 'e' || text_[at_ - 1] == 'E'))))
      ++at_;
    double value = 0.0;
    if (at_ == start || !parse_double(text_.substr(start, at_ - start), value))
      fail("expected a number or a $parameter");
    return value;
  }

  std::string text_;
  const YamlNode& where_;
  const std::function<double(const std::string&)>& reference_;
  std::size_t at_ = 0;
};

std::string trimmed(std::string text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.erase(0, 1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
  return text;
}

// "a.b.c" under the parameters (each step marks its key known).
YamlNode parameter_at(const YamlNode& parameters, const std::string& path, const YamlNode& where) {
  YamlNode node = parameters;
  std::size_t from = 0;
  while (from <= path.size()) {
    const std::size_t dot = path.find('.', from);
    const std::string key = path.substr(from, dot == std::string::npos ? dot : dot - from);
    if (key.empty()) where.fail("'$" + path + "' is not a parameter path");
    if (!node.has(key))
      where.fail("'$" + path + "': the parameters (" + node.where() + "...) have no '" + key + "'");
    node = node.child(key);
    if (dot == std::string::npos) break;
    from = dot + 1;
  }
  return node;
}

}  // namespace

// ElementRegistry ----------------------------------------------------------------------------

ElementRegistry::ElementRegistry() { add_builtin_elements(*this); }

void ElementRegistry::add(const std::string& type, ElementFactory factory) {
  factories_[type] = std::move(factory);
}

const ElementFactory* ElementRegistry::find(const std::string& type) const {
  const auto it = factories_.find(type);
  return it == factories_.end() ? nullptr : &it->second;
}

std::vector<std::string> ElementRegistry::types() const {
  std::vector<std::string> out;
  for (const auto& entry : factories_) out.push_back(entry.first);
  return out;
}

// Builder ----------------------------------------------------------------------------------

Builder::Builder(Model& model, std::optional<YamlNode> parameters, const CompileOptions& options)
    : model_(model), parameters_(std::move(parameters)), options_(options) {}

bool Builder::is_reference(const YamlNode& node) const {
  return node.is_scalar() && trimmed(node.text()).rfind('$', 0) == 0 &&
         trimmed(node.text()).find_first_of("+-*/() ", 1) == std::string::npos;
}

YamlNode Builder::reference(const YamlNode& node) const {
  if (!is_reference(node)) node.fail("expected a parameter reference '$path'");
  if (!parameters_) node.fail("refers to a parameter, but the model has no 'parameters:' file");
  return parameter_at(*parameters_, trimmed(node.text()).substr(1), node);
}

double Builder::number(const YamlNode& node) const {
  if (is_reference(node)) return reference(node).number();  // errors at the parameter's line
  if (!node.is_scalar()) node.fail("expected a number");
  double value = 0.0;
  if (parse_double(node.text(), value)) return value;
  const std::function<double(const std::string&)> lookup = [&](const std::string& path) {
    if (!parameters_) node.fail("refers to $" + path + ", but the model has no 'parameters:' file");
    return parameter_at(*parameters_, path, node).number();
  };
  const double result = Expression(node.text(), node, lookup).evaluate();
  if (!std::isfinite(result)) node.fail("'" + node.text() + "' is not finite");
  return result;
}

double Builder::positive(const YamlNode& node) const {
  const double value = number(node);
  if (!(value > 0.0)) (is_reference(node) ? reference(node) : node).fail("must be > 0");
  return value;
}

Eigen::Vector3d Builder::vector3(const YamlNode& node) const {
  if (is_reference(node)) return reference(node).vector3();
  if (!node.is_sequence() || node.size() != 3) node.fail("expected [x, y, z]");
  return Eigen::Vector3d(number(node.at(0)), number(node.at(1)), number(node.at(2)));
}

kane::BodyId Builder::body(const YamlNode& name) const {
  const std::string text = name.text();
  if (text == "ground" || text == "N") return kane::kGround;
  for (int b = 0; b < model_.kane.body_count(); ++b)
    if (model_.kane.body(kane::BodyId{b}).name == text) return kane::BodyId{b};
  std::vector<std::string> names = {"ground"};
  for (int b = 0; b < model_.kane.body_count(); ++b)
    names.push_back(model_.kane.body(kane::BodyId{b}).name);
  const std::string near = closest_name(text, names);
  name.fail("no body '" + text + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
}

kane::PointId Builder::point(const YamlNode& name) const {
  const std::string text = name.text();
  std::vector<std::string> names;
  for (int p = 0; p < model_.kane.point_count(); ++p) {
    if (model_.kane.point(kane::PointId{p}).name == text) return kane::PointId{p};
    names.push_back(model_.kane.point(kane::PointId{p}).name);
  }
  const std::string near = closest_name(text, names);
  name.fail("no point '" + text + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
}

kane::LoadId Builder::load(const YamlNode& name) const {
  const std::string text = name.text();
  std::vector<std::string> names;
  for (int l = 0; l < model_.kane.load_count(); ++l) {
    const kane::Load& load = model_.kane.load(kane::LoadId{l});
    if (load.magnitude == kane::Magnitude::Unknown) continue;
    if (load.name == text) return kane::LoadId{l};
    names.push_back(load.name);
  }
  const std::string near = closest_name(text, names);
  name.fail("no known or dependent load '" + text + "'" +
            (near.empty() ? "" : " (did you mean '" + near + "'?)"));
}

kane::UnknownId Builder::unknown(const YamlNode& name) const {
  const std::string text = name.text();
  std::vector<std::string> names;
  for (int u = 0; u < model_.kane.unknown_count(); ++u) {
    if (model_.kane.unknown_name(kane::UnknownId{u}) == text) return kane::UnknownId{u};
    names.push_back(model_.kane.unknown_name(kane::UnknownId{u}));
  }
  const std::string near = closest_name(text, names);
  name.fail("no unknown '" + text + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
}

kane::Axis Builder::axis(const YamlNode& node) const {
  if (node.is_sequence()) {
    const Eigen::Vector3d v = vector3(node);
    if (!(v.norm() > 0.0)) node.fail("the axis must not be zero");
    return kane::ground_axis(v);
  }
  std::string text = trimmed(node.text());
  double sign = 1.0;
  if (!text.empty() && (text[0] == '-' || text[0] == '+')) {
    sign = text[0] == '-' ? -1.0 : 1.0;
    text.erase(0, 1);
  }
  kane::BodyId frame = kane::kGround;
  char digit = 0;
  if (text.size() == 2 && text[0] == 'N') {
    digit = text[1];
  } else {
    const std::size_t dot = text.rfind('.');
    if (dot == std::string::npos || dot + 2 != text.size())
      node.fail("'" + node.text() + "' is not an axis (N1, -N2, BODY.3 or [x, y, z])");
    digit = text[dot + 1];
    const std::string body_name = text.substr(0, dot);
    if (body_name != "ground" && body_name != "N") {
      bool found = false;
      for (int b = 0; b < model_.kane.body_count(); ++b)
        if (model_.kane.body(kane::BodyId{b}).name == body_name) {
          frame = kane::BodyId{b};
          found = true;
        }
      if (!found) node.fail("'" + node.text() + "': no body '" + body_name + "'");
    }
  }
  if (digit < '1' || digit > '3') node.fail("'" + node.text() + "' is not an axis (1, 2 or 3)");
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  v[digit - '1'] = sign;
  return kane::Axis{frame, v};
}

int Builder::quantity(const YamlNode& name) const {
  const std::string text = name.text();
  const int slot = model_.quantities.find(text);
  if (slot >= 0) return slot;
  const std::string near = closest_name(text, model_.quantities.names());
  name.fail("no quantity '" + text + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
}

int Builder::required_quantity(const YamlNode& where, const std::string& name) const {
  const int slot = model_.quantities.find(name);
  if (slot < 0) where.fail("needs the quantity '" + name + "', which no earlier element provides");
  return slot;
}

const InputQuantity& Builder::provide_input(const YamlNode& name) {
  const std::string text = name.text();
  for (InputQuantity& input : model_.inputs)
    if (input.name == text) {
      if (!input.provided_by.empty())
        name.fail("input '" + text + "' is already provided by " + input.provided_by);
      input.provided_by = name.where();
      return input;
    }
  std::vector<std::string> names;
  for (const InputQuantity& input : model_.inputs) names.push_back(input.name);
  const std::string near = closest_name(text, names);
  name.fail("no input '" + text + "' (inputs come from known_loads)" +
            (near.empty() ? "" : " (did you mean '" + near + "'?)"));
}

const InputQuantity& Builder::provide_input_from(const std::string& name,
                                                 const std::string& provider) {
  for (InputQuantity& input : model_.inputs)
    if (input.name == name) {
      if (!input.provided_by.empty())
        throw InputError(location(provider) + "input '" + name + "' is already provided by " +
                         input.provided_by);
      input.provided_by = provider;
      return input;
    }
  throw std::invalid_argument("no input '" + name + "'");
}

void Builder::set_body_origin(kane::BodyId body, const Eigen::Vector3d& mass_centre_from_origin) {
  const std::size_t b = static_cast<std::size_t>(body.index);
  if (mass_centre_from_origin_.size() <= b) mass_centre_from_origin_.resize(b + 1);
  mass_centre_from_origin_[b] = mass_centre_from_origin;
}

Eigen::Vector3d Builder::from_origin_to_mass_centre(kane::BodyId body) const {
  if (body == kane::kGround) return Eigen::Vector3d::Zero();
  return mass_centre_from_origin_.at(static_cast<std::size_t>(body.index));
}

// Model / Data -------------------------------------------------------------------------------

int Model::slot(const std::string& quantity) const {
  const int s = quantities.find(quantity);
  if (s < 0) throw std::invalid_argument("model '" + name + "' has no quantity '" + quantity + "'");
  return s;
}

const InputQuantity* Model::input(const std::string& input_name) const {
  for (const InputQuantity& i : inputs)
    if (i.name == input_name) return &i;
  return nullptr;
}

Data::Data(const Model& model)
    : kane(model.kane),
      quantities(static_cast<std::size_t>(model.quantities.size()), 0.0),
      row(model.schema.columns.size(), 0.0) {}

double Data::quantity(const Model& model, const std::string& name) const {
  return quantity(model.slot(name));
}

// Compilation --------------------------------------------------------------------------------
namespace {

// Copies every input quantity of a known load into its kane load.
class KnownLoadInputs : public FrameElement {
 public:
  struct Entry {
    kane::LoadId load;
    int first_slot;
    kane::BodyId frame;
  };
  explicit KnownLoadInputs(std::vector<Entry> entries) : entries_(std::move(entries)) {}
  bool before_solve(const Model& model, Data& data, double /*t*/) const override {
    for (const Entry& e : entries_) {
      const Eigen::Vector3d value(data.quantity(e.first_slot), data.quantity(e.first_slot + 1),
                                  data.quantity(e.first_slot + 2));
      kane::set_known_load(model.kane, data.kane, e.load, value, e.frame);
    }
    return true;
  }

 private:
  std::vector<Entry> entries_;
};

Eigen::Matrix3d read_inertia(const YamlNode& node, double mass, const Builder& b) {
  if (node.is_map()) {
    const YamlNode frustum_node = node.child("frustum");
    const YamlNode f = b.is_reference(frustum_node) ? b.reference(frustum_node) : frustum_node;
    Frustum frustum;
    frustum.proximal_circumference_m = f.positive("proximal_circumference_m");
    frustum.distal_circumference_m = f.positive("distal_circumference_m");
    frustum.length_m = f.positive("length_m");
    return frustum_central_inertia(mass, frustum);
  }
  if (!node.is_sequence()) node.fail("expected [Ixx, Iyy, Izz], a 3x3 list or {frustum: ...}");
  if (node.size() == 3 && node.at(0).is_scalar()) {
    const Eigen::Vector3d d = b.vector3(node);
    if (!(d.minCoeff() >= 0.0)) node.fail("principal moments must be >= 0");
    return d.asDiagonal();
  }
  if (node.size() != 3) node.fail("expected 3 rows");
  Eigen::Matrix3d inertia;
  for (int i = 0; i < 3; ++i) inertia.row(i) = b.vector3(node.at(static_cast<std::size_t>(i)));
  if (!(inertia - inertia.transpose()).isZero(1e-12 * (1.0 + inertia.norm())))
    node.fail("the inertia matrix must be symmetric");
  return inertia;
}

}  // namespace

void read_bodies(const YamlNode& root, Builder& b) {
  for (const auto& [name, body] : root.child("bodies").entries()) {
    const double mass = b.positive(body.child("mass_kg"));
    Eigen::Vector3d mass_centre = Eigen::Vector3d::Zero();
    if (const auto mc = body.optional("mass_centre_m")) {
      if (mc->is_map()) {
        const Eigen::Vector3d along = b.vector3(mc->child("along"));
        if (!(along.norm() > 0.0)) mc->child("along").fail("must not be zero");
        mass_centre = b.number(mc->child("distance_m")) * along.normalized();
      } else {
        mass_centre = b.vector3(*mc);
      }
    }
    const Eigen::Matrix3d inertia = read_inertia(body.child("inertia_kg_m2"), mass, b);
    // A parameter like mass_kg: 1e308 overflows the inertia computed from it (found by fuzzing).
    if (!inertia.allFinite())
      body.child("inertia_kg_m2")
          .fail("is not finite (from mass_kg = " + format_number(mass) + ")");
    if (b.kane().body_count() >= kane::kMaxBodies)
      body.fail("at most " + std::to_string(kane::kMaxBodies) + " bodies are supported");
    const std::string& body_name = name;  // a structured binding: lambdas capture it from C++20
    const kane::BodyId id =
        at_entry(body, [&] { return b.kane().add_body(body_name, mass, inertia); });
    b.set_body_origin(id, mass_centre);
  }
}

void read_points(const YamlNode& root, Builder& b) {
  const auto points = root.optional("points");
  if (!points) return;
  for (const auto& [name, point] : points->entries()) {
    const kane::BodyId body = b.body(point.child("body"));
    const Eigen::Vector3d at = b.vector3(point.child("at_m"));
    const std::string& point_name = name;  // a structured binding (see read_bodies)
    at_entry(point, [&] {
      b.kane().add_point(point_name, body, at - b.from_origin_to_mass_centre(body));
    });
  }
}

namespace {

void read_speeds(const YamlNode& root, Builder& b) {
  for (const YamlNode& speed : root.child("speeds").items()) {
    const std::string name = speed.text("name");
    if (b.kane().speed_count() >= kane::kMaxSpeeds)
      speed.fail("at most " + std::to_string(kane::kMaxSpeeds) + " speeds are supported");
    const bool rotate = speed.has("rotate");
    if (rotate == speed.has("translate")) speed.fail("give one of 'rotate' and 'translate'");
    const YamlNode bodies_node = speed.child(rotate ? "rotate" : "translate");
    std::vector<kane::BodyId> bodies;
    for (const YamlNode& body : bodies_node.items()) {
      const kane::BodyId id = b.body(body);
      if (id == kane::kGround) body.fail("ground cannot move");
      bodies.push_back(id);
    }
    if (bodies.empty()) bodies_node.fail("name at least one body");
    at_entry(speed, [&] {
      if (rotate)
        b.kane().add_rotation_speed(name, bodies, b.axis(speed.child("about")),
                                    b.point(speed.child("through")));
      else
        b.kane().add_translation_speed(name, bodies, b.axis(speed.child("along")));
    });
  }
}

// The body a load acts on: `force: BODY` or `torque: BODY`.
struct LoadTarget {
  kane::LoadKind kind;
  kane::BodyId on;
  kane::BodyId reaction_on;
};

LoadTarget load_target(const YamlNode& spec, const Builder& b) {
  const bool force = spec.has("force");
  if (force == spec.has("torque")) spec.fail("give one of 'force: BODY' and 'torque: BODY'");
  LoadTarget t;
  t.kind = force ? kane::LoadKind::Force : kane::LoadKind::Torque;
  t.on = b.body(spec.child(force ? "force" : "torque"));
  if (t.on == kane::kGround) spec.fail("a load acts on a moving body, not on ground");
  t.reaction_on = spec.has("reaction_on") ? b.body(spec.child("reaction_on")) : kane::kGround;
  return t;
}

void read_unknowns(const YamlNode& root, Builder& b) {
  for (const YamlNode& spec : root.child("unknowns").items()) {
    const std::string name = spec.text("name");
    const LoadTarget t = load_target(spec, b);
    if (b.kane().unknown_count() >= kane::kMaxUnknowns)
      spec.fail("at most " + std::to_string(kane::kMaxUnknowns) + " unknowns are supported");
    at_entry(spec, [&] {
      if (t.kind == kane::LoadKind::Force)
        b.kane().add_unknown_force(name, t.on, b.point(spec.child("at")),
                                   b.axis(spec.child("along")), t.reaction_on);
      else
        b.kane().add_unknown_torque(name, t.on, b.axis(spec.child("about")), t.reaction_on);
    });
    spec.has("meaning");  // free text for readers of the file
    b.model().unknown_slot.push_back(b.model().quantities.add(
        name, t.kind == kane::LoadKind::Force ? Dimension::Force : Dimension::Torque));
  }
}

std::vector<KnownLoadInputs::Entry> read_known_loads(const YamlNode& root, Builder& b) {
  std::vector<KnownLoadInputs::Entry> entries;
  const auto loads = root.optional("known_loads");
  if (!loads) return entries;
  for (const YamlNode& spec : loads->items()) {
    const std::string name = spec.text("name");
    const LoadTarget t = load_target(spec, b);
    const kane::BodyId frame = spec.has("frame") ? b.body(spec.child("frame")) : kane::kGround;
    const kane::LoadId id = at_entry(spec, [&] {
      return t.kind == kane::LoadKind::Force
                 ? b.kane().add_known_force(name, t.on, b.point(spec.child("at")), t.reaction_on,
                                            frame)
                 : b.kane().add_known_torque(name, t.on, t.reaction_on, frame);
    });
    const std::string input = spec.text("input");
    const Dimension dimension =
        t.kind == kane::LoadKind::Force ? Dimension::Force : Dimension::Torque;
    const InputQuantity* existing = b.model().input(input);
    int slot = 0;
    if (existing) {
      if (existing->frame != frame || existing->dimension != dimension)
        spec.child("input").fail("input '" + input + "' is used with another frame or kind");
      slot = existing->first_slot;
    } else {
      slot = b.model().quantities.add_vector(input, dimension);
      b.model().inputs.push_back({input, dimension, slot, true, frame, ""});
    }
    entries.push_back({id, slot, frame});
  }
  return entries;
}

void read_dependent_loads(const YamlNode& root, Builder& b) {
  const auto loads = root.optional("dependent_loads");
  if (!loads) return;
  for (const YamlNode& spec : loads->items()) {
    const std::string name = spec.text("name");
    const LoadTarget t = load_target(spec, b);
    const kane::LoadId id = at_entry(spec, [&] {
      return t.kind == kane::LoadKind::Force
                 ? b.kane().add_dependent_force(name, t.on, b.point(spec.child("at")),
                                                b.axis(spec.child("along")), t.reaction_on)
                 : b.kane().add_dependent_torque(name, t.on, b.axis(spec.child("about")),
                                                 t.reaction_on);
    });
    b.model().dependent_loads.push_back(id);
    b.model().dependent_slot.push_back(b.model().quantities.add(
        name, t.kind == kane::LoadKind::Force ? Dimension::Force : Dimension::Torque));
  }
}

}  // namespace

std::vector<LigamentBundle> read_ligament_bundles(const YamlNode& spec, Builder& b) {
  const YamlNode bundles_node = spec.child("bundles");
  const YamlNode bundles = b.is_reference(bundles_node) ? b.reference(bundles_node) : bundles_node;
  const auto attachment_entries = spec.child("attachments").entries();
  if (attachment_entries.size() != 2)
    spec.child("attachments").fail("expected two entries {BUNDLE_KEY: BODY, BUNDLE_KEY: BODY}");
  const std::string first_key = attachment_entries[0].first;
  const std::string second_key = attachment_entries[1].first;
  const kane::BodyId first_body = b.body(attachment_entries[0].second);
  const kane::BodyId second_body = b.body(attachment_entries[1].second);
  const forces::LigamentLawKind law = spec.child("law").choice<forces::LigamentLawKind>(
      {{"quadratic", forces::LigamentLawKind::kOuttenQuadratic},
       {"engin", forces::LigamentLawKind::kEnginQuadratic},
       {"blankevoort", forces::LigamentLawKind::kBlankevoort}});
  const double toe_strain =
      spec.has("toe_strain") ? b.number(spec.child("toe_strain")) : forces::kBlankevoortToeStrain;
  const double damping =
      spec.has("damping_N_s_per_m") ? b.number(spec.child("damping_N_s_per_m")) : 0.0;
  if (toe_strain < 0.0) spec.child("toe_strain").fail("must be >= 0");
  if (damping < 0.0) spec.child("damping_N_s_per_m").fail("must be >= 0");
  const std::string stiffness_key = spec.text("stiffness");
  const std::string ratio_key = spec.text_or("reference_length_ratio", "");
  const std::string length_key = spec.text_or("reference_length_m", "");
  if (ratio_key.empty() == length_key.empty())
    spec.fail("give one of 'reference_length_ratio' and 'reference_length_m'");
  const std::string group_key = spec.text_or("group", "");
  const std::vector<std::string>& excluded = b.options().excluded_ligament_groups;

  std::vector<LigamentBundle> out;
  for (const auto& [name, bundle] : bundles.entries()) {
    LigamentBundle l;
    l.name = name;
    l.group = group_key.empty() ? "" : bundle.text(group_key);
    if (std::find(excluded.begin(), excluded.end(), l.group) != excluded.end()) {
      // Left out: read its keys anyway so a typo in an excluded bundle is still reported.
      bundle.vector3(first_key);
      bundle.vector3(second_key);
      bundle.number(stiffness_key);
      bundle.number(ratio_key.empty() ? length_key : ratio_key);
      continue;
    }
    l.first_body = first_body;
    l.second_body = second_body;
    l.first_point =
        b.kane().add_point(name + "_" + first_key, first_body,
                           bundle.vector3(first_key) - b.from_origin_to_mass_centre(first_body));
    l.second_point =
        b.kane().add_point(name + "_" + second_key, second_body,
                           bundle.vector3(second_key) - b.from_origin_to_mass_centre(second_body));
    l.stiffness = bundle.non_negative(stiffness_key);
    l.law.kind = law;
    l.law.toe_strain = toe_strain;
    l.law.damping_N_s_per_m = damping;
    if (!ratio_key.empty()) {
      l.reference_length_ratio = bundle.positive(ratio_key);
    } else {
      l.reference_length_m = bundle.positive(length_key);
      set_law_reference(l);
    }
    out.push_back(l);
  }
  return out;
}

namespace {

std::unique_ptr<LigamentSet> read_ligaments(const YamlNode& root, Builder& b) {
  const auto spec = root.optional("ligaments");
  if (!spec) return nullptr;
  std::vector<LigamentBundle> out = read_ligament_bundles(*spec, b);
  for (LigamentBundle& l : out) {
    l.on_second = b.kane().add_known_force(l.name + "_on_" + b.kane().body_name(l.second_body),
                                           l.second_body, l.second_point);
    l.on_first = b.kane().add_known_force(l.name + "_on_" + b.kane().body_name(l.first_body),
                                          l.first_body, l.first_point);
    l.length_slot = b.model().quantities.add(l.name + ".length", Dimension::Length);
    l.strain_slot = b.model().quantities.add(l.name + ".strain", Dimension::None);
    l.force_slot = b.model().quantities.add(l.name + ".force", Dimension::Force);
  }
  return std::make_unique<LigamentSet>(std::move(out));
}

std::unique_ptr<FrameElement> make_element(const YamlNode& spec, const ElementRegistry& registry,
                                           Builder& b) {
  const YamlNode type = spec.child("type");
  const ElementFactory* factory = registry.find(type.text());
  if (!factory) {
    const std::vector<std::string> types = registry.types();
    const std::string near = closest_name(type.text(), types);
    std::string list;
    for (const std::string& t : types) list += (list.empty() ? "" : ", ") + t;
    type.fail("no element type '" + type.text() + "'" +
              (near.empty() ? "" : " (did you mean '" + near + "'?)") +
              (list.empty() ? "" : "; known: " + list));
  }
  return (*factory)(spec, b);
}

// SI -> the output unit, by the quantity's dimension.
double unit_scale(const YamlNode& where, const std::string& unit, Dimension dimension) {
  struct Unit {
    const char* name;
    Dimension dimension;
    double scale;
  };
  static const Unit kUnits[] = {
      {"deg", Dimension::Angle, 180.0 / M_PI},
      {"rad", Dimension::Angle, 1.0},
      {"mm", Dimension::Length, 1e3},
      {"m", Dimension::Length, 1.0},
      {"N", Dimension::Force, 1.0},
      {"Nm", Dimension::Torque, 1.0},
      {"s", Dimension::Time, 1.0},
      {"", Dimension::None, 1.0},
  };
  for (const Unit& u : kUnits)
    if (unit == u.name) {
      // No unit: a ratio or strain, or a time that is not in seconds (a normalised time).
      if (u.dimension != dimension && !(unit.empty() && dimension == Dimension::Time))
        where.fail("unit '" + unit + "' does not fit the quantity");
      return u.scale;
    }
  where.fail("'" + unit + "' is not a unit (deg, rad, mm, m, N, Nm, s or none)");
}

struct OutputSpec {
  OutputColumn column;
  CompiledOutput compiled;
};

OutputSpec read_output(const YamlNode& spec, const std::string& column, const std::string& prefix,
                       const Builder& b) {
  OutputSpec out;
  out.column.name = column;
  out.column.unit = spec.text_or("unit", "");
  out.column.meaning = spec.text_or("meaning", "");
  out.column.frame = spec.text_or("frame", "");
  if (const auto n = spec.optional("normalise"))
    out.column.normalise =
        n->choice<Normalisation>({{"body_weight", Normalisation::BodyWeight},
                                  {"body_weight_metre", Normalisation::BodyWeightMetre},
                                  {"none", Normalisation::None}});
  const bool norm = spec.has("norm");
  if (norm == spec.has("value")) spec.fail("give one of 'value' and 'norm'");
  Dimension dimension = Dimension::None;
  const auto add_term = [&](const YamlNode& node) {
    std::string text = trimmed(node.text());
    double sign = 1.0;
    if (!text.empty() && text[0] == '-') {
      sign = -1.0;
      text = trimmed(text.substr(1));
    }
    const int slot = b.model().quantities.find(prefix + text);
    if (slot < 0) {
      const std::string near = closest_name(prefix + text, b.model().quantities.names());
      node.fail("no quantity '" + prefix + text + "'" +
                (near.empty() ? "" : " (did you mean '" + near + "'?)"));
    }
    dimension = b.model().quantities.dimension(slot);
    out.compiled.slots.push_back(slot);
    out.compiled.signs.push_back(sign);
  };
  if (norm) {
    out.compiled.kind = CompiledOutput::Kind::Norm;
    for (const YamlNode& item : spec.child("norm").items()) add_term(item);
  } else {
    add_term(spec.child("value"));
  }
  out.compiled.scale = unit_scale(spec, out.column.unit, dimension);
  return out;
}

void read_outputs(const YamlNode& root, Model& model, const Builder& b) {
  const auto add = [&](OutputSpec spec, const YamlNode& where) {
    if (model.schema.find(spec.column.name) >= 0)
      where.fail("column '" + spec.column.name + "' is declared twice");
    model.schema.columns.push_back(std::move(spec.column));
    model.outputs.push_back(std::move(spec.compiled));
  };
  const LigamentSet* ligaments = nullptr;
  for (const auto& e : model.elements)
    if (const auto* set = dynamic_cast<const LigamentSet*>(e.get())) ligaments = set;
  if (!root.has("outputs")) {  // default: every unknown, in its own frame
    for (std::size_t k = 0; k < model.unknown_slot.size(); ++k) {
      const kane::Load& load = model.kane.load(model.kane.unknown_load(kane::UnknownId{int(k)}));
      const bool force = load.kind == kane::LoadKind::Force;
      OutputSpec spec;
      spec.column.name = load.name + (force ? "_N" : "_Nm");
      spec.column.unit = force ? "N" : "Nm";
      spec.column.normalise = force ? Normalisation::BodyWeight : Normalisation::BodyWeightMetre;
      spec.column.frame = model.kane.body_name(load.direction.frame);
      spec.column.meaning =
          std::string(force ? "force" : "torque") + " on " + model.kane.body_name(load.on) +
          (load.reaction_on == kane::kGround ? std::string(" (from ground)")
                                             : " by " + model.kane.body_name(load.reaction_on));
      spec.compiled.slots = {model.unknown_slot[k]};
      spec.compiled.signs = {1.0};
      model.schema.columns.push_back(spec.column);
      model.outputs.push_back(spec.compiled);
    }
    return;
  }
  for (const YamlNode& spec : root.child("outputs").items()) {
    if (const auto per = spec.optional("per_ligament")) {
      if (!ligaments) per->fail("the model has no ligaments");
      const std::vector<YamlNode> items = per->items();
      for (const LigamentBundle& bundle : ligaments->bundles())
        for (const YamlNode& item : items)
          add(read_output(item, bundle.name + item.text("suffix"), bundle.name + ".", b), item);
      if (ligaments->bundles().empty())  // still check the items' keys
        for (const YamlNode& item : items) {
          item.text("suffix");
          item.has("value");
          item.has("unit");
          item.has("normalise");
          item.has("meaning");
          item.has("frame");
        }
      continue;
    }
    add(read_output(spec, spec.text("column"), "", b), spec);
  }
}

}  // namespace

void OpenedDescription::check_unknown_keys() const {
  description.check_unknown_keys();
  for (const YamlDocument& doc : parameter_documents) doc.check_unknown_keys();
}

OpenedDescription open_description(const std::string& description_path,
                                   const CompileOptions& options, Model& model) {
  OpenedDescription opened{YamlDocument::load(description_path), {}, std::nullopt};
  const YamlNode root = opened.description.root();
  if (!root.is_map()) root.fail("expected a model description (a YAML map)");
  const std::string format = root.text("format");
  if (format != "jointload-model-1")
    root.child("format").fail("'" + format + "' is not a known format (jointload-model-1)");

  model.source = description_path;
  model.files.push_back(description_path);
  model.name = root.text("name");
  model.title = root.text_or("title", model.name);

  // Parameters: the description's default set, the user's file layered over it.
  std::vector<YamlDocument>& parameter_documents = opened.parameter_documents;
  std::optional<YamlNode>& parameters = opened.parameters;
  if (const auto p = root.optional("parameters")) {
    const fs::path path = (fs::path(description_path).parent_path() / p->text()).lexically_normal();
    parameter_documents.push_back(YamlDocument::load(path.string()));
    parameters = parameter_documents.back().root();
    model.files.push_back(path.string());
  }
  if (!options.parameters_override.empty()) {
    parameter_documents.push_back(YamlDocument::load(options.parameters_override));
    const YamlNode user = parameter_documents.back().root();
    if (!user.is_map() && !user.is_null()) user.fail("expected a YAML map of parameters");
    if (!parameters) root.fail("a parameter file was given, but the model has no 'parameters:'");
    if (user.is_map()) parameters = layered(user, *parameters);
    model.files.push_back(options.parameters_override);
  }

  if (!options.generated_parameters.empty()) {
    parameter_documents.push_back(
        YamlDocument::parse(options.generated_parameters, options.generated_parameters_source));
    const YamlNode generated = parameter_documents.back().root();
    if (!generated.is_map()) generated.fail("expected a YAML map of parameters");
    if (!parameters) root.fail("parameters were generated, but the model has no 'parameters:'");
    parameters = layered(generated, *parameters);
  }
  return opened;
}

Model compile_model(const std::string& description_path, const ElementRegistry& registry,
                    const CompileOptions& options) {
  Model model;
  const OpenedDescription opened = open_description(description_path, options, model);
  const YamlNode root = opened.root();
  const std::optional<YamlNode>& parameters = opened.parameters;
  // The forward side's sections (model/forward_compile.hpp) are read by `jointload simulate`.
  for (const char* key : kForwardOnlySections) root.has(key);

  Builder b(model, parameters, options);
  model.time_slot = model.quantities.add("time", Dimension::Time);
  if (const auto g = root.optional("gravity_m_s2")) model.kane.set_gravity(b.vector3(*g));
  const double reference_time =
      root.has("reference_time") ? b.number(root.child("reference_time")) : 0.0;
  read_bodies(root, b);
  read_points(root, b);
  read_speeds(root, b);
  read_unknowns(root, b);
  std::vector<KnownLoadInputs::Entry> known = read_known_loads(root, b);
  read_dependent_loads(root, b);
  std::unique_ptr<LigamentSet> ligaments = read_ligaments(root, b);

  model.elements.push_back(make_element(root.child("motion"), registry, b));
  if (const auto elements = root.optional("elements"))
    for (const YamlNode& spec : elements->items())
      model.elements.push_back(make_element(spec, registry, b));
  LigamentSet* ligament_element = ligaments.get();
  if (ligaments) model.elements.push_back(std::move(ligaments));
  if (!known.empty()) model.elements.push_back(std::make_unique<KnownLoadInputs>(std::move(known)));
  for (const InputQuantity& input : model.inputs)
    if (input.provided_by.empty())
      throw InputError(location(description_path, 0, "known_loads") +
                       "nothing provides the input '" + input.name +
                       "': name it in an element (e.g. time_polynomial_input) or give "
                       "its columns in the motion table");
  read_outputs(root, model, b);

  opened.check_unknown_keys();

  // Reference pose: the motion at reference_time, for the bundles' reference lengths.
  if (ligament_element) {
    Data pose(model);
    pose.quantity(model.time_slot) = reference_time;
    if (!model.elements.front()->before_solve(model, pose, reference_time))
      throw InputError(location(description_path, 0, "motion") +
                       "the reference pose cannot be formed: " + pose.status.model_message);
    ligament_element->set_reference_lengths(model, pose);
  }
  return model;
}

}  // namespace jointload::model
