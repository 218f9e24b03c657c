#pragma once
// The machinery behind the scene file's tables (the tables themselves are in
// scene.cpp). One row per key, as pbrt-v4's ParameterDictionary and
// PositionBasedDynamics' numeric parameters: the key's name, the member it
// sets (a path of member pointers into the kernel's own struct), its unit,
// its bounds and what it means. The same rows read a JSON object (absent
// keys keep the member's default; an unknown key is an error naming the
// closest known one), write it back, and document the format.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

namespace hairlod::scene_keys {

using nlohmann::json;

// An interval of allowed values, for numbers and integers.
struct Limits {
  double lo, hi;
  bool lo_open, hi_open;
};
inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr Limits kPositive{0.0, kInf, true, true};
inline constexpr Limits kNonNegative{0.0, kInf, false, true};
inline constexpr Limits kAnyFinite{-kInf, kInf, true, true};
inline constexpr Limits closed(double lo, double hi) { return {lo, hi, false, false}; }
inline constexpr Limits left_open(double lo, double hi) { return {lo, hi, true, false}; }
inline constexpr Limits right_open(double lo, double hi) { return {lo, hi, false, true}; }
inline constexpr Limits open(double lo, double hi) { return {lo, hi, true, true}; }

// An enum member, seen as its index into its key's choices.
struct EnumValue {
  void* at;
  int (*get)(const void*);
  void (*set)(void*, int);
};

// Where a row's value lives, by kind.
using Value = std::variant<double*, int*, std::uint64_t*, bool*, Eigen::Vector3d*, std::array<int, 2>*,
                           std::vector<int>*, EnumValue>;

class Reader;

// One key of a JSON object whose values live in a Root.
template <class Root>
struct Key {
  std::string_view name, unit;  // the unit is spelled in the name too (length_m: "m"); "" for counts and names
  Limits limits = kAnyFinite;
  std::string_view doc;
  Value (*at)(Root&) = nullptr;
  std::span<const std::string_view> choices = {};  // an enum's names, indexed by its values
  // Lists of objects have their own reader and writer (and `type` for the documentation).
  void (*read)(const Reader&, const std::string& key, Root&) = nullptr;
  json (*write)(const Root&) = nullptr;
  std::string_view type;
  bool (*written)(const Root&) = nullptr;  // when to write the key back (always when null)
};

// One JSON object at a key path ("" for the top, "hair", "motion.keyframes[2]")
// of the file called `label` in errors.
class Reader {
 public:
  Reader(const std::string& label, const json& value, std::string path);

  bool has(const std::string& key) const { return obj_.contains(key); }
  const json& at(const std::string& key) const { return obj_.at(key); }
  std::string full(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const std::string& label() const { return label_; }
  [[noreturn]] void error(const std::string& msg) const;

  // An Error naming the first key not in `known`, and the closest one it may have meant.
  void check_known(std::span<const std::string_view> known) const;
  // The object under key (an empty one when absent).
  Reader child(const std::string& key) const;
  // The array at key, of exactly `size` elements when size >= 0.
  const json& array(const std::string& key, int size = -1) const;

  void read(const std::string& key, Value v, Limits limits, std::span<const std::string_view> choices) const;

 private:
  const std::string& label_;
  const json& obj_;
  std::string path_;
};

// The value written back, and its documentation: type, range, default.
json value_json(Value v, std::span<const std::string_view> choices);
std::string type_text(Value v, std::span<const std::string_view> choices);
std::string limits_text(Value v, Limits limits);

// "a string", "an array", "null": what a value was instead of what we wanted.
std::string describe_type(const json& v);
// Shortest text that reads back to the same double.
std::string show(double v);
std::string key_quoted(const std::string& key);
// The known key a typo most likely meant, if it is an obvious one.
std::optional<std::string_view> closest_key(std::string_view typo, std::span<const std::string_view> known);

// The member at the end of a path of member pointers; the first one's class is the Root.
template <auto First, auto... Rest>
struct MemberPath {
  template <class P>
  struct class_of;
  template <class T, class C>
  struct class_of<T C::*> {
    using type = C;
  };
  using Root = typename class_of<decltype(First)>::type;
  static auto& in(Root& r) { return ((r.*First) .* ... .* Rest); }
};

// A row for a number, integer, seed, flag, vector or list member.
template <auto... Path>
Key<typename MemberPath<Path...>::Root> key(std::string_view name, std::string_view unit, Limits limits,
                                            std::string_view doc) {
  using P = MemberPath<Path...>;
  Key<typename P::Root> k;
  k.name = name, k.unit = unit, k.limits = limits, k.doc = doc;
  k.at = [](typename P::Root& r) -> Value { return &P::in(r); };
  return k;
}

// A row for an enum member; `names` indexed by the enum's values.
template <auto... Path>
Key<typename MemberPath<Path...>::Root> choice(std::string_view name, std::span<const std::string_view> names,
                                               std::string_view doc) {
  using P = MemberPath<Path...>;
  using E = std::remove_reference_t<decltype(P::in(std::declval<typename P::Root&>()))>;
  static_assert(std::is_enum_v<E>);
  Key<typename P::Root> k;
  k.name = name, k.doc = doc;
  k.at = [](typename P::Root& r) -> Value {
    return EnumValue{&P::in(r), [](const void* p) { return int(*static_cast<const E*>(p)); },
                     [](void* p, int i) { *static_cast<E*>(p) = E(i); }};
  };
  k.choices = names;
  return k;
}

// A row with its own reader and writer (a list of objects, a path).
template <class Root>
Key<Root> custom(std::string_view name, std::string_view type, std::string_view doc,
                 void (*read)(const Reader&, const std::string&, Root&), json (*write)(const Root&),
                 bool (*written)(const Root&) = nullptr) {
  Key<Root> k;
  k.name = name, k.doc = doc;
  k.read = read, k.write = write, k.type = type, k.written = written;
  return k;
}

// Keys of a table, for the unknown-key check.
template <class Root>
std::vector<std::string_view> names_of(std::span<const Key<Root>> keys) {
  std::vector<std::string_view> out;
  for (const Key<Root>& k : keys) out.push_back(k.name);
  return out;
}

// Every row present in r's object, into out.
template <class Root>
void read_keys(const Reader& r, std::span<const Key<Root>> keys, Root& out) {
  for (const Key<Root>& k : keys) {
    if (!r.has(std::string(k.name))) continue;
    if (k.read)
      k.read(r, std::string(k.name), out);
    else
      r.read(std::string(k.name), k.at(out), k.limits, k.choices);
  }
}

template <class Root>
json write_keys(std::span<const Key<Root>> keys, const Root& in) {
  json out = json::object();
  Root copy = in;  // rows point into a Root they may write
  for (const Key<Root>& k : keys)
    if (!k.written || k.written(in)) out[std::string(k.name)] = k.write ? k.write(in) : value_json(k.at(copy), k.choices);
  return out;
}

// The documentation's table rows: | key | type | unit | range | default | meaning |
template <class Root>
std::string document_keys(std::span<const Key<Root>> keys, const Root& defaults) {
  std::string out;
  Root copy = defaults;
  for (const Key<Root>& k : keys) {
    const bool custom = k.read != nullptr;
    const std::string type = custom ? std::string(k.type) : type_text(k.at(copy), k.choices);
    const std::string range = custom ? "" : limits_text(k.at(copy), k.limits);
    const json fallback = k.write ? k.write(defaults) : value_json(k.at(copy), k.choices);
    const std::string shown = fallback == json("") ? "none" : "`" + fallback.dump() + "`";
    out += "| `" + std::string(k.name) + "` | " + type + " | " + std::string(k.unit) + " | " + range + " | " + shown +
           " | " + std::string(k.doc) + " |\n";
  }
  return out;
}

}  // namespace hairlod::scene_keys
