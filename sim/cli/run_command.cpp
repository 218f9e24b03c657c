#include "sim/cli/run_command.h"

#include <unistd.h>

#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "core/error.h"
#include "core/stopwatch.h"
#include "geometry/triangle_quality.h"
#include "io/atomic_write.h"
#include "io/staged_folder.h"
#include "io/write_png.h"
#include "render/offscreen_gl.h"
#include "render/render_scene.h"
#include "sim/cli/groom_command.h"
#include "sim/cli/hair_export.h"
#include "sim/lod/hair_geometry.h"
#include "sim/lod/hair_view.h"
#include "sim/lod/lod_geometry.h"
#include "sim/scene/grow_skeletons.h"
#include "sim/scene/run_scene.h"

namespace hairlod {
namespace {

// Masses ended frames beneath the collision surface: why, for the usual causes, and the fix.
std::string beneath_warning(const Scene& scene, const RunAccuracy& a) {
  std::string why;
  if (scene.collision.scalp == ScalpCollision::none)
    why = "collision.scalp is none (nothing keeps the hair out; swept does)";
  else if (scene.contact == ContactModel::paper)
    why = "forces.contact is paper: the paper's response only changes a mass's velocity (its three forces, " +
          std::string(scene.physics.scalp_friction_n_s_per_m == 0 && scene.physics.scalp_absorption_n_s_per_m == 0 &&
                              scene.physics.scalp_repulsion_n_s_per_m == 0
                          ? "all 0 here"
                          : "set here") +
          "), so a mass that has gone in stays in; forces.contact: projection puts it back out";
  else if (scene.collision.scalp != ScalpCollision::swept)
    why = "the collider is discrete: a mass that crosses its shell within one substep is not seen; "
          "collision.scalp: swept follows each mass's path";
  else if (a.entered_through + a.entered_after_parent > 0 && scene.integrator == Integrator::ftl &&
           !scene.collision.keep_lengths)
    why = std::to_string(a.entered_through + a.entered_after_parent) + " went in through it: collision.keep_lengths "
          "is false, so a mass whose segment met the surface is pushed out along the normal by its depth, which can "
          "leave it in another part of the head or let its segment through; collision.keep_lengths: true (the "
          "default) keeps it outside at rest length";
  else if (a.entered_through > 0)
    why = std::to_string(a.entered_through) + " of the masses that became beneath did so on a straight path through it "
          "between frames, their parent outside (a path in the frame that is not straight, or a collider miss: report "
          "it with the scene); frames.json lists the masses beneath at each frame";
  else if (a.entered_around + a.entered_after_parent > 0) {
    const std::string how = std::to_string(a.entered_around) + " came in around its open border and " +
                            std::to_string(a.entered_after_parent) +
                            " were pulled through it by a parent already under it, none went through on its own";
    why = scene.collision.surface == CollisionSurface::scalp
              ? how + ": hair that enters the head where there is no scalp (face, ears, nape: the paper's scalp-only "
                      "collision) reaches under the scalp from inside; collision.surface: head keeps it out of the "
                      "whole head"
              : how + " (the neck's opening); frames.json lists the masses beneath at each frame";
  }
  else
    why = "they were beneath from the first frame (where the hair was grown or read); frames.json lists them";
  return "up to " + std::to_string(a.max_beneath) + " masses ended a frame beneath the " +
         std::string(collision_surface_name(scene.collision.surface)) + " (" + std::to_string(a.frames_with_beneath) +
         " frames): " + why;
}

using json = nlohmann::json;

// A bar on a terminal, a line every 10 % otherwise.
void show_progress(int frame, int frames) {
  static const bool tty = isatty(2);
  const int percent = 100 * frame / frames;
  if (tty) {
    const int filled = percent / 5;
    std::fprintf(stderr, "\rhairsim run: [%.*s%.*s] %3d%% frame %d/%d", filled, "####################", 20 - filled,
                 "....................", percent, frame, frames);
    if (frame == frames) std::fprintf(stderr, "\n");
  } else if (frame == frames || 10 * frame / frames != 10 * (frame - 1) / frames) {
    std::fprintf(stderr, "hairsim run: %3d%% frame %d/%d\n", percent, frame, frames);
  }
}

json accuracy_json(const FrameAccuracy& a) {
  return {{"max_stretch", a.max_stretch}, {"p99_stretch", a.p99_stretch}, {"beneath_surface", a.beneath},
          {"beneath_masses", a.beneath_masses}, {"entered_around_border", a.entered_around},
          {"entered_after_parent", a.entered_after_parent}, {"entered_through_surface", a.entered_through},
          {"pairs_under_tolerance", a.pairs_under_tolerance}, {"energy_j", a.energy_j}};
}

json pose_json(const Eigen::Isometry3d& p) {
  const Eigen::Quaterniond q(p.linear());
  return {{"rotation_wxyz", {q.w(), q.x(), q.y(), q.z()}},
          {"translation_m", {p.translation().x(), p.translation().y(), p.translation().z()}}};
}

// frames.bin, written frame by frame under a temporary name, and its index.
class FramesWriter {
 public:
  explicit FramesWriter(const std::filesystem::path& dir) : bin_(dir / "frames.bin") {}
  void add(const RunFrame& f) {
    index_.push_back({{"index", f.index}, {"t_s", f.t_s}, {"offset_bytes", bin_.size()}, {"head_pose", pose_json(f.pose)},
                      {"scalp_contacts", f.scalp_contacts}, {"hair_pairs", f.hair_pairs},
                      {"hair_crossings", f.hair_crossings},
                      {"accuracy", accuracy_json(f.accuracy)}});
    bin_.write({reinterpret_cast<const char*>(f.positions.data()), f.positions.size() * sizeof(Eigen::Vector3f)});
  }
  const json& index() const { return index_; }
  void commit() { bin_.commit(); }

 private:
  AtomicFile bin_;
  json index_ = json::array();
};

// The scene's render frames: the posed head and scalp, the hair at the level
// of detail the scene's render section picks, from its camera or framed from the side.
class FrameRenderer {
 public:
  FrameRenderer(const Scene& scene, const Package& package, const std::filesystem::path& dir)
      : scene_(scene), package_(package), dir_(dir), per_segment_(skeletons_per_segment(scene)),
        lod_(scene.hair.masses, per_segment_, lod_style_for(surface_area(package.scalp), scene.hair.strands)),
        centre_head_(drape_centre(package.scalp).cast<float>()) {}

  // The frame's PNG (frame_NNNN.png, from the scene's camera or the side)
  // and what it drew.
  json render(const RunFrame& f) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", f.index);
    return render(f, name, std::nullopt);
  }
  // view_SIDE.png: the frame framed from a side of the world (front +Z, back,
  // left +X, right), the head's own sides when it is upright.
  json render_view(const RunFrame& f, const std::string& side) {
    const double azimuth = side == "back" ? 180 : side == "left" ? 90 : side == "right" ? -90 : 0;
    return render(f, "view_" + side + ".png", azimuth);
  }
  double seconds() const { return seconds_; }

 private:
  json render(const RunFrame& f, const std::string& name, std::optional<double> azimuth_deg) {
    const auto start = SteadyClock::now();
    const std::vector<GlPrimitive> prims = posed_head_primitives(package_, f.pose);
    RenderRequest req;
    req.view = azimuth_deg ? View::front : View::side;
    req.width = scene_.outputs.render_size_px[0], req.height = scene_.outputs.render_size_px[1];
    req.kajiya_kay = scene_.render.kajiya_kay;
    if (!azimuth_deg) req.camera = scene_camera(scene_.render, f.t_s);
    if (!req.camera) req.camera = framing_camera(prims, req.view, azimuth_deg.value_or(0));
    const std::vector<Eigen::Vector3f> roots = segment_roots(f.positions, size_t(scene_.hair.masses * per_segment_));
    choose_levels(scene_.render, {req.camera->eye, req.camera->fov_y_deg, req.height, 2.0 * lod_.style().cluster_radius_m},
                  roots, levels_);
    const auto build_start = SteadyClock::now();
    LodCounts counts;
    lod_.build_into(f.positions, levels_, f.pose.cast<float>() * centre_head_, hair_, &counts);
    const double build_ms = ms_since(build_start);
    std::vector<const GlPrimitive*> drawn = hair_.drawn();
    drawn.insert(drawn.begin(), {&prims[0], &prims[1]});
    write_file_atomically(dir_ / name, png_bytes(renderer_.render(drawn, req)));
    seconds_ += seconds_since(start);
    return {{"index", f.index}, {"file", name}, {"camera_distance_m", (req.camera->eye - req.camera->target).norm()},
            {"segments", {{"strands", counts.strands}, {"clusters", counts.clusters}, {"strips", counts.strips}}},
            {"vertices", counts.vertices}, {"triangles", counts.triangles}, {"lines", counts.lines},
            {"build_ms", build_ms}};
  }

  const Scene& scene_;
  const Package& package_;
  std::filesystem::path dir_;
  int per_segment_;
  OffscreenGl gl_;
  OffscreenRenderer renderer_;
  LodGeometry lod_;
  Eigen::Vector3f centre_head_;
  std::vector<HairLevel> levels_;
  LodPrimitives hair_;  // rebuilt in place for every render
  double seconds_ = 0;
};

struct RunOptions {
  std::string scene, out;
};

void run(const RunOptions& o) {
  const Scene scene = read_scene(o.scene);
  const auto open_start = SteadyClock::now();
  const Package package = read_package(scene.package);
  const double open_s = seconds_since(open_start);
  // Written whole or not at all (io/staged_folder.h): a reader never finds frames of two runs.
  StagedFolder out(o.out, "hairsim run's output", {"frames.json", "scene.json", "frames.bin"});
  const std::filesystem::path& dir = out.dir();

  FramesWriter frames(dir);
  std::optional<FrameRenderer> renderer;
  if (!scene.outputs.render_frames.empty() || !scene.outputs.render_views.empty()) renderer.emplace(scene, package, dir);
  std::optional<HairExport> hair_export;
  if (scene.outputs.hair_files || scene.outputs.usda)
    hair_export.emplace(scene, drape_centre(package.scalp), dir, scene_recorded_frames(scene).back());
  json renders = json::array();
  RunFrame last;  // for render_views
  const RunSummary r = run_scene(scene, package, [&](const RunFrame& f) {
    frames.add(f);  // every frames_every-th and every render frame
    if (f.render) renders.push_back(renderer->render(f));
    if (hair_export) hair_export->add(f);
    if (!scene.outputs.render_views.empty()) last = f;
  }, show_progress);
  if (r.blow_up) throw Error(o.scene + ": " + r.blow_up->message());

  for (const std::string& side : scene.outputs.render_views) renders.push_back(renderer->render_view(last, side));
  if (hair_export) hair_export->commit();
  const double render_s = renderer ? renderer->seconds() : 0.0;
  const RunAccuracy& a = r.accuracy;
  const double under_share = pairs_left_share(r, false), movable_share = pairs_left_share(r, true);
  json index = {
      {"format", "frames.bin: float32 x y z per mass, masses in strand order, frames in this order"},
      {"strands", r.strands}, {"masses_per_strand", r.masses_per_strand}, {"frame_s", scene.time.frame_s},
      {"frames_simulated", r.frames}, {"frames", frames.index()}, {"renders", renders},
      {"accuracy",
       {{"about", "every simulated frame's end: stretch |x_{i+1} - x_i| / L - 1; masses beneath the collision surface "
                  "(ray parity from the head's centre), the first " + std::to_string(kListedBeneath) +
                  " of them by index (strand * masses_per_strand + mass), and those newly beneath by their straight "
                  "path from the last frame (head frame): around the surface's border (even crossings), through it after "
                  "a parent beneath it, or through it on their own (odd); mass pairs of different strands under the hair tolerance "
                  "after the step, against the close pairs found by each simulated frame's last substep (frame 0's not counted), "
                  "and that share without the pairs of two roots under the tolerance (roots move only with the head: "
                  "those pairs are in every frame's counts, and no response parts them); energy drift from frame 0"},
        {"max_stretch", a.max_stretch}, {"max_p99_stretch", a.p99_stretch}, {"max_beneath_surface", a.max_beneath},
        {"frames_with_masses_beneath", a.frames_with_beneath}, {"entered_around_border", a.entered_around},
        {"entered_after_parent", a.entered_after_parent}, {"entered_through_surface", a.entered_through},
        {"pairs_under_tolerance", a.pairs_under_tolerance},
        {"close_pairs_found", a.close_pairs_found}, {"under_tolerance_share", under_share},
        {"root_pairs_under_tolerance", a.root_pairs.under_tolerance},
        {"under_tolerance_share_without_root_pairs", movable_share},
        {"hair_crossings", a.hair_crossings}, {"strands_stopped", a.strands_stopped},
        {"hair_crossings_left", a.hair_crossings_left},
        {"energy_start_j", a.energy_start_j}, {"energy_end_j", a.energy_end_j},
        {"energy_max_drift_j", a.energy_max_drift_j}}},
      {"timings_s", {{"open", open_s}, {"grow", r.timings.grow_s}, {"settle", r.timings.settle_s},
                     {"simulate", r.timings.simulate_s}, {"accuracy_report", r.timings.measure_s}, {"render", render_s},
                     {"ms_per_frame", 1e3 * r.timings.simulate_s / r.frames}, {"max_frame_ms", r.timings.max_frame_ms},
                     {"frames_on_all_threads", r.timings.frames_on_all_threads}}},
      {"threads", scene_threads(scene)}};
  if (r.groom) index["groom"] = binding_json(*r.groom);
  frames.commit();
  write_file_atomically(dir / "frames.json", index.dump(2) + "\n");
  write_file_atomically(dir / "scene.json", scene_to_json(scene, out.target()).dump(2) + "\n");
  out.commit();
  std::fprintf(stderr, "hairsim run: %d strands x %d masses, %d frames in %.2f s on up to %d threads (all of them "
               "on %lld frames, one on the others: the faster, as measured), %.3f ms per frame (max %.3f), %zu renders; "
               "wrote %s\n", r.strands, r.masses_per_strand, r.frames, r.timings.simulate_s, scene_threads(scene),
               r.timings.frames_on_all_threads, 1e3 * r.timings.simulate_s / r.frames, r.timings.max_frame_ms,
               renders.size(), o.out.c_str());
  std::fprintf(stderr, "hairsim run: accuracy: max stretch %.2f %% (p99 %.2f %%), at most %d masses beneath the %s "
               "(%lld frames with any; %lld came in around its border, %lld after a parent, %lld through it), %lld of "
               "%lld close pairs left under tolerance (%.2f %%; %.2f %% without root pairs), energy drift %.3g J\n",
               100 * a.max_stretch, 100 * a.p99_stretch, a.max_beneath,
               std::string(collision_surface_name(scene.collision.surface)).c_str(), a.frames_with_beneath,
               a.entered_around, a.entered_after_parent, a.entered_through,
               a.pairs_under_tolerance, a.close_pairs_found, 100 * under_share, 100 * movable_share,
               a.energy_max_drift_j);
  if (a.root_pairs.under_tolerance > 0)
    std::fprintf(stderr, "hairsim run: %d pairs of roots lie under the hair tolerance of %.2f mm (the closest %.2f mm "
                 "apart): roots move only with the head, so every frame counts them among the pairs left (the share "
                 "without them is above); fewer strands (hair.strands, a shuffle of the package's roots) make such "
                 "pairs rarer, a smaller collision.hair_tolerance_m ends them\n",
                 a.root_pairs.under_tolerance, 1e3 * scene.collision.hair_tolerance_m, 1e3 * a.root_pairs.closest_m);
  if (r.root_lift.lifted > 0)
    std::fprintf(stderr, "hairsim run: %d of %d roots lay inside the %s by more than the skin (up to %.1f mm: the "
                 "scalp's chord sag between its vertices); their strands were moved out along their normals onto it\n",
                 r.root_lift.lifted, r.strands, std::string(collision_surface_name(scene.collision.surface)).c_str(),
                 1e3 * r.root_lift.max_m);
  if (r.groom)
    std::fprintf(stderr, "hairsim run: groom: %zu strands in the file, %d roots on the scalp, %d on the head, %d off, "
                 "%d too short; %zu kept\n", r.groom->place.size(), r.groom->on_scalp, r.groom->on_head, r.groom->off,
                 r.groom->too_short, r.groom->source.size());
  if (hair_export)
    std::fprintf(stderr, "hairsim run: exported %d HAIR files%s\n", hair_export->hair_files(),
                 scene.outputs.usda ? " and hair.usda" : "");
  if (a.max_beneath > 0) std::fprintf(stderr, "hairsim run: warning: %s\n", beneath_warning(scene, a).c_str());
  if (scene.collision.hair_continuous)
    std::fprintf(stderr, "hairsim run: hair_continuous: %lld segment pairs kept from passing through each other, "
                 "%lld strands carried with the head for a substep, %lld pairs left meeting\n", a.hair_crossings, a.strands_stopped,
                 a.hair_crossings_left);
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand(
      "run",
      "Simulate a scene (JSON: package, hair, motion, wind, time, integrator, forces, collision,\n"
      "outputs, render; unknown keys are errors; `hairsim scene-format` lists every key). Writes\n"
      "DIR/frames.bin (float32 x y z of every mass, frame after frame), DIR/frames.json (the index:\n"
      "frames, times, head poses, contacts, timings, and each frame's accuracy: stretch, masses beneath\n"
      "the collision surface, the first 100 of them and how new ones got there, hair pairs left,\n"
      "energy), DIR/scene.json (the effective scene) and\n"
      "DIR/frame_NNNN.png for the scene's render_frames: the hair drawn at the level the scene's render\n"
      "section picks (by camera distance, or fixed), from its camera keys or framed from the side;\n"
      "DIR/view_SIDE.png for outputs.render_views. For other tools: DIR/hair/frame_NNNN.hair (HAIR) and\n"
      "DIR/hair.usda (USD BasisCurves, time-sampled) with outputs.hair_files and outputs.usda. The hair is\n"
      "grown from the package's roots (hair.style drape or combed) or a groom (groom.file: .hair, .data).");
  cmd->add_option("--scene", o->scene, "Scene file (JSON)")->required();
  cmd->add_option("--out", o->out, "Output folder")->required();
  cmd->callback([o] { run(*o); });
}

void add_scene_format_command(CLI::App& app) {
  app.add_subcommand("scene-format",
                     "Print the scene format as Markdown: every key with its type, unit, range, default and meaning\n"
                     "(from the tables that read scenes; docs/scene_format.md is this output).")
      ->callback([] { std::fputs(scene_format_markdown().c_str(), stdout); });
}

}  // namespace hairlod
