#include "sim/cli/guides_command.h"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "core/stopwatch.h"
#include "core/error.h"
#include "core/machine.h"
#include "io/atomic_write.h"
#include "render/offscreen_gl.h"
#include "render/render_scene.h"
#include "sim/lod/guide_interpolation.h"
#include "sim/lod/hair_geometry.h"
#include "sim/lod/hair_view.h"
#include "sim/scene/head_motion.h"
#include "sim/scene/scene_sim.h"

namespace hairlod {
namespace {

using Clock = SteadyClock;

struct GuidesOptions {
  std::string scene, out;
  int guides = 5000, render_strands = 100000, render_points = 20;
};

void run_guides(const GuidesOptions& o) {
  Scene scene = read_scene(o.scene);
  scene.hair.strands = o.guides;
  scene.representation = Representation::strands;
  const auto motion = [&](double t) { return world_from_head(scene.motion, t); };
  const Package package = read_package(scene.package);
  const PackageRoots& roots = package.roots;
  if (size_t(o.render_strands) > roots.size())
    throw Error(o.scene + ": the package has " + std::to_string(roots.size()) + " roots, fewer than the " +
                std::to_string(o.render_strands) + " render strands asked (preprocess with --roots " +
                std::to_string(o.render_strands) + ")");
  std::fprintf(stderr, "hairsim guides: growing and settling %d guides x %d masses\n", o.guides, scene.hair.masses);
  SceneSim sim(scene, package, motion);
  const std::vector<Eigen::Vector3f> render_roots = seeded_render_roots(roots.position, o.render_strands, scene.hair.seed + 1);
  std::vector<Eigen::Vector3f> guide_roots;
  for (const auto& g : sim.state().root_head) guide_roots.push_back(g.cast<float>());

  auto t0 = Clock::now();
  const GuideTies ties = tie_to_guides(guide_roots, scene.hair.masses, render_roots, o.render_points);
  const double ties_ms = ms_since(t0);

  const int frames = scene_frames(scene);
  std::vector<Eigen::Vector3f> guides, strands;
  double sim_ms = 0, interp_ms = 0, interp_max_ms = 0;
  for (int f = 0; f < frames; ++f) {
    t0 = Clock::now();
    sim.advance();
    sim_ms += ms_since(t0);
    t0 = Clock::now();
    positions_as_float(sim.state(), guides);
    interpolate_strands(ties, guides, motion(sim.t_s()).cast<float>(), strands, scene_threads(scene));
    const double ms = ms_since(t0);
    interp_ms += ms, interp_max_ms = std::max(interp_max_ms, ms);
    if ((f + 1) % 10 == 0 || f + 1 == frames) std::fprintf(stderr, "hairsim guides: frame %d/%d\n", f + 1, frames);
  }
  const double t_end = sim.t_s();
  t0 = Clock::now();
  GlPrimitive lines = strand_lines_primitive(strands, o.render_points);
  const double buffers_ms = ms_since(t0);
  const Eigen::Isometry3d pose = motion(t_end);
  std::vector<GlPrimitive> prims = posed_head_primitives(package, pose);
  prims.push_back(std::move(lines));
  const OffscreenGl gl;
  OffscreenRenderer renderer;
  RenderRequest rr;
  rr.width = scene.outputs.render_size_px[0], rr.height = scene.outputs.render_size_px[1];
  rr.kajiya_kay = scene.render.kajiya_kay;
  rr.camera = scene_camera(scene.render, 0.0);  // the path's first (nearest) key
  if (!rr.camera) rr.camera = framing_camera(prims, View::side);
  renderer.render(prims, rr);  // warm: shaders and buffers
  t0 = Clock::now();
  const RgbaImage img = renderer.render(prims, rr);
  const double draw_ms = ms_since(t0);
  size_t hair = 0;
  for (size_t i = 0; i < img.pixels.size(); i += 4) hair += img.pixels[i] > img.pixels[i + 2] + 40;

  const std::filesystem::path dir(o.out);
  write_file_atomically(dir / "full_head.png", png_bytes(img));
  const nlohmann::json j = {
      {"guides", o.guides}, {"guide_masses", scene.hair.masses}, {"render_strands", o.render_strands},
      {"render_points", o.render_points}, {"frames", frames},
      {"machine", {{"cpu", cpu_model()}, {"hardware_threads", hardware_threads()}, {"threads", scene_threads(scene)},
                   {"renderer", gl.renderer()}}},
      {"ties_ms_once", ties_ms}, {"simulate_ms_per_frame", sim_ms / frames},
      {"interpolate_ms_per_frame", interp_ms / frames}, {"interpolate_max_ms", interp_max_ms},
      {"line_buffers_ms", buffers_ms}, {"draw_ms", draw_ms},
      {"frame_ms", sim_ms / frames + interp_ms / frames + buffers_ms + draw_ms},
      {"hair_pixel_share", double(hair) / (img.pixels.size() / 4)},
      {"image", "full_head.png"}, {"size", {rr.width, rr.height}}};
  write_file_atomically(dir / "full_head.json", j.dump(2) + "\n");
  std::fprintf(stderr,
               "hairsim guides: %d render strands x %d points from %d guides: simulate %.1f ms, interpolate %.1f ms, "
               "line buffers %.1f ms, draw %.1f ms (%s) a frame; ties %.0f ms once; wrote %s\n",
               o.render_strands, o.render_points, o.guides, sim_ms / frames, interp_ms / frames, buffers_ms, draw_ms,
               gl.renderer().c_str(), ties_ms, o.out.c_str());
}

}  // namespace

void add_guides_command(CLI::App& app) {
  auto o = std::make_shared<GuidesOptions>();
  CLI::App* cmd = app.add_subcommand(
      "guides",
      "A full head drawn from a few simulated guides: --guides skeletons simulated over the scene's run,\n"
      "--render-strands strands on the package's roots interpolated from them every frame (three nearest\n"
      "guide roots, inverse-distance weights), drawn as lines at the path's first camera. Times every\n"
      "stage per frame. Writes DIR/full_head.png and full_head.json.");
  cmd->add_option("--scene", o->scene, "Scene file (JSON); its hair.strands is replaced by --guides")->required();
  cmd->add_option("--out", o->out, "Output folder")->required();
  cmd->add_option("--guides", o->guides, "Simulated guide skeletons")->check(CLI::Range(1, 1000000))->capture_default_str();
  cmd->add_option("--render-strands", o->render_strands, "Interpolated render strands (at most the package's roots)")
      ->check(CLI::Range(1, 10000000))->capture_default_str();
  cmd->add_option("--render-points", o->render_points, "Points per render strand")->check(CLI::Range(2, 1000))->capture_default_str();
  cmd->callback([o] { run_guides(*o); });
}

}  // namespace hairlod
