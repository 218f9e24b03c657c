#include "sim/scene/scene.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <span>
#include <utility>

#include "core/error.h"
#include "core/machine.h"

namespace hairlod {

using nlohmann::json;

namespace {

// Names indexed by the enum's value: the kAll* arrays list every value in
// declaration order, checked here, so a table and its enum cannot drift.
template <class E, std::size_t N>
consteval bool in_order(const E (&all)[N]) {
  for (std::size_t i = 0; i < N; ++i)
    if (static_cast<std::size_t>(all[i]) != i) return false;
  return true;
}

template <class E, std::size_t N>
std::optional<E> parse_enum(std::string_view text, const E (&all)[N], std::string_view (*name)(E)) {
  for (E v : all)
    if (name(v) == text) return v;
  return std::nullopt;
}

constexpr std::string_view kRepresentationNames[] = {"strands", "clusters"};
constexpr std::string_view kMotionPresetNames[] = {"none", "shake", "nod", "turn"};
constexpr std::string_view kIntegratorNames[] = {"paper", "verlet", "implicit_euler", "xpbd", "ftl"};
constexpr std::string_view kContactModelNames[] = {"paper", "projection"};
constexpr std::string_view kScalpCollisionNames[] = {"none", "paper_exhaustive", "paper_binary_search",
                                                     "bvh",  "sdf_grid",         "swept"};
constexpr std::string_view kLevelChoiceNames[] = {"by_distance", "by_width", "strands", "clusters", "strips"};
constexpr std::string_view kHairCollisionNames[] = {"none", "paper_exhaustive", "paper_strand_boxes", "uniform_grid"};

static_assert(in_order(kAllRepresentations) && std::size(kRepresentationNames) == std::size(kAllRepresentations));
static_assert(in_order(kAllMotionPresets) && std::size(kMotionPresetNames) == std::size(kAllMotionPresets));
static_assert(in_order(kAllIntegrators) && std::size(kIntegratorNames) == std::size(kAllIntegrators));
static_assert(in_order(kAllContactModels) && std::size(kContactModelNames) == std::size(kAllContactModels));
static_assert(in_order(kAllScalpCollisions) && std::size(kScalpCollisionNames) == std::size(kAllScalpCollisions));
static_assert(in_order(kAllLevelChoices) && std::size(kLevelChoiceNames) == std::size(kAllLevelChoices));
static_assert(in_order(kAllHairCollisions) && std::size(kHairCollisionNames) == std::size(kAllHairCollisions));

// The scene's spelling of integrators/integrator_name, checked against kIntegratorNames.
std::string_view integrator_label(Integrator v) { return kIntegratorNames[static_cast<int>(v)]; }

}  // namespace

std::string_view representation_name(Representation v) { return kRepresentationNames[static_cast<int>(v)]; }
std::string_view motion_preset_name(MotionPreset v) { return kMotionPresetNames[static_cast<int>(v)]; }
std::string_view contact_model_name(ContactModel v) { return kContactModelNames[static_cast<int>(v)]; }
std::string_view scalp_collision_name(ScalpCollision v) { return kScalpCollisionNames[static_cast<int>(v)]; }
std::string_view collision_surface_name(CollisionSurface v) { return v == CollisionSurface::head ? "head" : "scalp"; }
std::string_view level_choice_name(LevelChoice v) { return kLevelChoiceNames[static_cast<int>(v)]; }
std::string_view hair_collision_name(HairCollision v) { return kHairCollisionNames[static_cast<int>(v)]; }

std::optional<Representation> parse_representation(std::string_view text) {
  return parse_enum(text, kAllRepresentations, representation_name);
}
std::optional<MotionPreset> parse_motion_preset(std::string_view text) {
  return parse_enum(text, kAllMotionPresets, motion_preset_name);
}
std::optional<Integrator> parse_integrator(std::string_view text) {
  return parse_enum(text, kAllIntegrators, integrator_label);
}
std::optional<ContactModel> parse_contact_model(std::string_view text) {
  return parse_enum(text, kAllContactModels, contact_model_name);
}
std::optional<ScalpCollision> parse_scalp_collision(std::string_view text) {
  return parse_enum(text, kAllScalpCollisions, scalp_collision_name);
}
std::optional<HairCollision> parse_hair_collision(std::string_view text) {
  return parse_enum(text, kAllHairCollisions, hair_collision_name);
}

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

// The known key a typo most likely meant, if it is an obvious one. A key is
// compared whole and cut at each '_' too, because the common slip is to drop
// the unit ("length" for "length_m", "airfriction" for
// "air_friction_n_s_per_m"). Allowing one edit per four characters, at most
// two, keeps short keys from matching everything.
std::optional<std::string_view> closest_key(std::string_view typo, std::span<const std::string_view> known) {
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

// "a string", "an array", "null": what a value was instead of what we wanted.
std::string describe_type(const json& v) {
  if (v.is_null()) return "null";
  const std::string type = v.type_name();
  return (type == "object" || type == "array" ? "an " : "a ") + type;
}

// Shortest text that reads back to the same double.
std::string show(double v) { return json(v).dump(); }

std::string quoted(const std::string& key) { return "\"" + key + "\""; }

// An interval of allowed doubles; infinite hi means unbounded.
struct Bounds {
  double lo, hi;
  bool lo_open, hi_open;
};
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr Bounds kPositive{0.0, kInf, true, true};
constexpr Bounds kNonNegative{0.0, kInf, false, true};
constexpr Bounds kAnyFinite{-kInf, kInf, true, true};
constexpr Bounds closed(double lo, double hi) { return {lo, hi, false, false}; }
constexpr Bounds left_open(double lo, double hi) { return {lo, hi, true, false}; }

struct IntRange {
  std::int64_t lo, hi;
};

// One JSON object of the scene at a key path ("" for the top, "hair",
// "motion.keyframes[2]"), its keys checked against the known ones on
// construction. read() leaves a field at its default when the key is absent.
class Section {
 public:
  Section(const std::string& label, const json& value, std::string path, std::initializer_list<std::string_view> known)
      : label_(label), obj_(value), path_(std::move(path)) {
    if (!obj_.is_object()) error(where() + " must be an object, not " + describe_type(obj_));
    const std::vector<std::string_view> keys(known);
    for (const auto& item : obj_.items()) {
      const std::string& key = item.key();
      if (std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
      std::string msg = "unknown key " + quoted(full(key));
      if (auto guess = closest_key(key, keys)) msg += " (did you mean " + quoted(full(std::string(*guess))) + "?)";
      error(msg);
    }
  }

  bool has(const std::string& key) const { return obj_.contains(key); }
  const json& at(const std::string& key) const { return obj_.at(key); }
  std::string full(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  // The object under key (an empty one when absent).
  Section section(const std::string& key, std::initializer_list<std::string_view> known) const {
    static const json empty = json::object();
    return Section(label_, has(key) ? at(key) : empty, full(key), known);
  }

  [[noreturn]] void error(const std::string& msg) const { fail(label_, msg); }

  void read(const std::string& key, double& out, Bounds b) const {
    if (has(key)) out = number(at(key), full(key), b);
  }
  void read(const std::string& key, int& out, IntRange r) const {
    if (has(key)) out = static_cast<int>(integer(at(key), full(key), r));
  }
  void read(const std::string& key, std::uint64_t& out) const {
    if (!has(key)) return;
    const json& v = at(key);
    if (!v.is_number_integer() || (!v.is_number_unsigned() && v.get<std::int64_t>() < 0))
      error(quoted(full(key)) + " must be a non-negative integer, not " + shown(v));
    out = v.get<std::uint64_t>();
  }
  void read(const std::string& key, Eigen::Vector3d& out) const {
    if (!has(key)) return;
    const json& v = array(at(key), full(key), 3);
    for (int i = 0; i < 3; ++i) out[i] = number(v[i], full(key) + "[" + std::to_string(i) + "]", kAnyFinite);
  }
  template <class E, std::size_t N>
  void read(const std::string& key, E& out, const E (&all)[N], std::string_view (*name)(E)) const {
    if (!has(key)) return;
    const json& v = at(key);
    if (!v.is_string()) error(quoted(full(key)) + " must be a string, not " + describe_type(v));
    if (auto e = parse_enum(v.get<std::string>(), all, name)) {
      out = *e;
      return;
    }
    std::string names;
    for (E e : all) names += (names.empty() ? "" : ", ") + std::string(name(e));
    error(quoted(full(key)) + " = " + v.dump() + " is not one of: " + names);
  }

  double number(const json& v, const std::string& key, Bounds b) const {
    if (!v.is_number()) error(quoted(key) + " must be a number, not " + describe_type(v));
    const double x = v.get<double>();
    const bool above = b.lo_open ? x > b.lo : x >= b.lo;
    const bool below = b.hi_open ? x < b.hi : x <= b.hi;
    if (std::isfinite(x) && above && below) return x;
    if (!std::isfinite(x)) error(quoted(key) + " must be finite");
    if (b.hi == kInf) error(quoted(key) + " = " + show(x) + " must be " + (b.lo_open ? "> " : ">= ") + show(b.lo));
    error(quoted(key) + " = " + show(x) + " is outside " + (b.lo_open ? "(" : "[") + show(b.lo) + ", " + show(b.hi) +
          (b.hi_open ? ")" : "]"));
  }

  std::int64_t integer(const json& v, const std::string& key, IntRange r) const {
    if (!v.is_number_integer()) error(quoted(key) + " must be an integer, not " + shown(v));
    // An unsigned value beyond int64 is out of any range we use.
    const bool huge = v.is_number_unsigned() && v.get<std::uint64_t>() > std::uint64_t(r.hi);
    const std::int64_t x = huge ? r.hi : v.get<std::int64_t>();
    if (huge || x < r.lo || x > r.hi)
      error(quoted(key) + " = " + v.dump() + " is outside [" + std::to_string(r.lo) + ", " + std::to_string(r.hi) +
            "]");
    return x;
  }

  // The array at key, of exactly `size` elements when size >= 0.
  const json& array(const json& v, const std::string& key, int size = -1) const {
    if (!v.is_array()) error(quoted(key) + " must be an array, not " + describe_type(v));
    if (size >= 0 && v.size() != std::size_t(size))
      error(quoted(key) + " must have " + std::to_string(size) + " elements, not " + std::to_string(v.size()));
    return v;
  }

  const std::string& label() const { return label_; }

 private:
  std::string where() const { return path_.empty() ? "the scene" : quoted(path_); }
  // A number is shown by value ("not 2.5"), anything else by type.
  static std::string shown(const json& v) { return v.is_number() ? v.dump() : describe_type(v); }

  const std::string& label_;
  const json& obj_;
  std::string path_;
};

void read_hair(const Section& top, HairSpec& hair) {
  const Section s = top.section("hair", {"strands", "masses", "length_m", "strand_mass_kg", "stiffness_n_per_m",
                                         "spring_damping_n_s_per_m", "bending_n_per_m", "representation", "seed"});
  s.read("strands", hair.strands, IntRange{1, 1'000'000});
  s.read("masses", hair.masses, IntRange{2, 10'000});
  s.read("length_m", hair.length_m, kPositive);
  s.read("strand_mass_kg", hair.strand_mass_kg, kPositive);
  s.read("stiffness_n_per_m", hair.stiffness_n_per_m, kPositive);
  s.read("spring_damping_n_s_per_m", hair.spring_damping_n_s_per_m, kNonNegative);
  s.read("bending_n_per_m", hair.bending_n_per_m, kNonNegative);
  s.read("representation", hair.representation, kAllRepresentations, representation_name);
  s.read("seed", hair.seed);
}

void read_keyframes(const Section& motion, std::vector<Keyframe>& keyframes) {
  for (const char* key : {"preset", "amplitude_deg", "frequency_hz"})
    if (motion.has(key))
      motion.error(quoted(motion.full(key)) + " cannot be combined with " + quoted(motion.full("keyframes")) +
                   ": give a preset or keyframes");
  const std::string path = motion.full("keyframes");
  const json& list = motion.array(motion.at("keyframes"), path);
  if (list.empty()) motion.error(quoted(path) + " needs at least one keyframe");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Section s(motion.label(), list[i], path + "[" + std::to_string(i) + "]",
                    {"t_s", "rotation_deg", "translation_m"});
    Keyframe k;
    s.read("t_s", k.t_s, kNonNegative);
    s.read("rotation_deg", k.rotation_deg);
    s.read("translation_m", k.translation_m);
    if (!keyframes.empty() && k.t_s <= keyframes.back().t_s)
      s.error(quoted(s.full("t_s")) + " = " + show(k.t_s) + " must be after the previous keyframe's " +
              show(keyframes.back().t_s) + ": keyframes are sorted strictly by t_s");
    keyframes.push_back(k);
  }
}

void read_motion(const Section& top, MotionSpec& motion) {
  const Section s = top.section("motion", {"preset", "amplitude_deg", "frequency_hz", "keyframes"});
  if (s.has("keyframes")) {
    read_keyframes(s, motion.keyframes);
    return;
  }
  s.read("preset", motion.preset, kAllMotionPresets, motion_preset_name);
  s.read("amplitude_deg", motion.amplitude_deg, closed(0.0, 180.0));
  s.read("frequency_hz", motion.frequency_hz, left_open(0.0, 100.0));
}

void read_forces(const Section& top, ForcesSpec& forces) {
  const Section s = top.section("forces", {"gravity_mps2", "air_friction_n_s_per_m", "scalp_friction_n_s_per_m",
                                           "scalp_absorption_n_s_per_m", "scalp_repulsion_n_s_per_m", "contact", "coulomb_mu"});
  s.read("gravity_mps2", forces.gravity_mps2, closed(0.0, 100.0));
  s.read("air_friction_n_s_per_m", forces.air_friction_n_s_per_m, kNonNegative);
  s.read("scalp_friction_n_s_per_m", forces.scalp_friction_n_s_per_m, kNonNegative);
  s.read("scalp_absorption_n_s_per_m", forces.scalp_absorption_n_s_per_m, kNonNegative);
  s.read("scalp_repulsion_n_s_per_m", forces.scalp_repulsion_n_s_per_m, kNonNegative);
  s.read("contact", forces.contact, kAllContactModels, contact_model_name);
  s.read("coulomb_mu", forces.coulomb_mu, kNonNegative);
}

void read_outputs(const Section& top, OutputsSpec& outputs) {
  const Section s = top.section("outputs", {"frames_every", "render_frames", "render_size"});
  s.read("frames_every", outputs.frames_every, IntRange{1, 1'000'000});
  if (s.has("render_frames")) {
    const std::string path = s.full("render_frames");
    const json& list = s.array(s.at("render_frames"), path);
    for (std::size_t i = 0; i < list.size(); ++i)
      outputs.render_frames.push_back(static_cast<int>(
          s.integer(list[i], path + "[" + std::to_string(i) + "]", IntRange{0, std::numeric_limits<int>::max()})));
  }
  if (s.has("render_size")) {
    const std::string path = s.full("render_size");
    const json& size = s.array(s.at("render_size"), path, 2);
    for (int i = 0; i < 2; ++i)
      outputs.render_size[i] = static_cast<int>(s.integer(size[i], path + "[" + std::to_string(i) + "]", {16, 8192}));
  }
}

void read_render(const Section& top, RenderSpec& r) {
  const Section s = top.section("render", {"level", "clusters_from_m", "strips_from_m", "strands_from_px",
                                           "clusters_from_px", "hysteresis", "kajiya_kay", "fov_deg", "camera"});
  s.read("level", r.level, kAllLevelChoices, level_choice_name);
  s.read("clusters_from_m", r.clusters_from_m, kPositive);
  s.read("strips_from_m", r.strips_from_m, kPositive);
  if (r.strips_from_m <= r.clusters_from_m)
    s.error(quoted(s.full("strips_from_m")) + " = " + show(r.strips_from_m) + " must be more than " +
            quoted(s.full("clusters_from_m")) + " = " + show(r.clusters_from_m));
  s.read("strands_from_px", r.strands_from_px, kPositive);
  s.read("clusters_from_px", r.clusters_from_px, kPositive);
  if (r.clusters_from_px >= r.strands_from_px)
    s.error(quoted(s.full("clusters_from_px")) + " = " + show(r.clusters_from_px) + " must be less than " +
            quoted(s.full("strands_from_px")) + " = " + show(r.strands_from_px));
  s.read("hysteresis", r.hysteresis, Bounds{0.0, 0.5, false, true});
  if (s.has("kajiya_kay")) {
    if (!s.at("kajiya_kay").is_boolean())
      s.error(quoted(s.full("kajiya_kay")) + " must be true or false, not " + describe_type(s.at("kajiya_kay")));
    r.kajiya_kay = s.at("kajiya_kay").get<bool>();
  }
  s.read("fov_deg", r.fov_deg, Bounds{1.0, 150.0, true, true});
  if (!s.has("camera")) return;
  const std::string path = s.full("camera");
  const json& list = s.array(s.at("camera"), path);
  if (list.empty()) s.error(quoted(path) + " needs at least one key (or leave it out to frame the head)");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Section k(s.label(), list[i], path + "[" + std::to_string(i) + "]", {"t_s", "eye_m", "target_m"});
    CameraKey key;
    k.read("t_s", key.t_s, kNonNegative);
    k.read("eye_m", key.eye_m);
    k.read("target_m", key.target_m);
    if ((key.eye_m - key.target_m).norm() < 1e-6) k.error(quoted(k.full("eye_m")) + " is on the target");
    if (!r.camera.empty() && key.t_s <= r.camera.back().t_s)
      k.error(quoted(k.full("t_s")) + " = " + show(key.t_s) + " must be after the previous key's " +
              show(r.camera.back().t_s) + ": camera keys are sorted strictly by t_s");
    r.camera.push_back(key);
  }
}

json vec3_json(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

json motion_json(const MotionSpec& m) {
  if (m.keyframes.empty())
    return {{"preset", motion_preset_name(m.preset)}, {"amplitude_deg", m.amplitude_deg},
            {"frequency_hz", m.frequency_hz}};
  json keyframes = json::array();
  for (const Keyframe& k : m.keyframes)
    keyframes.push_back(json{{"t_s", k.t_s},
                             {"rotation_deg", vec3_json(k.rotation_deg)},
                             {"translation_m", vec3_json(k.translation_m)}});
  return {{"keyframes", keyframes}};
}

json render_json(const RenderSpec& r) {
  json camera = json::array();
  for (const CameraKey& k : r.camera)
    camera.push_back({{"t_s", k.t_s}, {"eye_m", vec3_json(k.eye_m)}, {"target_m", vec3_json(k.target_m)}});
  json out = {{"level", level_choice_name(r.level)}, {"clusters_from_m", r.clusters_from_m},
              {"strips_from_m", r.strips_from_m},    {"strands_from_px", r.strands_from_px},
              {"clusters_from_px", r.clusters_from_px}, {"hysteresis", r.hysteresis},
              {"kajiya_kay", r.kajiya_kay},          {"fov_deg", r.fov_deg}};
  if (!camera.empty()) out["camera"] = camera;
  return out;
}

}  // namespace

Scene parse_scene(const json& j, const std::filesystem::path& base_dir, const std::string& file_label) {
  const Section top(file_label, j, "",
                    {"package", "hair", "motion", "wind", "time", "integrator", "forces", "collision", "outputs",
                     "render", "threads"});
  Scene scene;
  if (!top.has("package")) top.error("missing required key \"package\" (the scalp_tools preprocess output folder)");
  const json& package = top.at("package");
  if (!package.is_string() || package.get<std::string>().empty())
    top.error("\"package\" must be a non-empty string (a folder path), not " +
              (package.is_string() ? std::string("\"\"") : describe_type(package)));
  // base_dir / an absolute path is that path, so a recorded scene reads back the same.
  scene.package = std::filesystem::absolute(base_dir / package.get<std::string>()).lexically_normal();

  read_hair(top, scene.hair);
  read_motion(top, scene.motion);
  top.section("wind", {"velocity_mps"}).read("velocity_mps", scene.wind.velocity_mps);
  const Section time = top.section("time", {"frame_s", "substeps", "duration_s"});
  time.read("frame_s", scene.time.frame_s, left_open(0.0, 1.0));
  time.read("substeps", scene.time.substeps, IntRange{1, 10'000});
  time.read("duration_s", scene.time.duration_s, left_open(0.0, 3600.0));
  top.read("integrator", scene.integrator, kAllIntegrators, integrator_label);
  read_forces(top, scene.forces);
  const Section collision = top.section("collision", {"scalp", "surface", "hair", "hair_tolerance_m", "shell_thickness_m"});
  collision.read("scalp", scene.collision.scalp, kAllScalpCollisions, scalp_collision_name);
  collision.read("surface", scene.collision.surface, kAllCollisionSurfaces, collision_surface_name);
  collision.read("hair", scene.collision.hair, kAllHairCollisions, hair_collision_name);
  collision.read("hair_tolerance_m", scene.collision.hair_tolerance_m, kPositive);
  collision.read("shell_thickness_m", scene.collision.shell_thickness_m, kPositive);
  read_outputs(top, scene.outputs);
  // A render frame past the run's end would be skipped without a word.
  const int frames = scene_frames(scene);
  for (size_t i = 0; i < scene.outputs.render_frames.size(); ++i)
    if (scene.outputs.render_frames[i] > frames)
      top.error("\"outputs.render_frames[" + std::to_string(i) + "]\" = " +
                std::to_string(scene.outputs.render_frames[i]) + " is past the run's last frame, " +
                std::to_string(frames) + " (time.duration_s / time.frame_s)");
  read_render(top, scene.render);
  top.read("threads", scene.threads, IntRange{0, 1024});
  return scene;
}

int scene_threads(const Scene& s) {
  return resolve_threads(s.threads);
}

int scene_frames(const Scene& s) { return std::max(1, int(std::lround(s.time.duration_s / s.time.frame_s))); }

Scene read_scene(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) fail(file, "is a folder, not a scene file");
  std::ifstream in(file);
  if (!in) fail(file, "cannot open the scene file");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    fail(file, std::string("not valid JSON: ") + e.what());
  }
  return parse_scene(j, file.parent_path(), file.string());
}

json scene_to_json(const Scene& s, const std::filesystem::path& written_in) {
  const HairSpec& h = s.hair;
  const ForcesSpec& f = s.forces;
  const CollisionSpec& c = s.collision;
  return {
      {"package", written_in.empty()
                      ? s.package.string()
                      : s.package.lexically_relative(std::filesystem::absolute(written_in).lexically_normal()).string()},
      {"hair",
       {{"strands", h.strands},
        {"masses", h.masses},
        {"length_m", h.length_m},
        {"strand_mass_kg", h.strand_mass_kg},
        {"stiffness_n_per_m", h.stiffness_n_per_m},
        {"spring_damping_n_s_per_m", h.spring_damping_n_s_per_m},
        {"bending_n_per_m", h.bending_n_per_m},
        {"representation", representation_name(h.representation)},
        {"seed", h.seed}}},
      {"motion", motion_json(s.motion)},
      {"wind", {{"velocity_mps", vec3_json(s.wind.velocity_mps)}}},
      {"time", {{"frame_s", s.time.frame_s}, {"substeps", s.time.substeps}, {"duration_s", s.time.duration_s}}},
      {"integrator", integrator_label(s.integrator)},
      {"forces",
       {{"gravity_mps2", f.gravity_mps2},
        {"air_friction_n_s_per_m", f.air_friction_n_s_per_m},
        {"scalp_friction_n_s_per_m", f.scalp_friction_n_s_per_m},
        {"scalp_absorption_n_s_per_m", f.scalp_absorption_n_s_per_m},
        {"scalp_repulsion_n_s_per_m", f.scalp_repulsion_n_s_per_m},
        {"contact", contact_model_name(f.contact)},
        {"coulomb_mu", f.coulomb_mu}}},
      {"collision",
       {{"scalp", scalp_collision_name(c.scalp)},
        {"surface", collision_surface_name(c.surface)},
        {"hair", hair_collision_name(c.hair)},
        {"hair_tolerance_m", c.hair_tolerance_m},
        {"shell_thickness_m", c.shell_thickness_m}}},
      {"outputs",
       {{"frames_every", s.outputs.frames_every},
        {"render_frames", s.outputs.render_frames},
        {"render_size", s.outputs.render_size}}},
      {"render", render_json(s.render)},
      {"threads", s.threads},
  };
}

}  // namespace hairlod
