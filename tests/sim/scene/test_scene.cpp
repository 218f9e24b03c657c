#include "sim/scene/scene.h"

#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "core/error.h"

using namespace hairlod;
using nlohmann::json;

namespace {

const std::filesystem::path kBase = "/scenes/study";

Scene parse(const json& j) { return parse_scene(j, kBase, "scene.json"); }

// The message parse_scene throws for j, or "" when it accepts it.
std::string error_of(const json& j) {
  try {
    parse(j);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// A scene with every field away from its default.
Scene unusual_scene() {
  Scene s;
  s.package = "/data/pkg";
  s.hair = {12, 40, 0.31, 0.0025, 9'007'199'254'740'993ULL};
  s.representation = Representation::clusters;
  s.physics = {3.7, 750.5, 0.02, 1e-4, 2e-5, {1.5, 0.0, -0.25}, 0.1, 0.2, 0.3, 0.45};
  s.motion.keyframes = {{0.0, {0, 0, 0}, {0, 0, 0}}, {0.5, {10, -20, 30}, {0.01, 0.02, -0.03}}, {2.0, {0, 90, 0}, {}}};
  s.time = {0.01, 4, 12.5};
  s.integrator = Integrator::xpbd;
  s.contact = ContactModel::projection;
  s.collision = {ScalpCollision::sdf_grid, CollisionSurface::scalp, HairCollision::uniform_grid, 0.001, false, 7};
  s.shell.thickness_m = 0.003;
  s.outputs = {2, {0, 10, 45}, {640, 360}};
  s.render = {LevelChoice::by_width, {0.75, 2.5, 30.0, 6.5, 0.2}, false, 45.0,
              {{0.0, {0.1, 0.2, 0.9}, {0, 0, 0}}, {1.5, {2, 1, 6}, {0, -0.05, 0}}}};
  s.threads = 3;
  // The keys of issue 16: a combed style with regions, a groom, the exports.
  s.hair.style = HairStyle::combed, s.hair.parting_x_m = -0.02, s.hair.curl_amplitude_m = 0.003;
  s.hair.curl_period_m = 0.05, s.hair.rest_shape = RestShape::geometric;
  s.hair.regions = {{120, -120, 0.3, 0.004, 0.06}, {-30, 30, 0.1, 0, 0.04}};
  s.physics.shape_stiffness_n_per_m = 0.25, s.physics.shape_damping_ratio = 0.5;
  s.groom = {"/data/bangs.hair", "mm", 0.004, 0.02, true};
  s.outputs.hair_files = true, s.outputs.usda = true, s.outputs.render_views = {"front", "left"};
  return s;
}

}  // namespace

TEST(Scene, OnlyThePackageGivesTheDefaultsAndAnAbsolutePackagePath) {
  const Scene s = parse({{"package", "../pkg/head"}});
  EXPECT_EQ(s.package, std::filesystem::path("/scenes/pkg/head"));
  Scene expected;
  expected.package = s.package;
  EXPECT_EQ(s, expected);
  EXPECT_EQ(s.hair.masses, 80);
  EXPECT_EQ(s.time.frame_s, 1.0 / 30.0);
  EXPECT_EQ(s.integrator, Integrator::ftl);
  EXPECT_EQ(s.contact, ContactModel::projection);
  EXPECT_EQ(s.collision.scalp, ScalpCollision::swept);
  EXPECT_EQ(s.outputs.render_size_px, (std::array<int, 2>{480, 480}));
}

TEST(Scene, AnAbsolutePackagePathIsKept) {
  EXPECT_EQ(parse({{"package", "/data/pkg"}}).package, std::filesystem::path("/data/pkg"));
}

TEST(Scene, ReadsEveryKey) {
  const json j = json::parse(R"({
    "package": "pkg",
    "hair": {"strands": 12, "masses": 40, "length_m": 0.31, "strand_mass_kg": 0.0025,
             "stiffness_n_per_m": 750.5, "spring_damping_n_s_per_m": 0.02, "bending_n_per_m": 1e-4,
             "representation": "clusters", "seed": 9007199254740993},
    "motion": {"preset": "nod", "amplitude_deg": 15, "frequency_hz": 0.5},
    "wind": {"velocity_mps": [1.5, 0, -0.25]},
    "time": {"frame_s": 0.01, "substeps": 4, "duration_s": 12.5},
    "integrator": "implicit_euler",
    "forces": {"gravity_mps2": 3.7, "air_friction_n_s_per_m": 2e-5, "scalp_friction_n_s_per_m": 0.1,
               "scalp_absorption_n_s_per_m": 0.2, "scalp_repulsion_n_s_per_m": 0.3, "contact": "projection", "coulomb_mu": 0.45},
    "collision": {"scalp": "paper_binary_search", "hair": "paper_strand_boxes",
                  "hair_tolerance_m": 0.001, "shell_thickness_m": 0.003, "keep_lengths": false, "contact_passes": 3},
    "outputs": {"frames_every": 2, "render_frames": [0, 10, 45], "render_size_px": [640, 360]},
    "threads": 3
  })");
  const Scene s = parse(j);
  EXPECT_EQ(s.package, kBase / "pkg");
  EXPECT_EQ(s.hair, (GrowParams{12, 40, 0.31, 0.0025, 9'007'199'254'740'993ULL}));
  EXPECT_EQ(s.representation, Representation::clusters);
  EXPECT_EQ(s.physics, (HairPhysics{3.7, 750.5, 0.02, 1e-4, 2e-5, {1.5, 0, -0.25}, 0.1, 0.2, 0.3, 0.45}));
  EXPECT_EQ(s.motion.preset, MotionPreset::nod);
  EXPECT_EQ(s.motion.amplitude_deg, 15.0);
  EXPECT_EQ(s.motion.frequency_hz, 0.5);
  EXPECT_TRUE(s.motion.keyframes.empty());
  EXPECT_EQ(s.time, (TimeSpec{0.01, 4, 12.5}));
  EXPECT_EQ(s.integrator, Integrator::implicit_euler);
  EXPECT_EQ(s.contact, ContactModel::projection);
  EXPECT_EQ(s.collision,
            (CollisionSpec{ScalpCollision::paper_binary_search, CollisionSurface::head, HairCollision::paper_strand_boxes, 0.001,
                           false, 3}));
  EXPECT_EQ(s.shell.thickness_m, 0.003);
  EXPECT_EQ(s.outputs, (OutputsSpec{2, {0, 10, 45}, {640, 360}}));
  EXPECT_EQ(s.threads, 3);
  EXPECT_EQ(scene_threads(s), 3);
}

TEST(Scene, ReadsKeyframesWithMissingPartsAtZero) {
  const Scene s = parse(json::parse(R"({"package": "p", "motion": {"keyframes": [
      {"t_s": 0.5, "rotation_deg": [0, 45, 0]}, {"t_s": 1, "translation_m": [0, 0.1, 0]}]}})"));
  ASSERT_EQ(s.motion.keyframes.size(), 2u);
  EXPECT_EQ(s.motion.keyframes[0], (Keyframe{0.5, {0, 45, 0}, {0, 0, 0}}));
  EXPECT_EQ(s.motion.keyframes[1], (Keyframe{1.0, {0, 0, 0}, {0, 0.1, 0}}));
  EXPECT_EQ(s.motion.preset, MotionPreset::none);
}

TEST(Scene, RoundTripsThroughJson) {
  Scene defaults;
  defaults.package = "/p";
  const Scene unusual = unusual_scene();
  Scene preset = unusual;
  preset.motion = {MotionPreset::turn, 42.5, 2.25, {}};
  for (const Scene& s : {defaults, unusual, preset}) {
    EXPECT_EQ(parse(scene_to_json(s)), s);
    // Through text too, as the recorded scene is read back.
    EXPECT_EQ(parse(json::parse(scene_to_json(s).dump(2))), s) << scene_to_json(s).dump(2);
  }
}

TEST(Scene, RecordedSceneNamesThePackageRelativeToItsFolder) {
  Scene s = unusual_scene();
  s.package = std::filesystem::absolute("build/demo/package").lexically_normal();
  const json j = scene_to_json(s, "build/demo/shake");
  EXPECT_EQ(j["package"].get<std::string>(), "../package");
  EXPECT_EQ(parse_scene(j, "build/demo/shake", "scene.json"), s);
}

// Random scenes over every enum value and ranges of numbers (seeded).
TEST(Scene, RandomScenesRoundTrip) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto pick = [&](const auto& all) { return all[rng() % std::size(all)]; };
  for (int i = 0; i < 200; ++i) {
    Scene s = unusual_scene();
    s.hair.length_m = 1e-3 + unit(rng);
    s.representation = pick(kAllRepresentations);
    s.hair.seed = (std::uint64_t(rng()) << 32) | rng();
    s.motion = {pick(kAllMotionPresets), 180.0 * unit(rng), 1e-3 + unit(rng), {}};
    if (i % 2) {  // keyframed: the preset fields stay at their defaults, as parse_scene leaves them
      s.motion = MotionSpec{};
      s.motion.keyframes = {{unit(rng), {unit(rng), -unit(rng), 400 * unit(rng)}, {unit(rng), 0, 0}}};
    }
    s.time.frame_s = 1e-4 + 0.27 * unit(rng);  // 12.5 s: render frame 45 stays within the run
    s.integrator = pick(kAllIntegrators);
    s.contact = pick(kAllContactModels);
    s.physics.coulomb_mu = unit(rng);
    s.collision.scalp = pick(kAllScalpCollisions);
    s.collision.hair = pick(kAllHairCollisions);
    ASSERT_EQ(parse(json::parse(scene_to_json(s).dump())), s) << scene_to_json(s).dump();
  }
}

TEST(Scene, EnumNamesRoundTrip) {
  for (auto v : kAllRepresentations) EXPECT_EQ(parse_representation(representation_name(v)), v);
  for (auto v : kAllMotionPresets) EXPECT_EQ(parse_motion_preset(motion_preset_name(v)), v);
  for (auto v : kAllIntegrators) EXPECT_EQ(parse_integrator(integrator_name(v)), v);
  for (auto v : kAllContactModels) EXPECT_EQ(parse_contact_model(contact_model_name(v)), v);
  for (auto v : kAllScalpCollisions) EXPECT_EQ(parse_scalp_collision(scalp_collision_name(v)), v);
  for (auto v : kAllHairCollisions) EXPECT_EQ(parse_hair_collision(hair_collision_name(v)), v);
  EXPECT_EQ(parse_integrator("Paper"), std::nullopt);
  EXPECT_EQ(parse_scalp_collision(""), std::nullopt);
  EXPECT_EQ(std::string(integrator_name(Integrator::implicit_euler)), "implicit_euler");
  EXPECT_EQ(scalp_collision_name(ScalpCollision::paper_binary_search), "paper_binary_search");
}

TEST(Scene, UnknownKeysNameTheFullPathAndSuggestTheClosest) {
  EXPECT_EQ(error_of({{"package", "p"}, {"forces", {{"airfriction", 1}}}}),
            "scene.json: unknown key \"forces.airfriction\" (did you mean \"forces.air_friction_n_s_per_m\"?)");
  EXPECT_EQ(error_of({{"package", "p"}, {"hiar", json::object()}}),
            "scene.json: unknown key \"hiar\" (did you mean \"hair\"?)");
  EXPECT_EQ(error_of({{"package", "p"}, {"hair", {{"length", 0.2}}}}),
            "scene.json: unknown key \"hair.length\" (did you mean \"hair.length_m\"?)");
  EXPECT_EQ(error_of({{"package", "p"}, {"hair", {{"strnads", 3}}}}),
            "scene.json: unknown key \"hair.strnads\" (did you mean \"hair.strands\"?)");
  EXPECT_EQ(error_of({{"package", "p"}, {"time", {{"colour", 1}}}}), "scene.json: unknown key \"time.colour\"");
  EXPECT_EQ(error_of(json::parse(R"({"package": "p", "motion": {"keyframes": [{"t_s": 0}, {"t": 1}]}})")),
            "scene.json: unknown key \"motion.keyframes[1].t\" (did you mean \"motion.keyframes[1].t_s\"?)");
}

// The paper's scalp coefficients carry their unit in their names now; a
// scene written before is told the new name.
TEST(Scene, TheScalpCoefficientsOldNamesPointToTheirNewOnes) {
  for (const char* k : {"scalp_friction", "scalp_absorption", "scalp_repulsion"})
    EXPECT_EQ(error_of({{"package", "p"}, {"forces", {{k, 0.1}}}}),
              std::string("scene.json: unknown key \"forces.") + k + "\" (did you mean \"forces." + k + "_n_s_per_m\"?)");
}

TEST(Scene, WrongTypesNameTheKeyAndTheExpectedType) {
  EXPECT_EQ(error_of({{"package", "p"}, {"hair", {{"strands", "100"}}}}),
            "scene.json: \"hair.strands\" must be an integer, not a string");
  EXPECT_EQ(error_of({{"package", "p"}, {"hair", {{"masses", 2.5}}}}),
            "scene.json: \"hair.masses\" must be an integer, not 2.5");
  EXPECT_EQ(error_of({{"package", "p"}, {"hair", {{"length_m", true}}}}),
            "scene.json: \"hair.length_m\" must be a number, not a boolean");
  EXPECT_EQ(error_of({{"package", "p"}, {"hair", {{"seed", -1}}}}),
            "scene.json: \"hair.seed\" must be a non-negative integer, not -1");
  EXPECT_EQ(error_of({{"package", "p"}, {"hair", 3}}), "scene.json: \"hair\" must be an object, not a number");
  EXPECT_EQ(error_of({{"package", "p"}, {"integrator", 1}}),
            "scene.json: \"integrator\" must be a string, not a number");
  EXPECT_EQ(error_of({{"package", "p"}, {"wind", {{"velocity_mps", {1, 2}}}}}),
            "scene.json: \"wind.velocity_mps\" must have 3 elements, not 2");
  EXPECT_EQ(error_of({{"package", "p"}, {"wind", {{"velocity_mps", {1, "2", 3}}}}}),
            "scene.json: \"wind.velocity_mps[1]\" must be a number, not a string");
  EXPECT_EQ(error_of({{"package", "p"}, {"outputs", {{"render_frames", 3}}}}),
            "scene.json: \"outputs.render_frames\" must be an array, not a number");
  EXPECT_EQ(error_of(json::array()), "scene.json: the scene must be an object, not an array");
}

TEST(Scene, OutOfRangeValuesGiveTheRange) {
  struct Case {
    json scene;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{{"hair", {{"strands", 0}}}}, "\"hair.strands\" = 0 is outside [1, 1000000]"},
      {{{"hair", {{"strands", 1000001}}}}, "\"hair.strands\" = 1000001 is outside [1, 1000000]"},
      {{{"hair", {{"strands", 18446744073709551615ULL}}}},
       "\"hair.strands\" = 18446744073709551615 is outside [1, 1000000]"},
      {{{"hair", {{"masses", 1}}}}, "\"hair.masses\" = 1 is outside [2, 10000]"},
      {{{"hair", {{"length_m", 0}}}}, "\"hair.length_m\" = 0.0 must be > 0.0"},
      {{{"hair", {{"strand_mass_kg", -1e-3}}}}, "\"hair.strand_mass_kg\" = -0.001 must be > 0.0"},
      {{{"hair", {{"stiffness_n_per_m", 0.0}}}}, "\"hair.stiffness_n_per_m\" = 0.0 must be > 0.0"},
      {{{"hair", {{"bending_n_per_m", -1}}}}, "\"hair.bending_n_per_m\" = -1.0 must be >= 0.0"},
      {{{"motion", {{"amplitude_deg", 200}}}}, "\"motion.amplitude_deg\" = 200.0 is outside [0.0, 180.0]"},
      {{{"motion", {{"frequency_hz", 0}}}}, "\"motion.frequency_hz\" = 0.0 is outside (0.0, 100.0]"},
      {{{"time", {{"frame_s", 0}}}}, "\"time.frame_s\" = 0.0 is outside (0.0, 1.0]"},
      {{{"time", {{"frame_s", 1.5}}}}, "\"time.frame_s\" = 1.5 is outside (0.0, 1.0]"},
      {{{"time", {{"substeps", 0}}}}, "\"time.substeps\" = 0 is outside [1, 10000]"},
      {{{"time", {{"duration_s", 3601}}}}, "\"time.duration_s\" = 3601.0 is outside (0.0, 3600.0]"},
      {{{"forces", {{"air_friction_n_s_per_m", -1e-5}}}}, "\"forces.air_friction_n_s_per_m\" = -1e-05 must be >= 0.0"},
      {{{"forces", {{"coulomb_mu", -0.1}}}}, "\"forces.coulomb_mu\" = -0.1 must be >= 0.0"},
      {{{"forces", {{"gravity_mps2", -9.81}}}}, "\"forces.gravity_mps2\" = -9.81 is outside [0.0, 100.0]"},
      {{{"collision", {{"shell_thickness_m", 0}}}}, "\"collision.shell_thickness_m\" = 0.0 must be > 0.0"},
      {{{"outputs", {{"frames_every", 0}}}}, "\"outputs.frames_every\" = 0 is outside [1, 1000000]"},
      {{{"threads", -1}}, "\"threads\" = -1 is outside [0, 1024]"},
      {{{"outputs", {{"render_frames", {0, -3}}}}}, "\"outputs.render_frames[1]\" = -3 is outside [0, 2147483647]"},
      {{{"outputs", {{"render_size_px", {480, 8}}}}}, "\"outputs.render_size_px[1]\" = 8 is outside [16, 8192]"},
      {{{"outputs", {{"render_size_px", {8193, 480}}}}}, "\"outputs.render_size_px[0]\" = 8193 is outside [16, 8192]"},
      {{{"integrator", "rk4"}}, "\"integrator\" = \"rk4\" is not one of: paper, verlet, implicit_euler, xpbd, ftl"},
      {{{"collision", {{"hair", "grid"}}}},
       "\"collision.hair\" = \"grid\" is not one of: none, paper_exhaustive, paper_strand_boxes, uniform_grid"},
  };
  for (const Case& c : cases) {
    json scene = c.scene;
    scene["package"] = "p";
    EXPECT_EQ(error_of(scene), "scene.json: " + c.message) << scene.dump();
  }
}

TEST(Scene, ARenderFramePastTheRunsEndIsAnError) {
  // 3 s at 1/30 s: frames 0..90.
  const json time = {{"frame_s", 1.0 / 30}, {"duration_s", 3.0}};
  EXPECT_EQ(error_of({{"package", "p"}, {"time", time}, {"outputs", {{"render_frames", {0, 90}}}}}), "");
  EXPECT_EQ(error_of({{"package", "p"}, {"time", time}, {"outputs", {{"render_frames", {0, 91}}}}}),
            "scene.json: \"outputs.render_frames[1]\" = 91 is past the run's last frame, 90 "
            "(time.duration_s / time.frame_s)");
}

TEST(Scene, KeyframesMustBeSortedNonEmptyAndAlone) {
  EXPECT_EQ(error_of(json::parse(R"({"package": "p", "motion": {"keyframes": [{"t_s": 1}, {"t_s": 1}]}})")),
            "scene.json: \"motion.keyframes[1].t_s\" = 1.0 must be after the previous keyframe's 1.0: keyframes "
            "are sorted strictly by t_s");
  EXPECT_NE(error_of(json::parse(R"({"package": "p", "motion": {"keyframes": [{"t_s": 2}, {"t_s": 1}]}})")), "");
  EXPECT_EQ(error_of(json::parse(R"({"package": "p", "motion": {"keyframes": []}})")),
            "scene.json: \"motion.keyframes\" needs at least one keyframe");
  EXPECT_EQ(error_of(json::parse(R"({"package": "p", "motion": {"preset": "nod", "keyframes": [{}]}})")),
            "scene.json: \"motion.preset\" cannot be combined with \"motion.keyframes\": give a preset or keyframes");
  EXPECT_EQ(error_of(json::parse(R"({"package": "p", "motion": {"keyframes": [{"t_s": -1}]}})")),
            "scene.json: \"motion.keyframes[0].t_s\" = -1.0 must be >= 0.0");
}

TEST(Scene, ThePackageIsRequiredAndAPath) {
  EXPECT_EQ(error_of(json::object()),
            "scene.json: missing required key \"package\" (the scalp_tools preprocess output folder)");
  const std::string must = "scene.json: \"package\" must be a non-empty string (a folder path), not ";
  EXPECT_EQ(error_of({{"package", 3}}), must + "a number");
  EXPECT_EQ(error_of({{"package", ""}}), must + "\"\"");
}

TEST(Scene, ReadSceneResolvesThePackageBesideTheFileAndNamesTheFileInErrors) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "hairlod_test_scene";
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "scene.json";
  std::ofstream(file) << R"({"package": "pkg", "integrator": "verlet"})";
  const Scene s = read_scene(file);
  EXPECT_EQ(s.package, std::filesystem::absolute(dir / "pkg").lexically_normal());
  EXPECT_TRUE(s.package.is_absolute());
  EXPECT_EQ(s.integrator, Integrator::verlet);

  std::ofstream(file) << R"({"package": "pkg", "hair": {"strands": 0}})";
  try {
    read_scene(file);
    ADD_FAILURE() << "accepted strands = 0";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ": \"hair.strands\" = 0 is outside [1, 1000000]");
  }

  std::ofstream(file) << "{\"package\": \"pkg\",\n \"hair\": }";
  try {
    read_scene(file);
    ADD_FAILURE() << "accepted invalid JSON";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(file.string() + ": not valid JSON: ", 0), 0u) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  EXPECT_THROW(read_scene(dir / "missing.json"), Error);
  EXPECT_THROW(read_scene(dir), Error);
  std::filesystem::remove_all(dir);
}

TEST(Scene, RenderSectionIsChecked) {
  auto with_render = [](json render) { return json{{"package", "p"}, {"render", std::move(render)}}; };
  EXPECT_EQ(error_of(with_render({{"level", "strands"}})), "");
  EXPECT_NE(error_of(with_render({{"level", "hair"}})).find("is not one of: by_distance, by_width, strands, clusters, strips"),
            std::string::npos);
  EXPECT_NE(error_of(with_render({{"clusters_from_m", 5.0}})).find("\"render.strips_from_m\" = 4.0 must be more than \"render.clusters_from_m\" = 5.0"),
            std::string::npos);
  EXPECT_NE(error_of(with_render({{"clusters_from_px", 30.0}})).find("must be less than \"render.strands_from_px\""),
            std::string::npos);
  EXPECT_NE(error_of(with_render({{"kajiya_kay", 1}})).find("must be true or false"), std::string::npos);
  EXPECT_NE(error_of(with_render({{"hysteresis", 0.5}})).find("render.hysteresis"), std::string::npos);
  const json key0 = {{"t_s", 1.0}, {"eye_m", {0, 0, 1}}}, key1 = {{"t_s", 0.5}, {"eye_m", {0, 0, 2}}};
  EXPECT_NE(error_of(with_render({{"camera", {key0, key1}}})).find("camera keys are sorted strictly by t_s"),
            std::string::npos);
  EXPECT_NE(error_of(with_render({{"camera", {{{"eye_m", {0, 0, 0}}}}}})).find("is on the target"), std::string::npos);
  EXPECT_NE(error_of(with_render({{"camera", json::array()}})).find("needs at least one key"), std::string::npos);
  EXPECT_NE(error_of(with_render({{"levle", "strands"}})).find("did you mean \"render.level\""), std::string::npos);
}
