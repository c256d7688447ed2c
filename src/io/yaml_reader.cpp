// SPDX-License-Identifier: GPL-3.0-or-later
#include "yaml_reader.hpp"

#include <fmt/format.h>
#include <yaml-cpp/depthguard.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace tiltrotor {
namespace {

constexpr std::size_t kMaxTextLength = 80;

/// Append a one-line rendering of `n` as it was written (flow style for lists and mappings).
void AppendCompact(const YAML::Node& n, std::string* out) {
  switch (n.Type()) {
    case YAML::NodeType::Undefined:
      *out += "(undefined)";
      return;
    case YAML::NodeType::Null:
      *out += "null";
      return;
    case YAML::NodeType::Scalar: {
      const bool quoted = n.Tag() == "!";
      if (quoted) *out += '"';
      for (char c : n.Scalar()) *out += c == '\n' ? std::string("\\n") : std::string(1, c);
      if (quoted) *out += '"';
      return;
    }
    case YAML::NodeType::Sequence: {
      *out += '[';
      bool first = true;
      for (const YAML::Node& item : n) {
        if (!first) *out += ", ";
        first = false;
        AppendCompact(item, out);
        if (out->size() > kMaxTextLength) break;
      }
      *out += ']';
      return;
    }
    case YAML::NodeType::Map: {
      *out += '{';
      bool first = true;
      for (const auto& kv : n) {
        if (!first) *out += ", ";
        first = false;
        AppendCompact(kv.first, out);
        *out += ": ";
        AppendCompact(kv.second, out);
        if (out->size() > kMaxTextLength) break;
      }
      *out += '}';
      return;
    }
  }
}

/// `s` without a leading '+' before a digit or '.' (std::from_chars accepts '-' but not '+').
std::string_view WithoutPlusSign(std::string_view s) {
  if (s.size() > 1 && s[0] == '+' && (std::isdigit(static_cast<unsigned char>(s[1])) || s[1] == '.'))
    s.remove_prefix(1);
  return s;
}

bool IsQuoted(const YAML::Node& n) { return n.IsScalar() && n.Tag() == "!"; }

std::string Lower(std::string_view s) {
  std::string r(s);
  std::transform(r.begin(), r.end(), r.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return r;
}

std::string QuotedList(std::span<const std::string_view> names) {
  std::string r;
  for (std::string_view n : names) r += (r.empty() ? "" : ", ") + std::string(n);
  return r;
}

std::string SuggestionText(std::string_view word, std::span<const std::string_view> candidates) {
  const auto s = Suggest(word, candidates);
  return s ? fmt::format(" (did you mean '{}'?)", *s) : std::string();
}

}  // namespace

YamlDocument ParseYamlText(const std::string& text, std::string name, std::string note) {
  YamlDocument doc{std::move(name), std::move(note), {}, text};
  const std::string suffix = doc.note.empty() ? "" : " (" + doc.note + ")";
  try {
    doc.root = YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {  // yaml-cpp says "bad file"
    throw ConfigError(doc.file, e.mark.line + 1, e.mark.column + 1, "",
                      fmt::format("malformed YAML: lists or mappings nest deeper than {} levels here (the YAML "
                                  "reader's limit): a config file needs a few levels{}",
                                  e.depth(), suffix));
  } catch (const YAML::Exception& e) {
    throw ConfigError(doc.file, e.mark.line >= 0 ? e.mark.line + 1 : 0,
                      e.mark.column >= 0 ? e.mark.column + 1 : 0, "", "malformed YAML: " + e.msg + suffix);
  }
  return doc;
}

std::optional<std::string> NotAFile(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) return std::nullopt;
  if (std::filesystem::is_directory(path, ec)) return "which is a directory, not a file";
  if (std::filesystem::exists(path, ec)) return "which is not a regular file";
  return "which does not exist";
}

YamlDocument ParseYamlFile(const std::filesystem::path& file, std::string note) {
  const std::string suffix = note.empty() ? "" : " (" + note + ")";
  std::error_code ec;
  if (!std::filesystem::exists(file, ec))
    throw ConfigError(file.string(), 0, 0, "", "the file does not exist" + suffix);
  if (std::filesystem::is_directory(file, ec))
    throw ConfigError(file.string(), 0, 0, "", "this is a directory, not a YAML file" + suffix);
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) throw ConfigError(file.string(), 0, 0, "", "the file cannot be read" + suffix);
  return ParseYamlText(text.str(), file.string(), std::move(note));
}

// ---- YamlValue ----------------------------------------------------------------------------------------

YamlValue::YamlValue(const YamlDocument& doc, YAML::Node node, std::string path, YAML::Mark key_mark)
    : doc_(&doc), node_(std::move(node)), path_(std::move(path)), key_mark_(key_mark) {}

YamlValue YamlValue::Root(const YamlDocument& doc) {
  return YamlValue(doc, doc.root, "", YAML::Mark::null_mark());
}

std::string YamlValue::Text() const {
  std::string out;
  AppendCompact(node_, &out);
  if (out.size() > kMaxTextLength) out = out.substr(0, kMaxTextLength - 3) + "...";
  return out;
}

YAML::Mark YamlValue::ErrorMark() const {
  // yaml-cpp marks an empty value at the next token, so an empty value is reported at its key.
  if (node_.IsDefined() && !node_.IsNull() && node_.Mark().line >= 0) return node_.Mark();
  if (key_mark_.line >= 0) return key_mark_;
  return node_.IsDefined() ? node_.Mark() : YAML::Mark::null_mark();
}

ConfigError YamlValue::ErrorAbout(const std::string& key_path, std::string_view message) const {
  const YAML::Mark mark = ErrorMark();
  std::string text(message);
  if (!doc_->note.empty()) text += " (" + doc_->note + ")";
  return ConfigError(doc_->file, mark.line >= 0 ? mark.line + 1 : 0, mark.column >= 0 ? mark.column + 1 : 0,
                     key_path, std::move(text));
}

std::string YamlValue::Where() const {
  const YAML::Mark mark = ErrorMark();
  return mark.line >= 0 ? fmt::format("{}:{}:{}", doc_->file, mark.line + 1, mark.column + 1) : doc_->file;
}

ConfigError YamlValue::Error(std::string_view message) const { return ErrorAbout(path_, message); }

SourceLocation YamlValue::Location() const {
  const YAML::Mark mark = ErrorMark();
  return {doc_->file, mark.line >= 0 ? mark.line + 1 : 0, mark.column >= 0 ? mark.column + 1 : 0, path_};
}

void YamlValue::FailType(std::string_view kind, std::string_view expected) const {
  if (IsNull() && path_.empty()) throw Error(fmt::format("the document is empty: expected {}", expected));
  if (IsNull()) throw Error(fmt::format("no value given: expected {}", expected));
  std::string actual;
  if (IsSequence())
    actual = "a list";
  else if (IsMap())
    actual = "a mapping";
  else if (IsQuoted(node_))
    actual = "a quoted string";
  else
    actual = fmt::format("not {}", kind);
  throw Error(fmt::format("value {} is {}: expected {}", Text(), actual, expected));
}

double YamlValue::Number(const NumberSpec& spec) const {
  if (!IsScalar() || IsQuoted(node_)) FailType("a number", spec.expected);
  const std::string& s = node_.Scalar();
  const std::string lower = Lower(s);
  if (lower == ".nan" || lower == ".inf" || lower == "+.inf" || lower == "-.inf")
    throw Error(fmt::format("value {} is not a finite number: expected {}", s, spec.expected));
  const std::string_view digits = WithoutPlusSign(s);
  double v = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (ec == std::errc::result_out_of_range && end == digits.data() + digits.size())
    throw Error(fmt::format("value {} is not a finite number: expected {}", s, spec.expected));
  if (ec != std::errc() || end != digits.data() + digits.size() || digits.empty())
    throw Error(fmt::format("value {} is not a number: expected {}", s, spec.expected));
  if (!std::isfinite(v))
    throw Error(fmt::format("value {} is not a finite number: expected {}", s, spec.expected));
  const bool ok = spec.sign == Sign::kAny || (spec.sign == Sign::kPositive && v > 0) ||
                  (spec.sign == Sign::kNonNegative && v >= 0);
  if (!ok) throw Error(fmt::format("value {} is out of range: expected {}", s, spec.expected));
  return v;
}

std::uint64_t YamlValue::Unsigned(std::string_view expected) const {
  if (!IsScalar() || IsQuoted(node_)) FailType("an integer", expected);
  const std::string& s = node_.Scalar();
  const std::string_view digits = WithoutPlusSign(s);
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (ec == std::errc() && end == digits.data() + digits.size() && !digits.empty()) return v;
  double d = 0;
  const auto [dend, dec] = std::from_chars(digits.data(), digits.data() + digits.size(), d);
  if (dec == std::errc() && dend == digits.data() + digits.size() && d < 0)
    throw Error(fmt::format("value {} is out of range: expected {}", s, expected));
  throw Error(fmt::format("value {} is not a non-negative integer: expected {}", s, expected));
}

bool YamlValue::Bool(std::string_view expected) const {
  if (!IsScalar() || IsQuoted(node_)) FailType("a boolean", expected);
  const std::string lower = Lower(node_.Scalar());
  if (lower == "true") return true;
  if (lower == "false") return false;
  throw Error(fmt::format("value {} is not a boolean: expected {}", node_.Scalar(), expected));
}

std::string YamlValue::String(std::string_view expected) const {
  if (!IsScalar()) FailType("a string", expected);
  return node_.Scalar();
}

std::size_t YamlValue::Choice(std::span<const std::string_view> names, std::string_view what) const {
  const std::string expected = fmt::format("one of {}", QuotedList(names));
  const std::string s = String(fmt::format("a {}, {}", what, expected));
  for (std::size_t i = 0; i < names.size(); ++i)
    if (s == names[i]) return i;
  throw Error(fmt::format("value {} is not a valid {}{}: expected {}", Text(), what, SuggestionText(s, names),
                          expected));
}

std::vector<YamlValue> YamlValue::Items(std::string_view expected) const {
  if (!IsSequence()) FailType("a list", expected);
  std::vector<YamlValue> items;
  for (std::size_t i = 0; i < node_.size(); ++i) {
    const YAML::Node item = node_[i];
    items.emplace_back(*doc_, item, fmt::format("{}[{}]", path_, i), item.Mark());
  }
  return items;
}

std::vector<double> YamlValue::Numbers(const NumberSpec& spec, std::size_t min_size) const {
  const std::vector<YamlValue> items = Items(spec.expected);
  if (items.size() < min_size)
    throw Error(fmt::format("value {} has {} element{}: expected {}", Text(), items.size(),
                            items.size() == 1 ? "" : "s", spec.expected));
  std::vector<double> v;
  for (const YamlValue& item : items) v.push_back(item.Number(spec));
  return v;
}

Eigen::Vector3d YamlValue::Vector3(const NumberSpec& spec) const {
  const std::vector<YamlValue> items = Items(spec.expected);
  if (items.size() != 3)
    throw Error(fmt::format("value {} has {} element{}: expected {}", Text(), items.size(),
                            items.size() == 1 ? "" : "s", spec.expected));
  return {items[0].Number(spec), items[1].Number(spec), items[2].Number(spec)};
}

YamlMap YamlValue::Map(std::span<const std::string_view> keys) const { return YamlMap(*this, keys); }

std::optional<YamlValue> YamlValue::Peek(std::string_view key) const {
  if (!IsMap()) return std::nullopt;
  for (const auto& kv : node_)
    if (kv.first.IsScalar() && kv.first.Scalar() == key)
      return YamlValue(*doc_, kv.second, ChildPath(key), kv.first.Mark());
  return std::nullopt;
}

std::string YamlValue::ChildPath(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

// ---- YamlMap ------------------------------------------------------------------------------------------

YamlMap::YamlMap(const YamlValue& value, std::span<const std::string_view> keys) : self_(value), keys_(keys) {
  if (!value.IsMap())
    value.FailType("a mapping", fmt::format("a mapping with the keys {}", QuotedList(keys)));
  const YamlDocument& doc = value.document();
  for (const auto& kv : value.node()) {
    const YamlValue key(doc, kv.first, value.ChildPath(kv.first.IsScalar() ? kv.first.Scalar() : "?"),
                        kv.first.Mark());
    if (!kv.first.IsScalar())
      throw key.Error(
          fmt::format("key {} is not a plain name: expected one of {}", key.Text(), QuotedList(keys)));
    const std::string& name = kv.first.Scalar();
    if (std::find(keys.begin(), keys.end(), name) == keys.end())
      throw key.Error(fmt::format("unknown key '{}'{}; valid keys here: {}", name, SuggestionText(name, keys),
                                  QuotedList(keys)));
    for (const Entry& e : entries_)
      if (e.key == name)
        throw key.Error(fmt::format("key '{}' is given twice (first at line {})", name, e.line));
    entries_.push_back(
        {name, kv.first.Mark().line + 1, YamlValue(doc, kv.second, key.path(), kv.first.Mark())});
  }
}

void YamlMap::CheckKnown(std::string_view key) const {
  if (std::find(keys_.begin(), keys_.end(), key) == keys_.end())
    throw std::logic_error(
        fmt::format("config schema: key '{}' read but not declared at '{}'", key, self_.path()));
}

std::optional<YamlValue> YamlMap::Find(std::string_view key) const {
  CheckKnown(key);
  for (const Entry& e : entries_)
    if (e.key == key) return e.value;
  return std::nullopt;
}

YamlValue YamlMap::Require(std::string_view key, std::string_view expected) const {
  if (auto v = Find(key)) return *v;
  throw self_.ErrorAbout(
      self_.ChildPath(key),
      fmt::format("required key '{}' is missing (in the mapping that starts here): expected {}", key,
                  expected));
}

std::optional<std::pair<YamlValue, UnitKey>> YamlMap::FindOneOf(std::span<const UnitKey> spellings) const {
  std::optional<std::pair<YamlValue, UnitKey>> found;
  for (const UnitKey& s : spellings) {
    const auto v = Find(s.key);
    if (!v) continue;
    if (found) {
      // Report at the later of the two in the document.
      const bool later = v->node().Mark().pos >= found->first.node().Mark().pos;
      const YamlValue& second = later ? *v : found->first;
      const YamlValue& first = later ? found->first : *v;
      std::vector<std::string_view> names;
      for (const UnitKey& u : spellings) names.push_back(u.key);
      throw second.Error(fmt::format("value {} conflicts with '{}' = {} (line {}): give only one of {}",
                                     second.Text(), first.path(), first.Text(), first.node().Mark().line + 1,
                                     QuotedList(names)));
    }
    found.emplace(*v, s);
  }
  return found;
}

std::pair<YamlValue, UnitKey> YamlMap::RequireOneOf(std::span<const UnitKey> spellings,
                                                    std::string_view expected) const {
  if (auto v = FindOneOf(spellings)) return *v;
  if (spellings.size() == 1) return {Require(spellings.front().key, expected), spellings.front()};
  std::vector<std::string_view> names;
  for (const UnitKey& u : spellings) names.push_back(u.key);
  throw self_.ErrorAbout(
      self_.ChildPath(spellings.front().key),
      fmt::format("required key '{}' is missing (in the mapping that starts here; give one of "
                  "{}): expected {}",
                  spellings.front().key, QuotedList(names), expected));
}

// ---- FieldLocations -----------------------------------------------------------------------------------

void FieldLocations::Add(const std::string& field, const YamlValue& value) {
  values_.insert_or_assign(field, value);
}

ConfigError FieldLocations::Translate(const ParameterError& e) const {
  const std::string& field = e.field();
  std::string message = e.what();
  if (message.rfind(field + ": ", 0) == 0) message = message.substr(field.size() + 2);
  if (auto it = values_.find(field); it != values_.end())
    return it->second.Error(fmt::format("value {} is invalid: {}", it->second.Text(), message));
  std::string base = field;
  if (const auto open = field.rfind('['); open != std::string::npos && field.back() == ']') {
    base = field.substr(0, open);
    std::size_t index = 0;
    const std::string digits = field.substr(open + 1, field.size() - open - 2);
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
    const auto it = values_.find(base);
    if (it != values_.end() && ec == std::errc() && it->second.IsSequence() &&
        index < it->second.node().size()) {
      const YamlValue element = it->second.Items("a list")[index];
      return element.Error(fmt::format("value {} is invalid: {}", element.Text(), message));
    }
  }
  for (std::string parent = base;;) {
    const auto dot = parent.rfind('.');
    parent = dot == std::string::npos ? std::string() : parent.substr(0, dot);
    if (auto it = values_.find(parent); it != values_.end())
      return it->second.Error(fmt::format("{}: {}", field, message));
    if (parent.empty()) break;
  }
  return ConfigError("", 0, 0, field, message);
}

std::optional<YamlValue> ReadNumber(const YamlMap& map, std::span<const UnitKey> spellings,
                                    const NumberSpec& spec, double* out, FieldLocations* locations,
                                    const std::string& field) {
  const auto given = map.FindOneOf(spellings);
  if (!given) return std::nullopt;
  const auto& [value, spelling] = *given;
  *out = value.Number(spelling.unit.empty()
                          ? spec
                          : NumberSpec{spec.sign, fmt::format("{} in {}", spec.expected, spelling.unit)}) *
         spelling.to_si;
  if (locations) locations->Add(field, value);
  return value;
}

std::optional<YamlValue> ReadNumber(const YamlMap& map, std::string_view key, const NumberSpec& spec,
                                    double* out, FieldLocations* locations,
                                    const std::string& field) {
  const UnitKey spelling[] = {{key, 1.0, {}}};
  return ReadNumber(map, spelling, spec, out, locations, field);
}

std::optional<double> FindNumber(const YamlMap& map, std::span<const UnitKey> spellings, const NumberSpec& spec,
                                 FieldLocations* locations, const std::string& field) {
  double v = 0;
  if (!ReadNumber(map, spellings, spec, &v, locations, field)) return std::nullopt;
  return v;
}

std::optional<double> FindNumber(const YamlMap& map, std::string_view key, const NumberSpec& spec,
                                 FieldLocations* locations, const std::string& field) {
  double v = 0;
  if (!ReadNumber(map, key, spec, &v, locations, field)) return std::nullopt;
  return v;
}

double RequireNumber(const YamlMap& map, std::span<const UnitKey> spellings, const NumberSpec& spec,
                     FieldLocations* locations, const std::string& field) {
  map.RequireOneOf(spellings, spec.expected);
  double v = 0;
  ReadNumber(map, spellings, spec, &v, locations, field);
  return v;
}

double RequireNumber(const YamlMap& map, std::string_view key, const NumberSpec& spec,
                     FieldLocations* locations, const std::string& field) {
  const UnitKey spelling[] = {{key, 1.0, {}}};
  return RequireNumber(map, spelling, spec, locations, field);
}

void ReadVector3(const YamlMap& map, std::string_view key, const NumberSpec& spec, Eigen::Vector3d* out,
                 FieldLocations* locations, const std::string& field) {
  if (const auto v = map.Find(key)) {
    *out = v->Vector3(spec);
    if (locations) locations->Add(field, *v);
  }
}

}  // namespace tiltrotor
