#include "sim/scene/scene.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <span>

#include "core/error.h"
#include "core/machine.h"
#include "geometry/head_frame.h"
#include "sim/scene/scene_keys.h"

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
constexpr std::string_view kCollisionSurfaceNames[] = {"head", "scalp"};
constexpr std::string_view kHairCollisionNames[] = {"none", "paper_exhaustive", "paper_strand_boxes", "uniform_grid"};
constexpr std::string_view kHairStyleNames[] = {"drape", "combed"};
constexpr std::string_view kRestShapeNames[] = {"geometric", "sag_free"};
static_assert(in_order(kAllHairStyles) && std::size(kHairStyleNames) == std::size(kAllHairStyles));
static_assert(in_order(kAllRestShapes) && std::size(kRestShapeNames) == std::size(kAllRestShapes));

static_assert(in_order(kAllRepresentations) && std::size(kRepresentationNames) == std::size(kAllRepresentations));
static_assert(in_order(kAllMotionPresets) && std::size(kMotionPresetNames) == std::size(kAllMotionPresets));
static_assert(in_order(kAllIntegrators) && std::size(kIntegratorNames) == std::size(kAllIntegrators));
static_assert(in_order(kAllContactModels) && std::size(kContactModelNames) == std::size(kAllContactModels));
static_assert(in_order(kAllScalpCollisions) && std::size(kScalpCollisionNames) == std::size(kAllScalpCollisions));
static_assert(in_order(kAllLevelChoices) && std::size(kLevelChoiceNames) == std::size(kAllLevelChoices));
static_assert(in_order(kAllHairCollisions) && std::size(kHairCollisionNames) == std::size(kAllHairCollisions));
static_assert(in_order(kAllCollisionSurfaces) && std::size(kCollisionSurfaceNames) == std::size(kAllCollisionSurfaces));

// The scene's spelling of integrators/integrator_name, checked against kIntegratorNames.
std::string_view integrator_label(Integrator v) { return kIntegratorNames[static_cast<int>(v)]; }

}  // namespace

std::string_view representation_name(Representation v) { return kRepresentationNames[static_cast<int>(v)]; }
std::string_view motion_preset_name(MotionPreset v) { return kMotionPresetNames[static_cast<int>(v)]; }
std::string_view contact_model_name(ContactModel v) { return kContactModelNames[static_cast<int>(v)]; }
std::string_view scalp_collision_name(ScalpCollision v) { return kScalpCollisionNames[static_cast<int>(v)]; }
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

std::string_view collision_surface_name(CollisionSurface v) { return kCollisionSurfaceNames[static_cast<int>(v)]; }

int skeletons_per_segment(const Scene& s) { return s.representation == Representation::clusters ? 3 : 1; }

namespace {

using namespace scene_keys;

// The items of motion.keyframes and render.camera.
const Key<Keyframe> kKeyframeKeys[] = {
    key<&Keyframe::t_s>("t_s", "s", kNonNegative, "when the head is in this pose"),
    key<&Keyframe::rotation_deg>("rotation_deg", "deg", kAnyFinite,
                                 "XYZ Euler angles, R = Rz Ry Rx (x first), about the head frame's origin"),
    key<&Keyframe::translation_m>("translation_m", "m", kAnyFinite, "the head's translation"),
};
const Key<CameraKey> kCameraKeys[] = {
    key<&CameraKey::t_s>("t_s", "s", kNonNegative, "when the camera is here"),
    key<&CameraKey::eye_m>("eye_m", "m", kAnyFinite, "the camera's position, world frame"),
    key<&CameraKey::target_m>("target_m", "m", kAnyFinite, "the point it looks at, world frame"),
};

// A list of objects, each read with `keys` and checked by `check`, sorted strictly by t_s when they have one.
template <class Item, std::size_t N>
std::vector<Item> read_list(const Reader& r, const std::string& name, const Key<Item> (&keys)[N],
                            const std::string& empty_message, const std::string& what,
                            std::type_identity_t<void (*)(const Reader&, const Item&)> check = nullptr) {
  const json& list = r.array(name);
  const std::string path = r.full(name);
  if (list.empty()) r.error(key_quoted(path) + " " + empty_message);
  std::vector<Item> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Reader item(r.label(), list[i], path + "[" + std::to_string(i) + "]");
    item.check_known(names_of<Item>(keys));
    Item x;
    read_keys<Item>(item, keys, x);
    if (check) check(item, x);
    if constexpr (requires { x.t_s; })
      if (!out.empty() && x.t_s <= out.back().t_s)
        item.error(key_quoted(item.full("t_s")) + " = " + show(x.t_s) + " must be after the previous " + what +
                   "'s " + show(out.back().t_s) + ": " + what + "s are sorted strictly by t_s");
    out.push_back(x);
  }
  return out;
}

template <class Item, std::size_t N>
json list_json(const std::vector<Item>& items, const Key<Item> (&keys)[N]) {
  json out = json::array();
  for (const Item& x : items) out.push_back(write_keys<Item>(keys, x));
  return out;
}

bool preset_motion(const Scene& s) { return s.motion.keyframes.empty(); }

Key<Scene> only_for_presets(Key<Scene> k) {
  k.written = preset_motion;
  return k;
}

void read_keyframes(const Reader& r, const std::string& name, Scene& s) {
  for (const char* preset_key : {"preset", "amplitude_deg", "frequency_hz"})
    if (r.has(preset_key))
      r.error(key_quoted(r.full(preset_key)) + " cannot be combined with " + key_quoted(r.full(name)) +
              ": give a preset or keyframes");
  s.motion.keyframes = read_list(r, name, kKeyframeKeys, "needs at least one keyframe", "keyframe");
}

void read_camera(const Reader& r, const std::string& name, Scene& s) {
  s.render.camera = read_list(r, name, kCameraKeys, "needs at least one key (or leave it out to frame the head)",
                              "camera key", [](const Reader& item, const CameraKey& c) {
                                if ((c.eye_m - c.target_m).norm() < 1e-6)
                                  item.error(key_quoted(item.full("eye_m")) + " is on the target");
                              });
}

// The package path: a string here, made absolute against the scene's folder
// by parse_scene and relative to the recording's folder by scene_to_json.
void read_package_path(const Reader& r, const std::string& name, Scene& s) {
  const json& v = r.at(name);
  if (!v.is_string() || v.get<std::string>().empty())
    r.error("\"package\" must be a non-empty string (a folder path), not " +
            (v.is_string() ? std::string("\"\"") : describe_type(v)));
  s.package = v.get<std::string>();
}

const Key<Scene> kTopKeys[] = {
    custom<Scene>("package", "string (a folder)",
                  "required: the scalp_tools preprocess output folder, relative to the scene file", read_package_path,
                  [](const Scene& s) { return json(s.package.string()); }),
    choice<&Scene::integrator>("integrator", kIntegratorNames,
                               "paper (semi-implicit Euler), verlet, implicit_euler, xpbd, ftl "
                               "(follow-the-leader): sim/physics/integrators.h"),
    key<&Scene::threads>("threads", "", closed(0, 1024),
                         "at most this many threads (0: every core); each frame runs on them or on one, "
                         "whichever is measured faster; the frames do not depend on it"),
};

const Key<HairRegion> kRegionKeys[] = {
    key<&HairRegion::from_deg>("from_deg", "deg", closed(-180, 180),
                               "the region's first azimuth about the head's vertical (0 front, +90 its left, +-180 back)"),
    key<&HairRegion::to_deg>("to_deg", "deg", closed(-180, 180), "its last (through the back when less than from_deg)"),
    key<&HairRegion::length_m>("length_m", "m", kPositive, "the strands' length there"),
    key<&HairRegion::curl_amplitude_m>("curl_amplitude_m", "m", kNonNegative, "their wave's amplitude"),
    key<&HairRegion::curl_period_m>("curl_period_m", "m", kPositive, "its period"),
};

void read_regions(const Reader& r, const std::string& name, Scene& s) {
  s.hair.regions = read_list(r, name, kRegionKeys, "needs at least one region (or leave it out)", "region");
}

const Key<Scene> kHairKeys[] = {
    key<&Scene::hair, &GrowParams::strands>("strands", "", closed(1, 1e6),
                                            "base skeletons, one per root of a seeded shuffle of the package's"),
    key<&Scene::hair, &GrowParams::masses>("masses", "", closed(2, 1e4), "masses per skeleton (the paper's 80)"),
    key<&Scene::hair, &GrowParams::length_m>("length_m", "m", kPositive, "rest length of a skeleton"),
    key<&Scene::hair, &GrowParams::strand_mass_kg>("strand_mass_kg", "kg", kPositive, "total mass of a skeleton"),
    key<&Scene::physics, &HairPhysics::stiffness_n_per_m>("stiffness_n_per_m", "N/m", kPositive,
                                                          "Hooke spring between consecutive masses"),
    key<&Scene::physics, &HairPhysics::spring_damping_n_s_per_m>("spring_damping_n_s_per_m", "N s/m", kNonNegative,
                                                                 "along each spring, on the relative velocity"),
    key<&Scene::physics, &HairPhysics::bending_n_per_m>("bending_n_per_m", "N/m", kNonNegative,
                                                        "spring between masses i and i + 2 (0: the paper's, none); ftl "
                                                        "takes it explicitly and refuses more than 0.5 m / dt^2 "
                                                        "(m a mass, dt the substep), past which it kinks the hair"),
    choice<&Scene::representation>("representation", kRepresentationNames,
                                   "strands: a skeleton per root; clusters: three per root (the paper's cylinders)"),
    key<&Scene::hair, &GrowParams::seed>("seed", "", kAnyFinite, "every random choice in growing the hair"),
    choice<&Scene::hair, &GrowParams::style>("style", kHairStyleNames,
                                             "drape (the paper's scenes: downhill, then hanging, settled) or "
                                             "combed (a hairstyle from a comb field: sim/scene/grow_skeletons.h)"),
    key<&Scene::hair, &GrowParams::parting_x_m>("parting_x_m", "m", kAnyFinite, "combed: the side parting's x"),
    key<&Scene::hair, &GrowParams::curl_amplitude_m>("curl_amplitude_m", "m", kNonNegative,
                                                     "combed: the wave's amplitude (0: straight)"),
    key<&Scene::hair, &GrowParams::curl_period_m>("curl_period_m", "m", kPositive, "combed: the wave's period"),
    choice<&Scene::hair, &GrowParams::rest_shape>(
        "rest_shape", kRestShapeNames,
        "combed hair and grooms: the shape force's rest, geometric (the style; it sags) or sag_free (solved so "
        "the style is at rest under gravity: sim/physics/rest_shape.h)"),
    custom<Scene>("regions", "list of regions (below)",
                  "combed: regions of the scalp by the root's azimuth with their own length and wave; the first "
                  "holding a root applies, the keys above elsewhere",
                  read_regions, [](const Scene& s) { return list_json(s.hair.regions, kRegionKeys); },
                  [](const Scene& s) { return !s.hair.regions.empty(); }),
    key<&Scene::physics, &HairPhysics::shape_stiffness_n_per_m>(
        "shape_stiffness_n_per_m", "N/m", kNonNegative,
        "combed hair and grooms (ftl only): the zero-length spring to each mass's place in the style"),
    key<&Scene::physics, &HairPhysics::shape_damping_ratio>(
        "shape_damping_ratio", "", kNonNegative,
        "its damping, as a fraction of the critical damping of one mass on its shape spring"),
};

// The groom's file: a path relative to the scene's folder, as the package's.
void read_groom_file(const Reader& r, const std::string& name, Scene& s) {
  const json& v = r.at(name);
  if (!v.is_string() || v.get<std::string>().empty())
    r.error(key_quoted(r.full(name)) + " must be a non-empty string (a .hair or .data file), not " + describe_type(v));
  s.groom.file = v.get<std::string>();
}

void read_groom_units(const Reader& r, const std::string& name, Scene& s) {
  const json& v = r.at(name);
  if (!v.is_string() || !parse_unit(v.get<std::string>()))
    r.error(key_quoted(r.full(name)) + " must be a unit's name (m, cm, mm, in, ...), not " + v.dump());
  s.groom.units = v.get<std::string>();
}

const Key<Scene> kGroomKeys[] = {
    custom<Scene>("file", "string (a file)",
                  "a groom made elsewhere, .hair (Cem Yuksel's HAIR) or .data (USC-HairSalon), relative to the "
                  "scene file; instead of growing the hair (hair.strands and hair.length_m are then unused)",
                  read_groom_file, [](const Scene& s) { return json(s.groom.file.string()); },
                  [](const Scene& s) { return !s.groom.file.empty(); }),
    custom<Scene>("units", "string", "the groom's unit; without, its head's (the package's manifest)",
                  read_groom_units, [](const Scene& s) { return json(s.groom.units); },
                  [](const Scene& s) { return !s.groom.units.empty(); }),
    key<&Scene::groom, &GroomSpec::on_scalp_m>("on_scalp_m", "m", kNonNegative,
                                               "a root this near the scalp is bound to it"),
    key<&Scene::groom, &GroomSpec::on_head_m>("on_head_m", "m", kNonNegative,
                                              "else a root this near the head is bound to the head; farther, dropped"),
    key<&Scene::groom, &GroomSpec::drop_off_scalp>("drop_off_scalp", "", kAnyFinite,
                                                   "drop the strands bound to the head too"),
};

const Key<Scene> kMotionKeys[] = {
    only_for_presets(choice<&Scene::motion, &MotionSpec::preset>(
        "preset", kMotionPresetNames, "none; shake (no), nod (yes) or turn: a sine about one axis")),
    only_for_presets(key<&Scene::motion, &MotionSpec::amplitude_deg>("amplitude_deg", "deg", closed(0, 180),
                                                                     "the preset's amplitude")),
    only_for_presets(key<&Scene::motion, &MotionSpec::frequency_hz>("frequency_hz", "Hz", left_open(0, 100),
                                                                    "the preset's frequency")),
    custom<Scene>("keyframes", "list of keyframes (below)",
                  "poses the head moves through linearly (slerp), held before the first and after the last; "
                  "instead of a preset",
                  read_keyframes, [](const Scene& s) { return list_json(s.motion.keyframes, kKeyframeKeys); },
                  [](const Scene& s) { return !s.motion.keyframes.empty(); }),
};

const Key<Scene> kWindKeys[] = {
    key<&Scene::physics, &HairPhysics::wind_mps>("velocity_mps", "m/s", kAnyFinite,
                                                 "the air's velocity, world frame (air friction acts on v - wind)"),
};

const Key<Scene> kTimeKeys[] = {
    key<&Scene::time, &TimeSpec::frame_s>("frame_s", "s", left_open(0, 1), "one output frame"),
    key<&Scene::time, &TimeSpec::substeps>("substeps", "", closed(1, 1e4), "integration steps per frame"),
    key<&Scene::time, &TimeSpec::duration_s>("duration_s", "s", left_open(0, 3600), "the run's length"),
};

const Key<Scene> kForcesKeys[] = {
    key<&Scene::physics, &HairPhysics::gravity_mps2>("gravity_mps2", "m/s2", closed(0, 100), "along the world's -Y"),
    key<&Scene::physics, &HairPhysics::air_friction_n_s_per_m>("air_friction_n_s_per_m", "N s/m", kNonNegative,
                                                               "F = -c (v - wind)"),
    key<&Scene::physics, &HairPhysics::scalp_friction_n_s_per_m>(
        "scalp_friction_n_s_per_m", "N s/m", kNonNegative, "the paper's response: along the velocity before contact"),
    key<&Scene::physics, &HairPhysics::scalp_absorption_n_s_per_m>(
        "scalp_absorption_n_s_per_m", "N s/m", kNonNegative, "the paper's response: along the velocity before contact"),
    key<&Scene::physics, &HairPhysics::scalp_repulsion_n_s_per_m>(
        "scalp_repulsion_n_s_per_m", "N s/m", kNonNegative, "the paper's response: against the velocity before contact"),
    choice<&Scene::contact>("contact", kContactModelNames,
                            "paper (its three forces) or projection (onto the surface, Coulomb friction)"),
    key<&Scene::physics, &HairPhysics::coulomb_mu>("coulomb_mu", "", kNonNegative, "the projection's friction"),
};

const Key<Scene> kCollisionKeys[] = {
    choice<&Scene::collision, &CollisionSpec::scalp>("scalp", kScalpCollisionNames,
                                                     "mass against head: sim/physics/scalp_contact.h"),
    choice<&Scene::collision, &CollisionSpec::surface>("surface", kCollisionSurfaceNames,
                                                       "what the masses collide with: the whole head (a grown "
                                                       "strand whose root lies inside it, under a coarse scalp, is "
                                                       "moved out onto it), or the scalp only (the paper's: hair "
                                                       "can enter the head below the hairline)"),
    choice<&Scene::collision, &CollisionSpec::hair>("hair", kHairCollisionNames,
                                                    "hair against hair: the paper's pairs, its strand boxes, or a "
                                                    "uniform grid"),
    key<&Scene::collision, &CollisionSpec::hair_tolerance_m>("hair_tolerance_m", "m", kPositive,
                                                             "masses closer than this are in contact"),
    key<&Scene::shell, &ShellParams::thickness_m>("shell_thickness_m", "m", kPositive,
                                                  "how far behind the surface still counts as on it"),
    key<&Scene::collision, &CollisionSpec::keep_lengths>(
        "keep_lengths", "", kAnyFinite,
        "ftl with projection: a mass whose segment went through the scalp turns about its parent onto the "
        "contact plane at rest length (false: pushed out along the normal, stretching the segment)"),
    key<&Scene::collision, &CollisionSpec::contact_passes>(
        "contact_passes", "", closed(0, 200),
        "after each substep, at most this many rounds of the step's hair pairs pushed apart across their strands and "
        "lengths restored from the roots with the scalp kept outside, instead of the hair response before the step "
        "(sim/physics/contact_passes.h); 0: none"),
    key<&Scene::collision, &CollisionSpec::contact_sweep>(
        "contact_sweep", "", kAnyFinite,
        "with contact_passes: before the rounds, one sweep of follow-the-leader from the roots, mass index by "
        "mass index, parts each mass from its watched neighbours nearer their roots at rest length from its parent "
        "(sim/physics/contact_passes.h)"),
    key<&Scene::collision, &CollisionSpec::contact_refind>(
        "contact_refind", "", closed(0, 200),
        "with contact_passes: after every this many rounds, the hair pairs are found again when the masses have "
        "moved far enough since they were found that a pair not watched may be under the tolerance (the two "
        "largest moves sum past half the tolerance), as the rounds can carry masses more than a centimetre "
        "(sim/physics/contact_passes.h); 0: only when no watched pair is left under the tolerance"),
    key<&Scene::collision, &CollisionSpec::hair_support>(
        "hair_support", "", closed(0, 200),
        "before each substep, this many Gauss-Seidel sweeps over the close hair pairs hold hair lying on hair "
        "up against the step's gravity, the last step's scalp contacts holding the lowest layer "
        "(sim/physics/hair_support.h); 0: none"),
    key<&Scene::collision, &CollisionSpec::hair_continuous>(
        "hair_continuous", "", kAnyFinite,
        "last in each substep, every segment's sweep against the other strands' by edge-edge CCD: a strand "
        "that would pass through another is carried with the head for that substep, so none ever does "
        "(sim/physics/hair_crossings.h); works with any hair setting, none included"),
};

void read_render_views(const Reader& r, const std::string& name, Scene& s) {
  const json& list = r.array(name);
  s.outputs.render_views.clear();
  for (std::size_t i = 0; i < list.size(); ++i) {
    const json& v = list[i];
    const std::string text = v.is_string() ? v.get<std::string>() : "";
    if (text != "front" && text != "back" && text != "left" && text != "right")
      r.error(key_quoted(r.full(name + "[" + std::to_string(i) + "]")) + " = " + v.dump() +
              " is not a side: front, back, left or right");
    s.outputs.render_views.push_back(text);
  }
}

const Key<Scene> kOutputsKeys[] = {
    key<&Scene::outputs, &OutputsSpec::frames_every>("frames_every", "", closed(1, 1e6),
                                                     "record every n-th frame in frames.bin"),
    key<&Scene::outputs, &OutputsSpec::render_frames>("render_frames", "", closed(0, std::numeric_limits<int>::max()),
                                                      "frames to render as frame_NNNN.png (0 .. the last frame)"),
    key<&Scene::outputs, &OutputsSpec::render_size_px>("render_size_px", "px", closed(16, 8192), "width, height"),
    key<&Scene::outputs, &OutputsSpec::hair_files>("hair_files", "", kAnyFinite,
                                                   "every recorded frame as hair/frame_NNNN.hair (HAIR format, metres, head at its pose)"),
    key<&Scene::outputs, &OutputsSpec::usda>("usda", "", kAnyFinite,
                                             "every recorded frame as a time sample of hair.usda (USD BasisCurves, text)"),
    custom<Scene>("render_views", "list of strings",
                  "also render the last frame from these sides of the head: front, back, left, right "
                  "(view_NAME.png)",
                  read_render_views, [](const Scene& s) { return json(s.outputs.render_views); },
                  [](const Scene& s) { return !s.outputs.render_views.empty(); }),
};

const Key<Scene> kRenderKeys[] = {
    choice<&Scene::render, &RenderSpec::level>("level", kLevelChoiceNames,
                                               "by camera distance, by a cluster's projected width, or one level"),
    key<&Scene::render, &RenderSpec::thresholds, &LevelThresholds::clusters_from_m>(
        "clusters_from_m", "m", kPositive, "by_distance: clusters from this camera distance to a segment's root"),
    key<&Scene::render, &RenderSpec::thresholds, &LevelThresholds::strips_from_m>(
        "strips_from_m", "m", kPositive, "by_distance: strips from here (more than clusters_from_m)"),
    key<&Scene::render, &RenderSpec::thresholds, &LevelThresholds::strands_from_px>(
        "strands_from_px", "px", kPositive, "by_width: strands while a cluster is this wide on screen"),
    key<&Scene::render, &RenderSpec::thresholds, &LevelThresholds::clusters_from_px>(
        "clusters_from_px", "px", kPositive, "by_width: clusters down to this width (less than strands_from_px), strips below"),
    key<&Scene::render, &RenderSpec::thresholds, &LevelThresholds::hysteresis>(
        "hysteresis", "", right_open(0, 0.5), "a level is left when its threshold is passed by this fraction"),
    key<&Scene::render, &RenderSpec::kajiya_kay>("kajiya_kay", "", kAnyFinite, "the strands' highlight"),
    key<&Scene::render, &RenderSpec::fov_deg>("fov_deg", "deg", open(1, 150), "vertical field of view"),
    custom<Scene>("camera", "list of camera keys (below)",
                  "camera keys, moved between linearly (held before the first and after the last); without, "
                  "the camera frames the head from the side",
                  read_camera, [](const Scene& s) { return list_json(s.render.camera, kCameraKeys); },
                  [](const Scene& s) { return !s.render.camera.empty(); }),
};

// Checks across keys of a section, after its keys are read.
void check_render(const Reader& r, const Scene& s) {
  const LevelThresholds& t = s.render.thresholds;
  if (t.strips_from_m <= t.clusters_from_m)
    r.error(key_quoted(r.full("strips_from_m")) + " = " + show(t.strips_from_m) + " must be more than " +
            key_quoted(r.full("clusters_from_m")) + " = " + show(t.clusters_from_m));
  if (t.clusters_from_px >= t.strands_from_px)
    r.error(key_quoted(r.full("clusters_from_px")) + " = " + show(t.clusters_from_px) + " must be less than " +
            key_quoted(r.full("strands_from_px")) + " = " + show(t.strands_from_px));
}

// A render frame past the run's end would be skipped without a word.
void check_outputs(const Reader& r, const Scene& s) {
  const int frames = scene_frames(s);
  const std::vector<int>& render = s.outputs.render_frames;
  for (std::size_t i = 0; i < render.size(); ++i)
    if (render[i] > frames)
      r.error(key_quoted(r.full("render_frames[" + std::to_string(i) + "]")) + " = " + std::to_string(render[i]) +
              " is past the run's last frame, " + std::to_string(frames) + " (time.duration_s / time.frame_s)");
}

struct SectionTable {
  std::string_view name;
  std::span<const Key<Scene>> keys;
  std::string_view doc;
  void (*check)(const Reader&, const Scene&) = nullptr;
};

const SectionTable kSections[] = {
    {"hair", kHairKeys, "The base skeletons: how many, their masses and springs."},
    {"groom", kGroomKeys, "A groom made elsewhere, bound to the package's scalp, instead of grown hair."},
    {"motion", kMotionKeys, "The head's motion: a preset, or keyframes."},
    {"wind", kWindKeys, "The air."},
    {"time", kTimeKeys, "Frames and integration steps."},
    {"forces", kForcesKeys, "Gravity, air friction and the response to a scalp contact."},
    {"collision", kCollisionKeys, "What collides with what, and how it is found."},
    {"outputs", kOutputsKeys, "What the run writes: frames.bin, frames.json, scene.json and renders."},
    {"render", kRenderKeys, "How renders and the viewer draw the hair: its level of detail, highlight and camera.",
     check_render},
};

std::vector<std::string_view> top_names() {
  std::vector<std::string_view> names = names_of<Scene>(kTopKeys);
  for (const SectionTable& s : kSections) names.push_back(s.name);
  return names;
}

const std::string_view kTableHead = "| key | type | unit | range | default | meaning |\n|---|---|---|---|---|---|\n";

}  // namespace

Scene parse_scene(const json& j, const std::filesystem::path& base_dir, const std::string& file_label) {
  const Reader top(file_label, j, "");
  top.check_known(top_names());
  if (!top.has("package")) top.error("missing required key \"package\" (the scalp_tools preprocess output folder)");
  Scene scene;
  read_keys<Scene>(top, kTopKeys, scene);
  // base_dir / an absolute path is that path, so a recorded scene reads back the same.
  scene.package = std::filesystem::absolute(base_dir / scene.package).lexically_normal();
  for (const SectionTable& s : kSections) {
    const Reader section = top.child(std::string(s.name));
    section.check_known(names_of(s.keys));
    read_keys(section, s.keys, scene);
    if (s.check) s.check(section, scene);
  }
  if (!scene.groom.file.empty())
    scene.groom.file = std::filesystem::absolute(base_dir / scene.groom.file).lexically_normal();
  check_outputs(top.child("outputs"), scene);
  return scene;
}

int scene_threads(const Scene& s) { return resolve_threads(s.threads); }

int scene_frames(const Scene& s) { return std::max(1, int(std::lround(s.time.duration_s / s.time.frame_s))); }

Scene read_scene(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) fail(file, "is a folder, not a scene file");
  std::ifstream in(file);
  if (!in) fail(file, "cannot open the scene file");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {  // a syntax error, or a number too large for a double (found by fuzz_scene)
    fail(file, std::string("not valid JSON: ") + e.what());
  }
  return parse_scene(j, file.parent_path(), file.string());
}

json scene_to_json(const Scene& s, const std::filesystem::path& written_in) {
  json out = write_keys<Scene>(kTopKeys, s);
  if (!written_in.empty())
    out["package"] = s.package.lexically_relative(std::filesystem::absolute(written_in).lexically_normal()).string();
  for (const SectionTable& t : kSections) out[std::string(t.name)] = write_keys(t.keys, s);
  if (!written_in.empty() && !s.groom.file.empty())
    out["groom"]["file"] =
        s.groom.file.lexically_relative(std::filesystem::absolute(written_in).lexically_normal()).string();
  return out;
}

std::string scene_format_markdown() {
  const Scene defaults;
  std::string out =
      "# The scene format\n\n"
      "A scene is one JSON object (`hairsim run --scene FILE`). Every key is optional except `package`; an unknown\n"
      "key, a value of the wrong type or out of its range is an error naming the key's full path. Each key\n"
      "carries its unit in its name. Written by `hairsim scene-format` from the tables that read and write\n"
      "scenes (sim/scene/scene.cpp).\n\n"
      "## Top level\n\n" +
      std::string(kTableHead) + document_keys<Scene>(kTopKeys, defaults);
  for (const SectionTable& t : kSections)
    out += "\n## " + std::string(t.name) + "\n\n" + std::string(t.doc) + "\n\n" + std::string(kTableHead) +
           document_keys(t.keys, defaults);
  out += "\n## motion.keyframes[i]\n\n" + std::string(kTableHead) + document_keys<Keyframe>(kKeyframeKeys, Keyframe{});
  out += "\n## render.camera[i]\n\n" + std::string(kTableHead) + document_keys<CameraKey>(kCameraKeys, CameraKey{});
  out += "\n## hair.regions[i]\n\n" + std::string(kTableHead) + document_keys<HairRegion>(kRegionKeys, HairRegion{});
  return out;
}

}  // namespace hairlod
