// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A checked YAML reader for config files (private to src/io). Every read names the file, the
/// 1-based line and column, the full dotted key path and the value as written when it fails, and
/// throws ConfigError. Mappings are read against a fixed list of valid keys, so an unknown key is
/// reported (with a did-you-mean suggestion and the valid keys) before anything else at its level.
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tiltrotor/io/config.hpp"
#include "tiltrotor/util/suggest.hpp"
#include "tiltrotor/math/types.hpp"
#include "tiltrotor/model/params.hpp"
#include "tiltrotor/math/units.hpp"

namespace tiltrotor {

/// Sign constraint on a number. It is checked on the value as written, so it holds in any unit.
enum class Sign { kAny, kPositive, kNonNegative };

/// What a number must be: its sign constraint and the phrase that ends an error message
/// ("expected " + expected), e.g. {Sign::kPositive, "a mass > 0 kg"}.
struct NumberSpec {
  Sign sign = Sign::kAny;
  std::string expected;
};

/// One spelling of a key, the factor that converts its unit to SI (`phi_deg`: π/180) and the unit's
/// name for messages (empty when the key has only one spelling and the phrase names the unit).
struct UnitKey {
  std::string_view key;
  double to_si = 1.0;
  std::string_view unit;
};

/// A parsed YAML file: its name as used in messages, a note appended to every message (e.g. which
/// scenario referenced this vehicle file) and the root node.
struct YamlDocument {
  std::string file;
  std::string note;
  YAML::Node root;
  std::string text;  ///< the text parsed
};

/// Why `path`, named by a config file, cannot be read as a file: "which does not exist" or "which is
/// a directory, not a file"; nullopt for a regular file (or a link to one).
std::optional<std::string> NotAFile(const std::filesystem::path& path);

/// Read and parse a file. Throws ConfigError if it does not exist, cannot be read or is not valid
/// YAML (located at yaml-cpp's parser mark).
YamlDocument ParseYamlFile(const std::filesystem::path& file, std::string note = {});
/// Parse YAML text; `name` stands for the file in messages. Throws ConfigError if it is not valid YAML.
YamlDocument ParseYamlText(const std::string& text, std::string name, std::string note = {});

class YamlMap;

/// One located node of a document: the value at the dotted key path `path()`.
/// Copies are cheap (YAML::Node is a handle); the document must outlive the value.
class YamlValue {
 public:
  YamlValue(const YamlDocument& doc, YAML::Node node, std::string path, YAML::Mark key_mark);
  /// The root of a document (empty path).
  static YamlValue Root(const YamlDocument& doc);

  const YamlDocument& document() const { return *doc_; }
  const YAML::Node& node() const { return node_; }
  /// Full dotted key path, e.g. `rotors.left.kT_N_s2` or `wind.gusts[0].t_start_s`.
  const std::string& path() const { return path_; }
  bool IsNull() const { return node_.IsNull(); }
  bool IsScalar() const { return node_.IsScalar(); }
  bool IsMap() const { return node_.IsMap(); }
  bool IsSequence() const { return node_.IsSequence(); }
  /// The value as written, compacted to one line for messages (`-1`, `"abc"`, `[1, 2]`, `{xx: 1}`).
  std::string Text() const;

  /// A ConfigError at this value (at its key if the value is empty): "FILE:L:C: key 'PATH': MESSAGE".
  ConfigError Error(std::string_view message) const;
  /// Where Error() would point, for an error raised later by another layer (the document's note is
  /// not part of it).
  SourceLocation Location() const;
  /// A ConfigError at this value that names another key (used for a missing key of this mapping).
  ConfigError ErrorAbout(const std::string& key_path, std::string_view message) const;

  /// A finite number that satisfies `spec`.
  double Number(const NumberSpec& spec) const;
  /// A non-negative integer.
  std::uint64_t Unsigned(std::string_view expected) const;
  /// `true` or `false`.
  bool Bool(std::string_view expected) const;
  /// Any non-empty scalar, as written.
  std::string String(std::string_view expected) const;
  /// The index of the scalar among `names`; an unknown name lists the valid ones.
  std::size_t Choice(std::span<const std::string_view> names, std::string_view what) const;
  /// The elements of a list (paths `path[i]`).
  std::vector<YamlValue> Items(std::string_view expected) const;
  /// A list of numbers, each satisfying `spec`, with at least `min_size` elements.
  std::vector<double> Numbers(const NumberSpec& spec, std::size_t min_size) const;
  /// A list of exactly three numbers, each satisfying `spec`.
  Eigen::Vector3d Vector3(const NumberSpec& spec) const;
  /// This value read as a mapping whose keys must all be in `keys` (see YamlMap).
  YamlMap Map(std::span<const std::string_view> keys) const;
  /// The value of `key` if this is a mapping that has it; no schema check (to read a `type:` first).
  std::optional<YamlValue> Peek(std::string_view key) const;
  /// "FILE:LINE:COL" of this value, for notes that point here.
  std::string Where() const;
  /// The path of a child key of this value.
  std::string ChildPath(std::string_view key) const;
  /// Throw the wrong-type error: "value V is a list: expected E" (or "is not KIND", "no value given").
  [[noreturn]] void FailType(std::string_view kind, std::string_view expected) const;

 private:
  YAML::Mark ErrorMark() const;

  const YamlDocument* doc_;
  YAML::Node node_;
  std::string path_;
  YAML::Mark key_mark_;
};

/// A mapping checked against its valid keys: on construction every key must be valid (unknown key:
/// did-you-mean and the list of valid keys) and given once. Reading a key that is not in the list is a
/// programming error (std::logic_error).
class YamlMap {
 public:
  YamlMap(const YamlValue& value, std::span<const std::string_view> keys);

  const YamlValue& self() const { return self_; }
  /// The valid keys of this mapping.
  std::span<const std::string_view> keys() const { return keys_; }
  /// The value of an optional key.
  std::optional<YamlValue> Find(std::string_view key) const;
  /// The value of a required key; if missing, an error at this mapping naming the key.
  YamlValue Require(std::string_view key, std::string_view expected) const;
  /// The value of the one given spelling of a key (at most one may be given) and that spelling.
  std::optional<std::pair<YamlValue, UnitKey>> FindOneOf(std::span<const UnitKey> spellings) const;
  /// Like FindOneOf, but one spelling is required.
  std::pair<YamlValue, UnitKey> RequireOneOf(std::span<const UnitKey> spellings,
                                             std::string_view expected) const;

 private:
  void CheckKnown(std::string_view key) const;
  struct Entry {
    std::string key;
    int line;  ///< 1-based line of the key
    YamlValue value;
  };
  YamlValue self_;
  std::span<const std::string_view> keys_;
  std::vector<Entry> entries_;
};

/// Where each parameter-struct field (as named by ParameterError::field(), e.g. `tilt.delta_min`)
/// came from, so a Validate() failure becomes a ConfigError at the right YAML key.
class FieldLocations {
 public:
  /// Record that `field` was read from `value` (a later record for the same field replaces it).
  void Add(const std::string& field, const YamlValue& value);
  /// Whether `field` was recorded.
  bool Contains(const std::string& field) const { return values_.contains(field); }
  /// The ConfigError for a ParameterError: at the recorded value of its field (a list element for
  /// `field[i]`), else at the nearest recorded parent (`rotors.left`, then the root).
  ConfigError Translate(const ParameterError& e) const;

 private:
  std::map<std::string, YamlValue, std::less<>> values_;
};

// ---- reading helpers (the one way every number of a schema is read) ----------------------------------

/// Read the given spelling of an optional number into `*out` (SI), recording it under `field` (the
/// ParameterError field name). Returns the value read, if any.
std::optional<YamlValue> ReadNumber(const YamlMap& map, std::span<const UnitKey> spellings,
                                    const NumberSpec& spec, double* out, FieldLocations* locations = nullptr,
                                    const std::string& field = {});
/// The single-spelling form.
std::optional<YamlValue> ReadNumber(const YamlMap& map, std::string_view key, const NumberSpec& spec,
                                    double* out, FieldLocations* locations = nullptr,
                                    const std::string& field = {});
/// The same, returning the value (SI) instead of the node.
std::optional<double> FindNumber(const YamlMap& map, std::span<const UnitKey> spellings, const NumberSpec& spec,
                                 FieldLocations* locations = nullptr, const std::string& field = {});
std::optional<double> FindNumber(const YamlMap& map, std::string_view key, const NumberSpec& spec,
                                 FieldLocations* locations = nullptr, const std::string& field = {});
/// A required number (one of its spellings), in SI.
double RequireNumber(const YamlMap& map, std::span<const UnitKey> spellings, const NumberSpec& spec,
                     FieldLocations* locations = nullptr, const std::string& field = {});
double RequireNumber(const YamlMap& map, std::string_view key, const NumberSpec& spec,
                     FieldLocations* locations = nullptr, const std::string& field = {});
/// An optional list of three numbers.
void ReadVector3(const YamlMap& map, std::string_view key, const NumberSpec& spec, Eigen::Vector3d* out,
                 FieldLocations* locations = nullptr, const std::string& field = {});

}  // namespace tiltrotor
