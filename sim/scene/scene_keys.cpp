#include "sim/scene/scene_keys.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace hairlod::scene_keys {
namespace {

// Optimal string alignment distance: Levenshtein plus adjacent
// transpositions, so "strnads" is one edit from "strands".
int edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<int>> d(a.size() + 1, std::vector<int>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = static_cast<int>(i);
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

// A number is shown by value ("not 2.5"), anything else by type.
std::string shown(const json& v) { return v.is_number() ? v.dump() : describe_type(v); }

std::string interval(Limits b) {
  return (b.lo_open ? "(" : "[") + show(b.lo) + ", " + show(b.hi) + (b.hi_open ? ")" : "]");
}

double number(const Reader& r, const json& v, const std::string& key, Limits b) {
  if (!v.is_number()) r.error(key_quoted(key) + " must be a number, not " + describe_type(v));
  const double x = v.get<double>();
  const bool above = b.lo_open ? x > b.lo : x >= b.lo;
  const bool below = b.hi_open ? x < b.hi : x <= b.hi;
  if (std::isfinite(x) && above && below) return x;
  if (!std::isfinite(x)) r.error(key_quoted(key) + " must be finite");
  if (b.hi == kInf) r.error(key_quoted(key) + " = " + show(x) + " must be " + (b.lo_open ? "> " : ">= ") + show(b.lo));
  r.error(key_quoted(key) + " = " + show(x) + " is outside " + interval(b));
}

std::int64_t integer(const Reader& r, const json& v, const std::string& key, Limits b) {
  const auto lo = std::int64_t(b.lo), hi = std::int64_t(b.hi);
  if (!v.is_number_integer()) r.error(key_quoted(key) + " must be an integer, not " + shown(v));
  // An unsigned value beyond int64 is out of any range we use.
  const bool huge = v.is_number_unsigned() && v.get<std::uint64_t>() > std::uint64_t(hi);
  const std::int64_t x = huge ? hi : v.get<std::int64_t>();
  if (huge || x < lo || x > hi)
    r.error(key_quoted(key) + " = " + v.dump() + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return x;
}

std::string element(const std::string& key, std::size_t i) { return key + "[" + std::to_string(i) + "]"; }

}  // namespace

std::optional<std::string_view> closest_key(std::string_view typo, std::span<const std::string_view> known) {
  // A key is compared whole and cut at each '_' too, because the common slip
  // is to drop the unit ("length" for "length_m", "airfriction" for
  // "air_friction_n_s_per_m"). Allowing one edit per four characters, at
  // most two, keeps short keys from matching everything.
  std::optional<std::string_view> best;
  int best_distance = std::numeric_limits<int>::max();
  for (std::string_view key : known) {
    for (std::size_t cut = 1; cut <= key.size(); ++cut) {
      if (cut < key.size() && key[cut] != '_') continue;
      const std::string_view form = key.substr(0, cut);
      const int allowed = std::min<int>(2, static_cast<int>(form.size()) / 4);
      const int distance = edit_distance(typo, form);
      if (distance <= allowed && distance < best_distance) {
        best = key;
        best_distance = distance;
      }
    }
  }
  return best;
}

std::string describe_type(const json& v) {
  if (v.is_null()) return "null";
  const std::string type = v.type_name();
  return (type == "object" || type == "array" ? "an " : "a ") + type;
}

std::string show(double v) { return json(v).dump(); }

std::string key_quoted(const std::string& key) { return "\"" + key + "\""; }

Reader::Reader(const std::string& label, const json& value, std::string path)
    : label_(label), obj_(value), path_(std::move(path)) {
  if (!obj_.is_object()) error((path_.empty() ? std::string("the scene") : std::string(key_quoted(path_))) + " must be an object, not " +
                               describe_type(obj_));
}

void Reader::error(const std::string& msg) const { fail(label_, msg); }

void Reader::check_known(std::span<const std::string_view> known) const {
  for (const auto& item : obj_.items()) {
    const std::string& key = item.key();
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    std::string msg = "unknown key " + key_quoted(full(key));
    if (auto guess = closest_key(key, known)) msg += " (did you mean " + key_quoted(full(std::string(*guess))) + "?)";
    error(msg);
  }
}

Reader Reader::child(const std::string& key) const {
  static const json empty = json::object();
  return Reader(label_, has(key) ? at(key) : empty, full(key));
}

const json& Reader::array(const std::string& key, int size) const {
  const json& v = at(key);
  const std::string path = full(key);
  if (!v.is_array()) error(key_quoted(path) + " must be an array, not " + describe_type(v));
  if (size >= 0 && v.size() != std::size_t(size))
    error(key_quoted(path) + " must have " + std::to_string(size) + " elements, not " + std::to_string(v.size()));
  return v;
}

void Reader::read(const std::string& key, Value value, Limits limits, std::span<const std::string_view> choices) const {
  const json& v = at(key);
  const std::string path = full(key);
  std::visit(
      [&](auto p) {
        using T = decltype(p);
        if constexpr (std::is_same_v<T, double*>) {
          *p = number(*this, v, path, limits);
        } else if constexpr (std::is_same_v<T, int*>) {
          *p = int(integer(*this, v, path, limits));
        } else if constexpr (std::is_same_v<T, std::uint64_t*>) {
          if (!v.is_number_integer() || (!v.is_number_unsigned() && v.get<std::int64_t>() < 0))
            error(key_quoted(path) + " must be a non-negative integer, not " + shown(v));
          *p = v.get<std::uint64_t>();
        } else if constexpr (std::is_same_v<T, bool*>) {
          if (!v.is_boolean()) error(key_quoted(path) + " must be true or false, not " + describe_type(v));
          *p = v.get<bool>();
        } else if constexpr (std::is_same_v<T, Eigen::Vector3d*>) {
          const json& a = array(key, 3);
          for (int i = 0; i < 3; ++i) (*p)[i] = number(*this, a[i], element(path, i), limits);
        } else if constexpr (std::is_same_v<T, std::array<int, 2>*>) {
          const json& a = array(key, 2);
          for (int i = 0; i < 2; ++i) (*p)[i] = int(integer(*this, a[i], element(path, i), limits));
        } else if constexpr (std::is_same_v<T, std::vector<int>*>) {
          const json& a = array(key);
          p->clear();
          for (std::size_t i = 0; i < a.size(); ++i) p->push_back(int(integer(*this, a[i], element(path, i), limits)));
        } else {
          static_assert(std::is_same_v<T, EnumValue>);
          if (!v.is_string()) error(key_quoted(path) + " must be a string, not " + describe_type(v));
          const auto it = std::find(choices.begin(), choices.end(), v.get<std::string>());
          if (it != choices.end()) {
            p.set(p.at, int(it - choices.begin()));
            return;
          }
          std::string names;
          for (std::string_view n : choices) names += (names.empty() ? "" : ", ") + std::string(n);
          error(key_quoted(path) + " = " + v.dump() + " is not one of: " + names);
        }
      },
      value);
}

json value_json(Value value, std::span<const std::string_view> choices) {
  return std::visit(
      [&](auto p) -> json {
        using T = decltype(p);
        if constexpr (std::is_same_v<T, EnumValue>)
          return std::string(choices[std::size_t(p.get(p.at))]);
        else if constexpr (std::is_same_v<T, Eigen::Vector3d*>)
          return json::array({p->x(), p->y(), p->z()});
        else
          return *p;
      },
      value);
}

std::string type_text(Value value, std::span<const std::string_view> choices) {
  return std::visit(
      [&](auto p) -> std::string {
        using T = decltype(p);
        if constexpr (std::is_same_v<T, double*>) return "number";
        if constexpr (std::is_same_v<T, int*>) return "integer";
        if constexpr (std::is_same_v<T, std::uint64_t*>) return "integer >= 0 (64 bits)";
        if constexpr (std::is_same_v<T, bool*>) return "true or false";
        if constexpr (std::is_same_v<T, Eigen::Vector3d*>) return "[x, y, z]";
        if constexpr (std::is_same_v<T, std::array<int, 2>*>) return "[integer, integer]";
        if constexpr (std::is_same_v<T, std::vector<int>*>) return "list of integers";
        if constexpr (std::is_same_v<T, EnumValue>) {
          std::string names;
          for (std::string_view n : choices) names += (names.empty() ? "" : ", ") + std::string(n);
          return "one of: " + names;
        }
        return "";
      },
      value);
}

std::string limits_text(Value value, Limits b) {
  const bool counted = std::holds_alternative<int*>(value) || std::holds_alternative<std::array<int, 2>*>(value) ||
                       std::holds_alternative<std::vector<int>*>(value);
  const bool numeric = counted || std::holds_alternative<double*>(value) ||
                       std::holds_alternative<Eigen::Vector3d*>(value);
  if (!numeric || (b.lo == -kInf && b.hi == kInf)) return "";
  if (b.hi == kInf) return std::string(b.lo_open ? "> " : ">= ") + show(b.lo);
  if (counted) return std::to_string(std::int64_t(b.lo)) + " .. " + std::to_string(std::int64_t(b.hi));
  return interval(b);
}

}  // namespace hairlod::scene_keys
