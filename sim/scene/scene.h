#pragma once
// The simulator's scene file: which package (head, scalp, roots) to grow hair
// on, the hair, the head's motion, the forces, the integrator, the collision
// methods and the outputs. Plain structs with the file's defaults; the JSON
// keys carry their units (length_m, frame_s) and so do the fields.
//
// Every key is optional except "package". A key the reader does not know, a
// value of the wrong type or out of range is an Error naming the file and the
// full key path ("scene.json: unknown key \"forces.airfriction\" (did you mean
// ...)"), so a typo never silently falls back to a default. One table per
// section in scene.cpp (key, member, unit, bounds, doc) reads, writes back
// and documents every key (docs/scene_format.md, `hairsim scene-format`).
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/lod/lod_select.h"
#include "sim/physics/integrators.h"
#include "sim/scene/bind_groom.h"
#include "sim/scene/grow_skeletons.h"

namespace hairlod {

// Enum names are the scene file's strings; *_name returns a static string,
// parse_* returns nullopt for anything else. The kAll* arrays list every
// value in declaration order (scene.cpp checks), e.g. for a bench to loop.
enum class Representation { strands, clusters };
// HairStyle (grow_skeletons.h) and RestShape (sim/physics/rest_shape.h) under the scene's names.
inline constexpr HairStyle kAllHairStyles[] = {HairStyle::drape, HairStyle::combed};
inline constexpr RestShape kAllRestShapes[] = {RestShape::geometric, RestShape::sag_free};
enum class MotionPreset { none, shake, nod, turn };
// The simulator's own enums (sim/physics/integrators.h, sim/physics/scalp_contact.h) under the scene's names.
using ContactModel = ContactResponse;
using ScalpCollision = ScalpMethod;
enum class HairCollision { none, paper_exhaustive, paper_strand_boxes, uniform_grid };

inline constexpr Representation kAllRepresentations[] = {Representation::strands, Representation::clusters};
inline constexpr MotionPreset kAllMotionPresets[] = {MotionPreset::none, MotionPreset::shake, MotionPreset::nod,
                                                     MotionPreset::turn};
inline constexpr Integrator kAllIntegrators[] = {Integrator::paper, Integrator::verlet, Integrator::implicit_euler,
                                                 Integrator::xpbd, Integrator::ftl};
inline constexpr ContactModel kAllContactModels[] = {ContactModel::paper, ContactModel::projection};
inline constexpr ScalpCollision kAllScalpCollisions[] = {
    ScalpCollision::none, ScalpCollision::paper_exhaustive, ScalpCollision::paper_binary_search,
    ScalpCollision::bvh,  ScalpCollision::sdf_grid,         ScalpCollision::swept};
inline constexpr HairCollision kAllHairCollisions[] = {HairCollision::none, HairCollision::paper_exhaustive,
                                                       HairCollision::paper_strand_boxes, HairCollision::uniform_grid};

std::string_view representation_name(Representation v);
std::string_view motion_preset_name(MotionPreset v);
std::string_view contact_model_name(ContactModel v);
std::string_view scalp_collision_name(ScalpCollision v);
std::string_view hair_collision_name(HairCollision v);

std::optional<Representation> parse_representation(std::string_view text);
std::optional<MotionPreset> parse_motion_preset(std::string_view text);
std::optional<Integrator> parse_integrator(std::string_view text);
std::optional<ContactModel> parse_contact_model(std::string_view text);
std::optional<ScalpCollision> parse_scalp_collision(std::string_view text);
std::optional<HairCollision> parse_hair_collision(std::string_view text);

// One pose of the head: rotation_deg is XYZ Euler angles in degrees applied
// as R = Rz * Ry * Rx (x first), about the head frame's origin.
struct Keyframe {
  double t_s = 0.0;
  Eigen::Vector3d rotation_deg = Eigen::Vector3d::Zero();
  Eigen::Vector3d translation_m = Eigen::Vector3d::Zero();
  bool operator==(const Keyframe&) const = default;
};

// Either a preset (keyframes empty) or keyframes (non-empty, sorted strictly
// by t_s). With keyframes the preset fields are unused: parse_scene leaves
// them at their defaults and scene_to_json does not write them.
struct MotionSpec {
  MotionPreset preset = MotionPreset::none;
  double amplitude_deg = 30.0;  // 0 .. 180
  double frequency_hz = 1.0;    // (0, 100]
  std::vector<Keyframe> keyframes;
  bool operator==(const MotionSpec&) const = default;
};

struct TimeSpec {
  double frame_s = 1.0 / 30.0;  // (0, 1], one output frame
  int substeps = 1;             // 1 .. 10000 integration steps per frame
  double duration_s = 3.0;      // (0, 3600]
  bool operator==(const TimeSpec&) const = default;
};

// What the masses collide with: the whole head mesh, or only the scalp patch
// (the paper's: hair that slips below the hairline then meets nothing).
enum class CollisionSurface { head, scalp };
inline constexpr CollisionSurface kAllCollisionSurfaces[] = {CollisionSurface::head, CollisionSurface::scalp};
std::string_view collision_surface_name(CollisionSurface v);

struct CollisionSpec {
  ScalpCollision scalp = ScalpCollision::swept;
  CollisionSurface surface = CollisionSurface::head;
  HairCollision hair = HairCollision::none;
  double hair_tolerance_m = 0.002;  // > 0
  bool keep_lengths = true;         // ftl's scalp response at rest length (StepInputs::keep_lengths)
  int contact_passes = 0;           // 0 .. 200 rounds of contacts and lengths after each substep
  bool contact_sweep = false;       // the rounds start with a sweep from the roots (contact_passes.h)
  int contact_refind = 0;           // 0 .. 200: after every this many rounds the pairs found again if one may be missed
  int hair_support = 0;             // 0 .. 200 sweeps holding hair on hair before each substep
  bool hair_continuous = false;     // no strand passes through another in a substep (hair_crossings.h)
  bool operator==(const CollisionSpec&) const = default;
};

// Hair made elsewhere instead of grown (sim/scene/bind_groom.h).
struct GroomSpec {
  std::filesystem::path file;       // empty: grow the hair; absolute after parse_scene
  std::string units;                // the groom's unit ("mm", ...); empty: its head's, from the package
  double on_scalp_m = GroomBinding{}.on_scalp_m;  // GroomBinding's, with its defaults
  double on_head_m = GroomBinding{}.on_head_m;
  bool drop_off_scalp = GroomBinding{}.drop_off_scalp;
  bool operator==(const GroomSpec&) const = default;
};

struct OutputsSpec {
  int frames_every = 1;                    // 1 .. 1e6: record every n-th frame
  std::vector<int> render_frames;          // frame indices (>= 0) to render as PNG
  std::array<int, 2> render_size_px{480, 480};  // width, height, each 16 .. 8192
  bool hair_files = false;                 // every recorded frame as hair/frame_NNNN.hair (HAIR)
  bool usda = false;                       // every recorded frame as a time sample of hair.usda
  std::vector<std::string> render_views{};  // also render the last frame from these sides: front, back, left, right
  bool operator==(const OutputsSpec&) const = default;
};

// How the hair is drawn in renders and the viewer: its level of detail
// (sim/lod/lod_select.h, sim/lod/lod_geometry.h), the strands' highlight and the
// camera. With camera keys the camera moves linearly between them (held
// before the first and after the last); without, it frames the head from
// the side.
enum class LevelChoice { by_distance, by_width, strands, clusters, strips };
inline constexpr LevelChoice kAllLevelChoices[] = {LevelChoice::by_distance, LevelChoice::by_width,
                                                   LevelChoice::strands, LevelChoice::clusters, LevelChoice::strips};
// "by_distance", "by_width" (a cluster's projected width), "strands", "clusters", "strips"
std::string_view level_choice_name(LevelChoice v);

struct CameraKey {
  double t_s = 0.0;
  Eigen::Vector3d eye_m = Eigen::Vector3d(0, 0, 1), target_m = Eigen::Vector3d::Zero();  // world frame
  bool operator==(const CameraKey&) const = default;
};

struct RenderSpec {
  LevelChoice level = LevelChoice::by_distance;
  LevelThresholds thresholds;
  bool kajiya_kay = true;
  double fov_deg = 30.0;         // (1, 150)
  std::vector<CameraKey> camera;  // sorted strictly by t_s
  bool operator==(const RenderSpec&) const = default;
};

// The sections hold the kernels' own parameter structs; the file's keys map
// onto them (scene.cpp's tables, documented by scene_format_markdown):
//   hair       GrowParams, representation, the springs of HairPhysics
//   wind       HairPhysics::wind_mps
//   forces     gravity, friction and the scalp response of HairPhysics, contact
//   collision  CollisionSpec, ShellParams::thickness_m
struct Scene {
  std::filesystem::path package;  // absolute: a scalp_tools preprocess output folder
  GrowParams hair;
  GroomSpec groom;
  Representation representation = Representation::strands;
  HairPhysics physics;
  MotionSpec motion;
  TimeSpec time;
  // The defaults keep hair at length and outside the head (results/accuracy/); the paper's
  // integrator and contact response are named choices (a scene with only a package and the
  // paper's defaults blew up at frame 1; ftl with the paper's response, all three of its forces
  // 0 by default, left 1 954 of 2 340 masses inside the head).
  Integrator integrator = Integrator::ftl;
  ContactModel contact = ContactModel::projection;
  CollisionSpec collision;
  ShellParams shell{0.002, 0.0001};
  OutputsSpec outputs;
  RenderSpec render;
  int threads = 0;  // 0 .. 1024 at most this many threads (0: every core): each frame on them or on one, as measured faster
  bool operator==(const Scene&) const = default;
};

// threads resolved: 0 is the machine's hardware threads.
int scene_threads(const Scene& s);

// Output frames of the run: duration over frame length, rounded, at least 1.
int scene_frames(const Scene& s);

// Reads and checks a scene file; errors start with the file's path. The
// package path is taken relative to the file's folder (not checked to exist).
Scene read_scene(const std::filesystem::path& file);

// Checks a parsed scene. base_dir: the folder a relative package path is
// relative to; file_label: what error messages start with ("scene.json").
Scene parse_scene(const nlohmann::json& j, const std::filesystem::path& base_dir, const std::string& file_label);

// Every field, in the file's format, to record the effective scene beside the
// outputs. The package is written relative to `written_in` (the folder the
// JSON goes to, so a recorded scene names no machine's path), or absolute when
// that is empty: parse_scene(scene_to_json(s, dir), dir) == s.
nlohmann::json scene_to_json(const Scene& scene, const std::filesystem::path& written_in = {});

// The scene format, every key with its type, unit, range, default and
// meaning, as Markdown: from the same tables that read and write it.
std::string scene_format_markdown();

// Skeletons per hair segment: 3 for clusters (the paper), 1 for strands.
int skeletons_per_segment(const Scene& s);

}  // namespace hairlod
