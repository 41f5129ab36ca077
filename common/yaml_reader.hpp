#pragma once
// The one way jointload reads YAML input files (subjects, parameters, model descriptions, cases,
// cohorts): every error is one line "FILE:LINE: 'a.b.c': what", and a typo is an error.
//
//   YamlDocument doc = YamlDocument::load("subject.yaml");   // syntax errors, duplicate keys
//   const YamlNode root = doc.root();
//   s.name = root.text("name");                                // required
//   s.body_weight_N = root.positive("body_weight_N");
//   if (const auto c = root.optional("cruciates")) s.acl = c->boolean("acl");
//   for (const auto& [name, bundle] : root.child("ligaments").entries()) ...
//   doc.check_unknown_keys();   // "FILE:12: 'cruciates.pcll': unknown key (did you mean 'pcl'?)"
//
// Unknown keys: every key the code asks about (required, optional or has()) is known; after
// reading, check_unknown_keys() reports the first key of the file (in file order) that no code
// asked about, with the closest known key of the same map when one is close (edit distance).
// Duplicate keys in one map are rejected when the document is parsed (yaml-cpp keeps both).
// Numbers: finite doubles only (".nan", ".inf" and text are errors naming the field).
#include <yaml-cpp/yaml.h>

#include "common/spelling.hpp"  // closest_name, for "did you mean" messages

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace jointload {

class YamlNode;

class YamlDocument {
 public:
  static YamlDocument load(const std::string& path);
  static YamlDocument parse(const std::string& text, const std::string& source);
  // A document built in memory (e.g. a deep merge); `source` names it in messages.
  static YamlDocument from_node(YAML::Node root, const std::string& source);

  YamlNode root() const;
  const std::string& source() const;
  // Throws InputError for the first key no reader asked about (see the top of this file).
  void check_unknown_keys() const;

 private:
  struct State;
  explicit YamlDocument(std::shared_ptr<State> state) : state_(std::move(state)) {}
  std::shared_ptr<State> state_;
  friend class YamlNode;
};

class YamlNode {
 public:
  // Structure ------------------------------------------------------------------------------
  const std::string& path() const { return path_; }  // "a.b[2].c"; "" for the root
  long line() const;                                 // 1-based; 0 when unknown
  bool is_map() const { return top().node.IsMap(); }
  bool is_sequence() const { return top().node.IsSequence(); }
  bool is_scalar() const { return top().node.IsScalar(); }
  bool is_null() const { return !top().node.IsDefined() || top().node.IsNull(); }
  const YAML::Node& raw() const { return top().node; }

  // Maps (each call marks `key` as known). has(): present and not null.
  bool has(const std::string& key) const;
  YamlNode child(const std::string& key) const;                    // required
  std::optional<YamlNode> optional(const std::string& key) const;  // absent or null -> nullopt
  // Every (key, value) in file order; marks all keys known (for maps of user-named entries).
  std::vector<std::pair<std::string, YamlNode>> entries() const;
  // Sequences.
  std::size_t size() const;
  YamlNode at(std::size_t index) const;
  std::vector<YamlNode> items() const;  // throws unless a sequence

  // Values of this node ----------------------------------------------------------------------
  std::string text() const;
  double number() const;
  double positive() const;      // > 0
  double non_negative() const;  // >= 0
  long integer() const;
  bool boolean() const;
  std::vector<double> numbers() const;  // a sequence of numbers
  Eigen::Vector3d vector3() const;      // [x, y, z]
  // One of the listed words; the error lists them.
  template <typename T>
  T choice(const std::vector<std::pair<std::string, T>>& options) const {
    const std::string word = text();
    for (const auto& [name, value] : options)
      if (name == word) return value;
    fail_choice(word, names_of(options));
  }

  // Values of a required child ---------------------------------------------------------------
  std::string text(const std::string& key) const { return child(key).text(); }
  double number(const std::string& key) const { return child(key).number(); }
  double positive(const std::string& key) const { return child(key).positive(); }
  double non_negative(const std::string& key) const { return child(key).non_negative(); }
  long integer(const std::string& key) const { return child(key).integer(); }
  bool boolean(const std::string& key) const { return child(key).boolean(); }
  std::vector<double> numbers(const std::string& key) const { return child(key).numbers(); }
  Eigen::Vector3d vector3(const std::string& key) const { return child(key).vector3(); }
  template <typename T>
  T choice(const std::string& key, const std::vector<std::pair<std::string, T>>& options) const {
    return child(key).choice(options);
  }
  // Optional children with a default.
  std::string text_or(const std::string& key, const std::string& fallback) const;
  double number_or(const std::string& key, double fallback) const;
  bool boolean_or(const std::string& key, bool fallback) const;
  long integer_or(const std::string& key, long fallback) const;

  // Errors at this node: "FILE:LINE: 'path': what".
  [[noreturn]] void fail(const std::string& what) const;
  std::string where() const;  // the "FILE:LINE: 'path': " prefix

 private:
  // One document's node at this path; a layered node has several, the first one winning.
  struct Layer {
    YAML::Node node;
    std::shared_ptr<YamlDocument::State> state;
    long fallback_line = 0;  // the parent's line, for absent children
  };
  YamlNode(std::vector<Layer> layers, std::string path);
  const Layer& top() const { return layers_.front(); }
  std::optional<YamlNode> find(const std::string& key) const;
  template <typename T>
  static std::vector<std::string> names_of(const std::vector<std::pair<std::string, T>>& o) {
    std::vector<std::string> names;
    for (const auto& entry : o) names.push_back(entry.first);
    return names;
  }
  [[noreturn]] void fail_choice(const std::string& word,
                                const std::vector<std::string>& names) const;
  void mark(const std::string& key) const;
  std::string child_path(const std::string& key) const;

  std::vector<Layer> layers_;
  std::string path_;
  friend class YamlDocument;
  friend YamlNode layered(const YamlNode& over, const YamlNode& base);
};

// Reading a user file over a default (parameters over the bundled set): maps merge key by key,
// anything else in `over` replaces `base`. Values, lines and unknown-key marks stay with the
// document they come from, so an error names the file and line the value was written in.
YamlNode layered(const YamlNode& over, const YamlNode& base);

}  // namespace jointload
