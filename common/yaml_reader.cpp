#include "common/yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "common/error.hpp"
#include "common/table.hpp"

namespace jointload {

struct YamlDocument::State {
  std::string source;
  YAML::Node root;
  // Keys asked about, per map (by its path in the document).
  mutable std::map<std::string, std::set<std::string>> known;
};

namespace {

long line_of(const YAML::Node& node, long fallback) {
  if (!node.IsDefined()) return fallback;
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : fallback;
}

std::string key_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

// Duplicate keys of every map, depth first; yaml-cpp keeps both silently.
void reject_duplicate_keys(const YAML::Node& node, const std::string& path,
                           const std::string& source) {
  if (node.IsMap()) {
    std::map<std::string, long> seen;
    for (const auto& entry : node) {
      const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : std::string();
      const long line = line_of(entry.first, 0);
      if (!entry.first.IsScalar())
        throw InputError(location(source, line, path) + "a map key must be a plain word");
      const auto [it, inserted] = seen.emplace(key, line);
      if (!inserted)
        throw InputError(location(source, line, key_path(path, key)) +
                         "duplicate key (first given on line " + std::to_string(it->second) + ")");
      reject_duplicate_keys(entry.second, key_path(path, key), source);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      reject_duplicate_keys(node[i], path + "[" + std::to_string(i) + "]", source);
  }
}

}  // namespace

// YamlDocument ----------------------------------------------------------------------------------

YamlDocument YamlDocument::parse(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(location(source, e.mark.line + 1) + "not valid YAML: " + e.msg);
  }
  reject_duplicate_keys(root, "", source);
  return from_node(root, source);
}

YamlDocument YamlDocument::load(const std::string& path) {
  return parse(read_text_file(path), path);
}

YamlDocument YamlDocument::from_node(YAML::Node root, const std::string& source) {
  auto state = std::make_shared<State>();
  state->source = source;
  state->root = std::move(root);
  return YamlDocument(std::move(state));
}

YamlNode YamlDocument::root() const { return YamlNode({{state_->root, state_, 1}}, ""); }

const std::string& YamlDocument::source() const { return state_->source; }

void YamlDocument::check_unknown_keys() const {
  const State& s = *state_;
  std::function<void(const YAML::Node&, const std::string&)> walk = [&](const YAML::Node& node,
                                                                        const std::string& path) {
    if (node.IsMap()) {
      const auto known = s.known.find(path);
      if (known == s.known.end()) return;  // never opened: its key was checked one level up
      for (const auto& entry : node) {
        const std::string key = entry.first.Scalar();
        if (!known->second.count(key)) {
          const std::vector<std::string> candidates(known->second.begin(), known->second.end());
          const std::string near = closest_name(key, candidates);
          throw InputError(location(s.source, line_of(entry.first, 0), key_path(path, key)) +
                           "unknown key" +
                           (near.empty() ? std::string() : " (did you mean '" + near + "'?)"));
        }
        walk(entry.second, key_path(path, key));
      }
    } else if (node.IsSequence()) {
      for (std::size_t i = 0; i < node.size(); ++i)
        walk(node[i], path + "[" + std::to_string(i) + "]");
    }
  };
  walk(s.root, "");
}

// YamlNode -------------------------------------------------------------------------------------

YamlNode::YamlNode(std::vector<Layer> layers, std::string path)
    : layers_(std::move(layers)), path_(std::move(path)) {}

YamlNode layered(const YamlNode& over, const YamlNode& base) {
  std::vector<YamlNode::Layer> layers = over.layers_;
  layers.insert(layers.end(), base.layers_.begin(), base.layers_.end());
  return YamlNode(std::move(layers), over.path_);
}

long YamlNode::line() const { return line_of(top().node, top().fallback_line); }

std::string YamlNode::where() const { return location(top().state->source, line(), path_); }

void YamlNode::fail(const std::string& what) const { throw InputError(where() + what); }

void YamlNode::fail_choice(const std::string& word, const std::vector<std::string>& names) const {
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i)
    list += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  const std::string near = closest_name(word, names);
  fail("'" + word + "' is not " + list +
       (near.empty() ? std::string() : " (did you mean '" + near + "'?)"));
}

std::string YamlNode::child_path(const std::string& key) const { return key_path(path_, key); }

void YamlNode::mark(const std::string& key) const {
  for (const Layer& layer : layers_)
    if (layer.node.IsMap()) layer.state->known[path_].insert(key);
}

// The child at `key`: the first layer that has it wins; while the winning values are maps, the
// maps of the layers below are kept under it (deep merge); a non-map value hides what is below.
std::optional<YamlNode> YamlNode::find(const std::string& key) const {
  mark(key);
  std::vector<Layer> found;
  for (const Layer& layer : layers_) {
    if (!layer.node.IsMap()) break;  // a non-map value of an upper layer hides the rest
    const YAML::Node value = layer.node[key];
    if (!value.IsDefined() || value.IsNull()) continue;
    if (!found.empty() && !(found.front().node.IsMap() && value.IsMap())) break;
    found.push_back({value, layer.state, line_of(layer.node, layer.fallback_line)});
    if (!value.IsMap()) break;
  }
  if (found.empty()) return std::nullopt;
  return YamlNode(std::move(found), child_path(key));
}

bool YamlNode::has(const std::string& key) const {
  if (!is_map()) return false;
  return find(key).has_value();
}

YamlNode YamlNode::child(const std::string& key) const {
  if (!is_map()) fail("expected a map with the key '" + key + "'");
  std::optional<YamlNode> value = find(key);
  // A key missing at the top level has no line worth naming; a nested one, its map's line.
  if (!value) {
    // A present key that is close is most likely the missing one misspelt.
    std::vector<std::string> present;
    for (const Layer& layer : layers_) {
      if (!layer.node.IsMap()) continue;
      const std::set<std::string>& known = layer.state->known[path_];
      for (const auto& entry : layer.node)
        if (!known.count(entry.first.Scalar())) present.push_back(entry.first.Scalar());
    }
    const std::string near = closest_name(key, present);
    throw InputError(location(top().state->source, path_.empty() ? 0 : line(), child_path(key)) +
                     "missing" +
                     (near.empty() ? std::string() : " (is '" + near + "' a misspelling of it?)"));
  }
  return *value;
}

std::optional<YamlNode> YamlNode::optional(const std::string& key) const {
  if (!is_map()) return std::nullopt;
  return find(key);
}

std::vector<std::pair<std::string, YamlNode>> YamlNode::entries() const {
  if (!is_map()) fail("expected a map");
  // Keys in the order of the lowest layer first (the default's order), then new ones above.
  std::vector<std::string> keys;
  for (auto layer = layers_.rbegin(); layer != layers_.rend(); ++layer) {
    if (!layer->node.IsMap()) continue;
    for (const auto& entry : layer->node) {
      const std::string key = entry.first.Scalar();
      if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
    }
  }
  std::vector<std::pair<std::string, YamlNode>> out;
  for (const std::string& key : keys)
    if (std::optional<YamlNode> value = find(key)) out.emplace_back(key, *value);
  return out;
}

std::size_t YamlNode::size() const {
  if (!is_sequence()) fail("expected a list");
  return top().node.size();
}

YamlNode YamlNode::at(std::size_t index) const {
  if (!is_sequence() || index >= top().node.size())
    fail("expected a list with an item " + std::to_string(index));
  return YamlNode({{top().node[index], top().state, line()}},
                  path_ + "[" + std::to_string(index) + "]");
}

std::vector<YamlNode> YamlNode::items() const {
  std::vector<YamlNode> out;
  for (std::size_t i = 0; i < size(); ++i) out.push_back(at(i));
  return out;
}

std::string YamlNode::text() const {
  if (!is_scalar()) fail("expected a text value");
  return top().node.Scalar();
}

double YamlNode::number() const {
  double value = 0.0;
  if (!is_scalar() || !parse_double(top().node.Scalar(), value))
    fail(is_scalar() ? "'" + top().node.Scalar() + "' is not a finite number"
                     : std::string("expected a number"));
  return value;
}

double YamlNode::positive() const {
  const double value = number();
  if (!(value > 0.0)) fail("must be > 0");
  return value;
}

double YamlNode::non_negative() const {
  const double value = number();
  if (!(value >= 0.0)) fail("must be >= 0");
  return value;
}

long YamlNode::integer() const {
  const double value = number();
  if (value != std::floor(value) || std::abs(value) > 1e15) fail("expected a whole number");
  return static_cast<long>(value);
}

bool YamlNode::boolean() const {
  bool value = false;
  if (!is_scalar() || !YAML::convert<bool>::decode(top().node, value))
    fail("expected true or false");
  return value;
}

std::vector<double> YamlNode::numbers() const {
  if (!is_sequence()) fail("expected a list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < size(); ++i) out.push_back(at(i).number());
  return out;
}

Eigen::Vector3d YamlNode::vector3() const {
  const std::vector<double> v = numbers();
  if (v.size() != 3) fail("expected [x, y, z]");
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

std::string YamlNode::text_or(const std::string& key, const std::string& fallback) const {
  const auto node = optional(key);
  return node ? node->text() : fallback;
}

double YamlNode::number_or(const std::string& key, double fallback) const {
  const auto node = optional(key);
  return node ? node->number() : fallback;
}

bool YamlNode::boolean_or(const std::string& key, bool fallback) const {
  const auto node = optional(key);
  return node ? node->boolean() : fallback;
}

long YamlNode::integer_or(const std::string& key, long fallback) const {
  const auto node = optional(key);
  return node ? node->integer() : fallback;
}

}  // namespace jointload
