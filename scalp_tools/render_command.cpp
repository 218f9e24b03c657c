#include "scalp_tools/render_command.h"

#include <cstdio>
#include <memory>

#include "core/error.h"
#include "gl/package_format.h"
#include "gl/read_glb.h"
#include "render/offscreen_gl.h"
#include "render/render_scene.h"

namespace hairlod {
namespace {

void parse_size(const std::string& text, int& w, int& h) {
  const auto x = text.find('x');
  try {
    if (x == std::string::npos) throw 0;
    w = std::stoi(text.substr(0, x));
    h = std::stoi(text.substr(x + 1));
  } catch (...) {
    throw Error("--size '" + text + "': expected WIDTHxHEIGHT, e.g. 800x800");
  }
}

std::filesystem::path with_suffix(const std::filesystem::path& out, const std::string& suffix) {
  return out.parent_path() / (out.stem().string() + "_" + suffix + out.extension().string());
}

}  // namespace

void add_render_command(CLI::App& app) {
  struct Options {
    std::string input, out, view = "front", size = "800x800";
    int frames = 36;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Render a package (DIR with head.glb, or a .glb) to PNG with OpenGL 3.3 core offscreen (EGL;\n"
      "Mesa llvmpipe without a GPU), from our exported buffers only: head lit and shaded, scalp\n"
      "tinted, roots as points. --view all writes OUT_front/back/side/top.png; --view orbit writes\n"
      "OUT_000.png ... a turntable about the vertical axis.");
  cmd->add_option("INPUT", o->input, "Package folder or .glb file")->required();
  cmd->add_option("--out", o->out, "Output PNG")->required();
  cmd->add_option("--view", o->view, "front, back, side, top, all or orbit")
      ->check(CLI::IsMember({"front", "back", "side", "top", "all", "orbit"}))->capture_default_str();
  cmd->add_option("--size", o->size, "Image size WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--frames", o->frames, "Frames of an orbit")->check(CLI::Range(2, 720))->capture_default_str();
  cmd->callback([o] {
    std::filesystem::path glb(o->input);
    if (std::filesystem::is_directory(glb)) glb /= package_format::kGlbFile;
    RenderRequest req;
    parse_size(o->size, req.width, req.height);
    if (req.width < 16 || req.height < 16 || req.width > 16384 || req.height > 16384)
      throw Error("--size " + o->size + ": each side must be 16 to 16384 pixels");
    const std::vector<GlPrimitive> prims = read_glb(glb);
    const OffscreenGl gl;
    std::vector<std::pair<std::filesystem::path, RenderRequest>> jobs;
    if (o->view == "all") {
      for (const char* v : {"front", "back", "side", "top"}) {
        RenderRequest r = req;
        parse_view(v, r.view);
        jobs.emplace_back(with_suffix(o->out, v), r);
      }
    } else if (o->view == "orbit") {
      for (int i = 0; i < o->frames; ++i) {
        RenderRequest r = req;
        r.azimuth_deg = 360.0 * i / o->frames;
        char n[16];
        std::snprintf(n, sizeof n, "%03d", i);
        jobs.emplace_back(with_suffix(o->out, n), r);
      }
    } else {
      parse_view(o->view, req.view);
      jobs.emplace_back(o->out, req);
    }
    OffscreenRenderer renderer;  // shaders compiled once for every job
    for (const auto& [path, r] : jobs) {
      write_png(path, renderer.render(prims, r));
      std::printf("wrote %s (%dx%d, %s)\n", path.string().c_str(), r.width, r.height, gl.renderer().c_str());
    }
  });
}

}  // namespace hairlod
