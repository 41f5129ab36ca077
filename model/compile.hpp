#pragma once
// Compiling a model description (format: model/description.hpp) into a model::Model.
//
//   model::ElementRegistry registry;                 // what `motion:` / `elements:` may name
//   lowerlimb::register_knee_elements(registry, context);
//   const model::Model m = model::compile_model("data/models/outten2005_knee.yaml", registry);
//
// Every error in the description or its parameter files is an InputError naming the file, the
// line and the key ("outten2005_knee.yaml:41: 'unknowns[6].along': 'tibia.4' is not an axis"),
// unknown keys included (common/yaml_reader.hpp).
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/yaml_reader.hpp"
#include "model/ligament_set.hpp"
#include "model/model.hpp"

namespace jointload::model {

struct CompileOptions {
  // A user parameter file layered over the description's `parameters:` (maps merge key by key).
  std::string parameters_override;
  // Parameters computed by the caller (e.g. segment masses scaled to a subject), as YAML text,
  // layered over both; `generated_parameters_source` names them in messages and reports.
  std::string generated_parameters;
  std::string generated_parameters_source = "generated parameters";
  // Ligament bundles of these groups are left out (a knee without its ACL: {"acl"}).
  std::vector<std::string> excluded_ligament_groups;
};

class Builder;

// Makes the element an entry of `motion:` or `elements:` describes; `spec` is its YAML map.
using ElementFactory =
    std::function<std::unique_ptr<FrameElement>(const YamlNode& spec, Builder& builder)>;

class ElementRegistry {
 public:
  ElementRegistry();  // with the built-in types (model/builtin_elements.hpp)
  void add(const std::string& type, ElementFactory factory);
  const ElementFactory* find(const std::string& type) const;
  std::vector<std::string> types() const;

 private:
  std::map<std::string, ElementFactory> factories_;
};

// What an element factory sees while a description is compiled: the model built so far, name
// resolution with errors at the YAML node, and values that may refer to the parameters.
//
// Values: a number, or text holding an arithmetic expression over numbers and parameter
// references: "$thigh.mass_kg", "-$gravity_m_s2", "0.5 * ($a + $b)". A vector is a list of such
// scalars or one reference to a list of three.
class Builder {
 public:
  Builder(Model& model, std::optional<YamlNode> parameters, const CompileOptions& options);

  Model& model() { return model_; }
  const Model& model() const { return model_; }
  kane::Model& kane() { return model_.kane; }
  const CompileOptions& options() const { return options_; }

  double number(const YamlNode& node) const;
  double positive(const YamlNode& node) const;
  Eigen::Vector3d vector3(const YamlNode& node) const;
  // The parameter node a "$path" text refers to (maps and lists too).
  YamlNode reference(const YamlNode& node) const;
  bool is_reference(const YamlNode& node) const;

  kane::BodyId body(const YamlNode& name) const;  // "ground" is allowed
  kane::PointId point(const YamlNode& name) const;
  kane::LoadId load(const YamlNode& name) const;  // known or dependent loads
  kane::UnknownId unknown(const YamlNode& name) const;
  // "N1", "-N2", "tibia.3", "-femur.2", or [x, y, z] (ground axes).
  kane::Axis axis(const YamlNode& node) const;
  int quantity(const YamlNode& name) const;  // an existing quantity, named at the node
  // A quantity an element needs from another (e.g. the motion's channels); fails at `where`.
  int required_quantity(const YamlNode& where, const std::string& name) const;
  // The input quantity NAME (created by a known load), now provided by the element being built;
  // an input provided twice is an error.
  const InputQuantity& provide_input(const YamlNode& name);
  const InputQuantity& provide_input_from(const std::string& name, const std::string& provider);

  // Body geometry as the description gives it: positions from the body's origin.
  void set_body_origin(kane::BodyId body, const Eigen::Vector3d& mass_centre_from_origin);
  Eigen::Vector3d from_origin_to_mass_centre(kane::BodyId body) const;  // G from the origin

 private:
  Model& model_;
  std::optional<YamlNode> parameters_;
  const CompileOptions& options_;
  std::vector<Eigen::Vector3d> mass_centre_from_origin_;
};

Model compile_model(const std::string& description_path, const ElementRegistry& registry,
                    const CompileOptions& options = {});

// kane::Model and dynamics::ForwardModel refuse what they cannot build (a load acting and reacting
// on one body, a name given twice, a joint whose parent has none ...) with std::invalid_argument;
// from a description that is bad input: an InputError at the entry that asked for it
// (FILE:LINE:'field'), found by fuzz_model_description.
template <class Add>
decltype(auto) at_entry(const YamlNode& entry, Add&& add) {
  try {
    return add();
  } catch (const std::invalid_argument& e) {
    entry.fail(e.what());
  }
}

// The parts of a description both compilers read, with the same keys and errors: this one
// (inverse: kane::Model) and model/forward_compile.hpp (forward: dynamics::ForwardModel). One file
// may carry both sides; each compiler accepts the other's sections without reading them (their
// typos are reported by the compiler that reads them).
inline constexpr const char* kInverseOnlySections[] = {
    "reference_time",  "speeds", "unknowns", "known_loads",
    "dependent_loads", "motion", "elements", "outputs"};
inline constexpr const char* kForwardOnlySections[] = {
    "joints", "springs", "coordinate_springs", "applied_loads", "constraints", "simulation"};

// The description file and its parameter files, opened: format, name and title checked and set in
// `model` (with model.files), the parameters layered as CompileOptions says.
struct OpenedDescription {
  YamlDocument description;
  std::vector<YamlDocument> parameter_documents;
  std::optional<YamlNode> parameters;
  YamlNode root() const { return description.root(); }
  void check_unknown_keys() const;  // the description and every parameter file
};
OpenedDescription open_description(const std::string& description_path,
                                   const CompileOptions& options, Model& model);
void read_bodies(const YamlNode& root, Builder& b);  // `bodies:` into b.kane(), in file order
void read_points(const YamlNode& root, Builder& b);  // `points:` (optional)
// The bundles of a `ligaments:` map with their laws; their attachments are added to b.kane() as
// points NAME_<attachment key>. Carries no loads or quantities (the inverse side adds those).
std::vector<LigamentBundle> read_ligament_bundles(const YamlNode& spec, Builder& b);

}  // namespace jointload::model
