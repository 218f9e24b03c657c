#include "fuzz_targets.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"
#include "gl/read_gl_raw.h"
#include "gl/read_manifest.h"
#include "gl/read_package.h"
#include "io/read_face_list.h"
#include "io/read_hair.h"
#include "io/read_image.h"
#include "io/read_usc_hair.h"
#include "sim/scene/scene.h"

namespace hairlod::fuzz {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void broken(const char* target, const std::string& what) {
  std::fprintf(stderr, "fuzz_%s: the reader returned an invalid object: %s\n", target, what.c_str());
  std::abort();
}

// A folder of this process's own (each target writes the same names every
// time, so the last input's files are overwritten, not left beside).
fs::path input_dir() {
  static const fs::path dir = [] {
    const fs::path base = fs::exists("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
    fs::path d = base / ("hairlod-fuzz-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

fs::path write_input(const fs::path& file, const void* data, size_t size) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) std::abort();  // the harness's own failure, not the reader's
  return file;
}

// Runs `read` and returns true when it gave an object; false for an Error.
template <class F>
bool accepted(F&& read) {
  try {
    read();
    return true;
  } catch (const Error&) {
    return false;
  }
}

void check_strands(const char* target, const HairStrands& h) {
  if (h.size() == 0) broken(target, "no strand");
  if (h.first_point.front() != 0 || size_t(h.first_point.back()) != h.points.size())
    broken(target, "strand offsets do not span the points");
  for (size_t s = 0; s < h.size(); ++s)
    if (h.first_point[s + 1] < h.first_point[s]) broken(target, "strand offsets go backwards");
  for (const auto& p : h.points)
    if (!p.allFinite()) broken(target, "a point is not finite");
}

void check_mesh(const char* target, const TriMesh& m, const char* what) {
  for (const auto& f : m.faces)
    for (int k = 0; k < 3; ++k)
      if (f[k] < 0 || size_t(f[k]) >= m.vertices.size()) broken(target, std::string(what) + ": a face's corner is not a vertex");
  for (const auto& v : m.vertices)
    if (!v.allFinite()) broken(target, std::string(what) + ": a vertex is not finite");
}

void check_primitives(const char* target, const std::vector<GlPrimitive>& prims) {
  for (const GlPrimitive& p : prims) {
    if (p.stride == 0 || p.stride % 4 || p.vertices.size() * 4 % p.stride) broken(target, p.name + ": vertices are not whole strides");
    for (const GlAttribute& a : p.attributes)
      if (a.components < 1 || a.components > 4 || a.offset + 4 * size_t(a.components) > p.stride)
        broken(target, p.name + ": an attribute leaves the vertex");
    for (uint32_t i : p.indices)
      if (i >= p.vertex_count()) broken(target, p.name + ": an index is not a vertex");
  }
}

void scene(const std::uint8_t* data, size_t size) {
  const fs::path file = write_input(input_dir() / "scene.json", data, size);
  Scene s;
  if (!accepted([&] { s = read_scene(file); })) return;
  // What it read is a scene: it writes out and reads back to itself.
  const nlohmann::json j = scene_to_json(s, file.parent_path());
  Scene again;
  if (!accepted([&] { again = parse_scene(j, file.parent_path(), file.string()); }))
    broken("scene", "its own scene_to_json is refused");
  if (scene_to_json(again, file.parent_path()) != j) broken("scene", "scene_to_json does not read back to itself");
}

void manifest(const std::uint8_t* data, size_t size) {
  const fs::path file = write_input(input_dir() / "manifest.json", data, size);
  ManifestFrame m;
  if (!accepted([&] { m = read_manifest_frame(file); })) return;
  if (!m.head_from_file.allFinite() || !(std::abs(m.head_from_file.determinant()) > 0))
    broken("manifest", "a singular or non-finite frame");
}

void check_package(const char* target, const Package& p) {
  check_mesh(target, p.head, "head");
  check_mesh(target, p.scalp, "scalp");
  if (p.roots.normal.size() != p.roots.size() || p.roots.face.size() != p.roots.size()) broken(target, "root columns differ in length");
  for (size_t r = 0; r < p.roots.size(); ++r)
    if (p.roots.face[r] < 0 || size_t(p.roots.face[r]) >= p.scalp.faces.size() || !p.roots.position[r].allFinite() ||
        !p.roots.normal[r].allFinite())
      broken(target, "a root is not on a scalp face or not finite");
}

void package(const std::uint8_t* data, size_t size) {
  const fs::path dir = input_dir();
  write_input(dir / "head.glb", data, size);
  Package p;
  if (accepted([&] { p = read_package(dir); })) check_package("package", p);
}

// The layout's text, a NUL byte, then the .bin's bytes.
void gl_raw(const std::uint8_t* data, size_t size) {
  const std::uint8_t* nul = static_cast<const std::uint8_t*>(std::memchr(data, 0, size));
  const size_t layout_size = nul ? size_t(nul - data) : size;
  const fs::path dir = input_dir();
  write_input(dir / "head_layout.json", data, layout_size);
  write_input(dir / "head.bin", data + layout_size + (nul ? 1 : 0), size - layout_size - (nul ? 1 : 0));
  std::vector<GlPrimitive> prims;
  if (accepted([&] { prims = read_gl_raw(dir / "head_layout.json"); })) check_primitives("gl_raw", prims);
  Package p;  // and the package reader on a raw-only package
  if (accepted([&] { p = read_package(dir); })) check_package("gl_raw", p);
}

void mask(const std::uint8_t* data, size_t size) {
  const fs::path file = write_input(input_dir() / "mask.png", data, size);
  GrayImage img;
  if (!accepted([&] { img = read_gray_image(file); })) return;
  if (img.width < 1 || img.height < 1 || img.pixels.size() != size_t(img.width) * size_t(img.height))
    broken("mask", "pixels are not width x height");
  for (float v : img.pixels)
    if (!(v >= 0.f && v <= 1.f)) broken("mask", "a grey level outside [0, 1]");
  (void)img.sample(0.5f, 0.5f);
}

void face_list(const std::uint8_t* data, size_t size) {
  constexpr int kFaces = 1000;
  const fs::path file = write_input(input_dir() / "faces.txt", data, size);
  std::vector<int> faces;
  if (!accepted([&] { faces = read_face_list(file, kFaces); })) return;
  if (faces.empty()) broken("face_list", "no face");
  for (size_t i = 0; i < faces.size(); ++i)
    if (faces[i] < 0 || faces[i] >= kFaces || (i && faces[i] <= faces[i - 1])) broken("face_list", "not distinct ascending faces in range");
}

void hair(const std::uint8_t* data, size_t size) {
  const fs::path file = write_input(input_dir() / "groom.hair", data, size);
  HairStrands h;
  if (accepted([&] { h = read_hair(file); })) check_strands("hair", h);
}

void usc_hair(const std::uint8_t* data, size_t size) {
  const fs::path file = write_input(input_dir() / "groom.data", data, size);
  HairStrands h;
  if (accepted([&] { h = read_usc_hair(file); })) check_strands("usc_hair", h);
}

}  // namespace

const FuzzTarget kTargets[] = {
    {"scene", "scene JSON (read_scene, then its own round trip)", scene},
    {"manifest", "a package's manifest.json (read_manifest_frame: preprocess --frame-from, groom binding)", manifest},
    {"package", "head.glb through the package reader (read_glb, read_package)", package},
    {"gl_raw", "the raw GL layout and its .bin (read_gl_raw, read_package on a --format gl package)", gl_raw},
    {"mask", "the scalp mask image (read_gray_image, stb_image)", mask},
    {"face_list", "the scalp face list (read_face_list)", face_list},
    {"hair", "a HAIR groom (read_hair)", hair},
    {"usc_hair", "a USC-HairSalon .data groom (read_usc_hair)", usc_hair},
};
const size_t kTargetCount = sizeof kTargets / sizeof kTargets[0];

const FuzzTarget* find_target(std::string_view name) {
  for (const FuzzTarget& t : kTargets)
    if (name == t.name) return &t;
  return nullptr;
}

}  // namespace hairlod::fuzz
