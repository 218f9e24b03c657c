#include "sim/cli/run_command.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/stopwatch.h"
#include "io/atomic_write.h"
#include "io/write_png.h"
#include "render/offscreen_gl.h"
#include "render/render_scene.h"
#include "geometry/triangle_quality.h"
#include "sim/scene/grow_skeletons.h"
#include "sim/lod/hair_geometry.h"
#include "sim/lod/hair_view.h"
#include "sim/lod/lod_geometry.h"
#include "sim/scene/run_scene.h"

namespace hairlod {
namespace {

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

nlohmann::json pose_json(const Eigen::Isometry3d& p) {
  const Eigen::Quaterniond q(p.linear());
  return {{"rotation_wxyz", {q.w(), q.x(), q.y(), q.z()}},
          {"translation_m", {p.translation().x(), p.translation().y(), p.translation().z()}}};
}

}  // namespace

void add_run_command(CLI::App& app) {
  struct Options {
    std::string scene, out;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "run",
      "Simulate a scene (JSON: package, hair, motion, wind, time, integrator, forces, collision,\n"
      "outputs; unknown keys are errors). Writes DIR/frames.bin (float32 x y z of every mass, frame\n"
      "after frame), DIR/frames.json (the index: frames, times, head poses, contacts, timings),\n"
      "DIR/scene.json (the effective scene) and DIR/frame_NNNN.png for the scene's render_frames:\n"
      "the hair drawn at the level the scene's render section picks (by camera distance, or fixed),\n"
      "from its camera keys or framed from the side.");
  cmd->add_option("--scene", o->scene, "Scene file (JSON)")->required();
  cmd->add_option("--out", o->out, "Output folder")->required();
  cmd->callback([o] {
    const Scene scene = read_scene(o->scene);
    const RunResult r = run_scene(scene, show_progress);
    if (!r.finite) throw Error(o->scene + ": the simulation blew up (a mass position is not finite); try a smaller "
                               "time step or more substeps, or another integrator");
    const std::filesystem::path dir(o->out);
    std::string bin;
    nlohmann::json frames = nlohmann::json::array();
    for (const RunFrame& f : r.kept) {
      frames.push_back({{"index", f.index}, {"t_s", f.t_s}, {"offset_bytes", bin.size()}, {"head_pose", pose_json(f.pose)},
                        {"scalp_contacts", f.scalp_contacts}, {"hair_pairs", f.hair_pairs}});
      bin.append(reinterpret_cast<const char*>(f.positions.data()), f.positions.size() * sizeof(Eigen::Vector3f));
    }
    // Renders of the chosen frames: the posed head and scalp, the hair at its level of detail.
    const auto render_start = SteadyClock::now();
    int rendered = 0;
    nlohmann::json renders = nlohmann::json::array();
    if (!scene.outputs.render_frames.empty()) {
      const OffscreenGl gl;
      OffscreenRenderer renderer;
      const int per_segment = scene.hair.representation == Representation::clusters ? 3 : 1;
      const LodGeometry lod(r.masses_per_strand, per_segment,
                            lod_style_for(surface_area(r.package.scalp), r.strands / per_segment));
      const Eigen::Vector3f centre_head = drape_centre(r.package.scalp).cast<float>();
      std::vector<HairLevel> levels;
      LodPrimitives hair;  // rebuilt in place for every render
      for (const RunFrame& f : r.kept) {
        if (std::find(scene.outputs.render_frames.begin(), scene.outputs.render_frames.end(), f.index) ==
            scene.outputs.render_frames.end())
          continue;
        const std::vector<GlPrimitive> prims = posed_head_primitives(r.package, f.pose);
        RenderRequest req;
        req.view = View::side;
        req.width = scene.outputs.render_size[0], req.height = scene.outputs.render_size[1];
        req.kajiya_kay = scene.render.kajiya_kay;
        req.camera = scene_camera(scene.render, f.t_s);
        if (!req.camera) req.camera = framing_camera(prims, req.view);
        const std::vector<Eigen::Vector3f> roots = segment_roots(f.positions, size_t(r.masses_per_strand * per_segment));
        choose_levels(scene.render, {req.camera->eye, req.camera->fov_y_deg, req.height, 2.0 * lod.style().cluster_radius_m},
                      roots, levels);
        const auto build_start = SteadyClock::now();
        LodCounts counts;
        lod.build_into(f.positions, levels, (f.pose.cast<float>() * centre_head), hair, &counts);
        const double build_ms = ms_since(build_start);
        std::vector<const GlPrimitive*> drawn = hair.drawn();
        drawn.insert(drawn.begin(), {&prims[0], &prims[1]});
        char name[32];
        std::snprintf(name, sizeof name, "frame_%04d.png", f.index);
        write_file_atomically(dir / name, png_bytes(renderer.render(drawn, req)));
        renders.push_back({{"index", f.index}, {"file", name},
                           {"camera_distance_m", (req.camera->eye - req.camera->target).norm()},
                           {"segments", {{"strands", counts.strands}, {"clusters", counts.clusters}, {"strips", counts.strips}}},
                           {"vertices", counts.vertices}, {"triangles", counts.triangles}, {"lines", counts.lines},
                           {"build_ms", build_ms}});
        ++rendered;
      }
    }
    const double render_s = seconds_since(render_start);
    const nlohmann::json index = {
        {"format", "frames.bin: float32 x y z per mass, masses in strand order, frames in this order"},
        {"strands", r.strands}, {"masses_per_strand", r.masses_per_strand}, {"frame_s", scene.time.frame_s},
        {"frames_simulated", r.frames}, {"max_stretch", r.max_stretch}, {"frames", frames}, {"renders", renders},
        {"timings_s", {{"open", r.timings.open_s}, {"grow", r.timings.grow_s}, {"settle", r.timings.settle_s},
                       {"simulate", r.timings.simulate_s}, {"render", render_s},
                       {"ms_per_frame", 1e3 * r.timings.simulate_s / r.frames}, {"max_frame_ms", r.timings.max_frame_ms}}},
        {"threads", scene_threads(scene)}};
    write_file_atomically(dir / "frames.bin", bin);
    write_file_atomically(dir / "frames.json", index.dump(2) + "\n");
    write_file_atomically(dir / "scene.json", scene_to_json(scene, dir).dump(2) + "\n");
    std::fprintf(stderr, "hairsim run: %d strands x %d masses, %d frames in %.2f s on %d threads (%.3f ms per frame, "
                 "max %.3f), max stretch %.2f %%, %d renders; wrote %s\n", r.strands, r.masses_per_strand, r.frames,
                 r.timings.simulate_s, scene_threads(scene), 1e3 * r.timings.simulate_s / r.frames, r.timings.max_frame_ms, 100 * r.max_stretch,
                 rendered, o->out.c_str());
  });
}

}  // namespace hairlod
