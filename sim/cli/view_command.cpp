#include "sim/cli/view_command.h"

#define GL_GLEXT_PROTOTYPES
#include <GLFW/glfw3.h>
#include <GL/glext.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <numbers>

#include "core/stopwatch.h"
#include "core/error.h"
#include "core/interrupt.h"
#include "geometry/triangle_quality.h"
#include "io/write_png.h"
#include "render/bitmap_text.h"
#include "render/scene_renderer.h"
#include "sim/scene/grow_skeletons.h"
#include "sim/lod/hair_geometry.h"
#include "sim/lod/hair_view.h"
#include "sim/scene/head_motion.h"
#include "sim/lod/lod_geometry.h"
#include "sim/scene/scene_sim.h"

namespace hairlod {
namespace {

using Clock = SteadyClock;

// The overlay: an RGBA picture drawn over the frame with alpha blending.
const char* kOverlayVertex = R"(#version 330 core
out vec2 uv;
void main() {
  vec2 corner = vec2(gl_VertexID & 1, gl_VertexID >> 1);
  uv = vec2(corner.x, 1.0 - corner.y);
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
)";
const char* kOverlayFragment = R"(#version 330 core
in vec2 uv;
uniform sampler2D overlay;
out vec4 fragment;
void main() { fragment = texture(overlay, uv); }
)";

class Overlay {
 public:
  Overlay() {
    program_ = link_program(kOverlayVertex, kOverlayFragment);
    glGenTextures(1, &texture_);
    glGenVertexArrays(1, &vao_);
  }
  ~Overlay() {
    glDeleteTextures(1, &texture_);
    glDeleteVertexArrays(1, &vao_);
    glDeleteProgram(program_);
  }
  void draw(const RgbaImage& img) {
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, img.width, img.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.pixels.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glUseProgram(program_);
    glBindVertexArray(vao_);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDisable(GL_BLEND);
  }

 private:
  GLuint program_ = 0, texture_ = 0, vao_ = 0;
};

// What the mouse and keys set.
struct Controls {
  double yaw_deg = 0, pitch_deg = 0;          // the head, left-drag
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // the head, arrow keys / page up, down
  double distance_m = 0.8;                    // the camera, scroll
  int level = 0;                              // L: index into kLevelCycle
  bool kajiya_kay = true, paused = false;
  double last_x = 0, last_y = 0;
  bool dragging = false;
};

const LevelChoice kLevelCycle[] = {LevelChoice::by_distance, LevelChoice::by_width, LevelChoice::strands,
                                   LevelChoice::clusters, LevelChoice::strips};

Eigen::Isometry3d user_pose(const Controls& c) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translate(c.offset);
  p.rotate(Eigen::AngleAxisd(c.yaw_deg * std::numbers::pi / 180, Eigen::Vector3d::UnitY()));
  p.rotate(Eigen::AngleAxisd(c.pitch_deg * std::numbers::pi / 180, Eigen::Vector3d::UnitX()));
  return p;
}

Controls& controls_of(GLFWwindow* w) { return *static_cast<Controls*>(glfwGetWindowUserPointer(w)); }

void on_key(GLFWwindow* w, int key, int, int action, int) {
  if (action == GLFW_RELEASE) return;
  Controls& c = controls_of(w);
  const double step = 0.01;
  switch (key) {
    case GLFW_KEY_ESCAPE: case GLFW_KEY_Q: glfwSetWindowShouldClose(w, 1); break;
    case GLFW_KEY_LEFT: c.offset.x() -= step; break;
    case GLFW_KEY_RIGHT: c.offset.x() += step; break;
    case GLFW_KEY_UP: c.offset.y() += step; break;
    case GLFW_KEY_DOWN: c.offset.y() -= step; break;
    case GLFW_KEY_PAGE_UP: c.offset.z() += step; break;
    case GLFW_KEY_PAGE_DOWN: c.offset.z() -= step; break;
    case GLFW_KEY_EQUAL: case GLFW_KEY_KP_ADD: c.distance_m = std::max(0.2, c.distance_m / 1.1); break;
    case GLFW_KEY_MINUS: case GLFW_KEY_KP_SUBTRACT: c.distance_m = std::min(50.0, c.distance_m * 1.1); break;
    case GLFW_KEY_L: c.level = (c.level + 1) % int(std::size(kLevelCycle)); break;
    case GLFW_KEY_K: c.kajiya_kay = !c.kajiya_kay; break;
    case GLFW_KEY_SPACE: c.paused = !c.paused; break;
    case GLFW_KEY_R: c.yaw_deg = c.pitch_deg = 0, c.offset.setZero(); break;
    default: break;
  }
}

void on_button(GLFWwindow* w, int button, int action, int) {
  Controls& c = controls_of(w);
  if (button != GLFW_MOUSE_BUTTON_LEFT) return;
  c.dragging = action == GLFW_PRESS;
  glfwGetCursorPos(w, &c.last_x, &c.last_y);
}

void on_cursor(GLFWwindow* w, double x, double y) {
  Controls& c = controls_of(w);
  if (!c.dragging) return;
  c.yaw_deg += 0.4 * (x - c.last_x);
  c.pitch_deg = std::clamp(c.pitch_deg + 0.4 * (y - c.last_y), -80.0, 80.0);
  c.last_x = x, c.last_y = y;
}

void on_scroll(GLFWwindow* w, double, double dy) {
  Controls& c = controls_of(w);
  c.distance_m = std::clamp(c.distance_m * std::pow(1.1, -dy), 0.2, 50.0);
}

struct ViewOptions {
  std::string scene, screenshot, log;
  int width = 960, height = 720;
  int frames = 0;          // 0: until the window closes
  double zoom_to_m = 0;    // > 0: the camera moves from its start to this distance over --frames (a scripted zoom)
  double spin_deg = 0;     // the head turns this much over --frames (scripted)
};

// GLFW and a window with an OpenGL 3.3 core context, closed on destruction.
class Window {
 public:
  Window(int width, int height) {
    static std::string glfw_error;
    glfwSetErrorCallback([](int, const char* what) { glfw_error = what; });
    if (!glfwInit())
      throw Error("hairsim view: no display (GLFW: " + glfw_error +
                  "); set DISPLAY, or run it under xvfb-run (sudo apt-get install xvfb)");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_SAMPLES, 4);
    window_ = glfwCreateWindow(width, height, "hairsim view", nullptr, nullptr);
    if (!window_) {
      glfwTerminate();
      throw Error("hairsim view: cannot open an OpenGL 3.3 core window (GLFW: " + glfw_error +
                  "); install libgl1-mesa-dri");
    }
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(0);
    glEnable(GL_MULTISAMPLE);
  }
  ~Window() { glfwTerminate(); }
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  // The mouse and keys write into c from now on.
  void listen(Controls& c) {
    glfwSetWindowUserPointer(window_, &c);
    glfwSetKeyCallback(window_, on_key);
    glfwSetMouseButtonCallback(window_, on_button);
    glfwSetCursorPosCallback(window_, on_cursor);
    glfwSetScrollCallback(window_, on_scroll);
  }
  GLFWwindow* get() const { return window_; }

 private:
  GLFWwindow* window_ = nullptr;
};

// The camera looks at the head's centre from the front and a little above.
Camera orbit_camera(const Eigen::Vector3f& centre, double distance_m, double fov_deg) {
  Camera cam;
  cam.target = centre;
  cam.eye = centre + float(distance_m) * Eigen::Vector3f(0.35f, 0.25f, 0.9f).normalized();
  cam.fov_y_deg = float(fov_deg);
  cam.near_m = std::max(0.01f, 0.05f * float(distance_m)), cam.far_m = float(distance_m) + 10.f;
  return cam;
}

// What one frame cost and drew.
struct FrameReport {
  double frame_ms = 0, sim_ms = 0, build_ms = 0, draw_ms = 0, camera_m = 0;
  LevelChoice level = LevelChoice::by_distance;
  LodCounts counts;
  int scalp_contacts = 0;
};

// Frame time, level and camera distance; the keys.
void draw_overlay(Overlay& overlay, int fw, int fh, const FrameReport& r) {
  RgbaImage text;
  text.width = fw, text.height = fh;
  text.pixels.assign(size_t(fw) * size_t(fh) * 4, 0);
  const uint8_t ink[4] = {15, 15, 15, 255}, box[4] = {255, 255, 255, 210};
  char line[256];
  std::snprintf(line, sizeof line, "FRAME %.1f MS (SIM %.1f GEOMETRY %.1f)  CAMERA %.2f M", r.frame_ms, r.sim_ms,
                r.build_ms, r.camera_m);
  draw_text(text, 10, 10, line, 2, ink, box);
  std::snprintf(line, sizeof line, "LEVEL %s: %d STRANDS %d CLUSTERS %d STRIPS  CONTACTS %d",
                std::string(level_choice_name(r.level)).c_str(), r.counts.strands, r.counts.clusters, r.counts.strips,
                r.scalp_contacts);
  draw_text(text, 10, 30, line, 2, ink, box);
  draw_text(text, 10, fh - 24,
            "DRAG: TURN HEAD  ARROWS/PGUP/PGDN: MOVE  SCROLL +/-: ZOOM  L: LEVEL  K: HIGHLIGHT  SPACE: PAUSE  R: RESET  Q: QUIT",
            1, ink, box);
  overlay.draw(text);
}

void log_frame(std::ofstream& log, int frame, const FrameReport& r) {
  log << "{\"frame\": " << frame << ", \"ms\": " << r.frame_ms << ", \"sim_ms\": " << r.sim_ms << ", \"geometry_ms\": "
      << r.build_ms << ", \"draw_ms\": " << r.draw_ms << ", \"camera_m\": " << r.camera_m << ", \"strands\": "
      << r.counts.strands << ", \"clusters\": " << r.counts.clusters << ", \"strips\": " << r.counts.strips << "}\n";
}

void run_viewer(const ViewOptions& o) {
  const Scene scene = read_scene(o.scene);
  Window window(o.width, o.height);
  std::fprintf(stderr, "hairsim view: %s; growing and settling %d strands\n",
               reinterpret_cast<const char*>(glGetString(GL_RENDERER)), scene.hair.strands);
  const auto motion = [&](double t) { return world_from_head(scene.motion, t); };
  const Package package = read_package(scene.package);
  // The head: the user's pose on top of the scene's motion, moving linearly
  // from the last frame's user pose to this one's over the frame.
  Controls c;
  Eigen::Isometry3d previous_user = user_pose(c), user = previous_user;
  double frame_start_s = 0;
  const double frame_s = scene.time.frame_s;
  SceneSim sim(scene, package, [&](double time) {
    const double w = std::clamp((time - frame_start_s) / frame_s, 0.0, 1.0);
    const Eigen::Quaterniond q0(previous_user.linear()), q1(user.linear());
    Eigen::Isometry3d u = Eigen::Isometry3d::Identity();
    u.translate((1 - w) * previous_user.translation() + w * user.translation());
    u.rotate(q0.slerp(w, q1));
    return u * motion(time);
  });
  const int per_segment = skeletons_per_segment(scene), n = scene.hair.masses;
  const LodGeometry lod(n, per_segment, lod_style_for(surface_area(package.scalp), scene.hair.strands));
  const Eigen::Vector3d centre_head = drape_centre(package.scalp);
  window.listen(c);
  const double start_distance = c.distance_m;

  SceneRenderer renderer;
  Overlay overlay;
  std::ofstream log;
  if (!o.log.empty()) {
    log.open(o.log);
    if (!log) throw Error(o.log + ": cannot write the log");
  }
  std::vector<HairLevel> levels;
  std::vector<Eigen::Vector3f> x;
  LodPrimitives hair;  // rebuilt in place every frame
  FrameReport report;
  // Ctrl-C closes the window as its close button does (core/interrupt.h).
  for (int frame = 0; !glfwWindowShouldClose(window.get()) && !interrupted() && (o.frames == 0 || frame < o.frames); ++frame) {
    const auto frame_start = Clock::now();
    glfwPollEvents();
    if (o.frames > 0) {  // scripted
      const double u = o.frames > 1 ? double(frame) / (o.frames - 1) : 1.0;
      if (o.zoom_to_m > 0) c.distance_m = start_distance * std::pow(o.zoom_to_m / start_distance, u);
      if (o.spin_deg != 0) c.yaw_deg = o.spin_deg * u;
    }
    // Simulate.
    user = user_pose(c);
    const auto t_sim = Clock::now();
    report.scalp_contacts = 0;
    if (!c.paused) {
      frame_start_s = sim.t_s();
      report.scalp_contacts = sim.advance().scalp_contacts;
      previous_user = user;
    }
    report.sim_ms = ms_since(t_sim);

    // The hair's geometry at each segment's level.
    const Eigen::Isometry3d pose = user * motion(sim.t_s());
    const Eigen::Vector3f centre = (pose * centre_head).cast<float>();
    const Camera cam = orbit_camera(centre, c.distance_m, scene.render.fov_deg);
    const auto t_build = Clock::now();
    positions_as_float(sim.state(), x);
    RenderSpec spec = scene.render;
    spec.level = report.level = kLevelCycle[c.level];
    int fw, fh;
    glfwGetFramebufferSize(window.get(), &fw, &fh);
    choose_levels(spec, {cam.eye, cam.fov_y_deg, fh, 2.0 * lod.style().cluster_radius_m},
                  segment_roots(x, size_t(n * per_segment)), levels);
    const std::vector<GlPrimitive> head = posed_head_primitives(package, pose);
    lod.build_into(x, levels, centre, hair, &report.counts);
    std::vector<const GlPrimitive*> prims = hair.drawn();
    prims.insert(prims.begin(), {&head[0], &head[1]});
    report.build_ms = ms_since(t_build);

    // Draw.
    const auto t_draw = Clock::now();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    renderer.draw(prims, cam, fw, fh, ShadingOptions{c.kajiya_kay, 2});
    report.camera_m = c.distance_m;
    draw_overlay(overlay, fw, fh, report);
    glFinish();
    report.draw_ms = ms_since(t_draw);
    if (o.frames > 0 && frame + 1 == o.frames && !o.screenshot.empty()) {
      glReadBuffer(GL_BACK);
      write_png(o.screenshot, read_pixels(fw, fh));
    }
    glfwSwapBuffers(window.get());
    report.frame_ms = ms_since(frame_start);
    if (log) log_frame(log, frame, report);
  }
  if (glGetError() != GL_NO_ERROR) throw Error("hairsim view: OpenGL reported an error");
}

}  // namespace

void add_view_command(CLI::App& app) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* cmd = app.add_subcommand(
      "view",
      "A live window (GLFW, OpenGL 3.3) on the scene's hair: the head follows the scene's motion and the\n"
      "mouse, the hair is simulated as it moves, and each segment is drawn at the level its distance to\n"
      "the camera picks (the scene's render section). On screen: frame time (simulation, geometry), the\n"
      "level and how many segments are at each, the camera distance.\n"
      "  drag: turn the head   arrows, page up/down: move it   scroll or +/-: zoom\n"
      "  L: level (by distance, by projected width, strands, clusters, strips)   K: Kajiya-Kay highlight   space: pause\n"
      "  R: reset the head   Q or Esc: quit\n"
      "Without a display, run it under xvfb-run. --frames, --zoom-to and --spin script a run (for tests).");
  cmd->add_option("--scene", o->scene, "Scene file (JSON)")->required();
  cmd->add_option("--width", o->width, "Window width in pixels")->check(CLI::Range(64, 8192))->capture_default_str();
  cmd->add_option("--height", o->height, "Window height in pixels")->check(CLI::Range(64, 8192))->capture_default_str();
  cmd->add_option("--frames", o->frames, "Frames to show, then quit (0: until closed)")->check(CLI::Range(0, 10000000))->capture_default_str();
  cmd->add_option("--zoom-to", o->zoom_to_m, "With --frames: move the camera from 0.8 m to this distance (m)")->check(CLI::Range(0.2, 50.0));
  cmd->add_option("--spin", o->spin_deg, "With --frames: turn the head this many degrees")->check(CLI::Range(-3600.0, 3600.0));
  cmd->add_option("--screenshot", o->screenshot, "With --frames: write the last frame as PNG");
  cmd->add_option("--log", o->log, "Write one JSON line per frame (times, level counts, camera distance)");
  cmd->callback([o] { run_viewer(*o); });
}

}  // namespace hairlod
