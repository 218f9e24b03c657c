// fuzz_seeds OUT [SHARED_ASSETS] [SOURCE_DIR]: the seed corpus, one folder a
// target (OUT/NAME/), of files our own writers make from small objects (a
// package of a few triangles and roots, a mask, a groom) and, when given, the
// repository's scenes and manifest and the real bangs groom. Made at fuzz
// time so the seeds always match today's writers.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "gl/gl_buffers.h"
#include "gl/package_format.h"
#include "gl/write_gl_raw.h"
#include "gl/write_glb.h"
#include "io/write_hair.h"
#include "io/write_png.h"

#include <stb_image_write.h>

namespace fs = std::filesystem;
using namespace hairlod;

namespace {

void put(const fs::path& file, const std::string& bytes) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << bytes;
}

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A tetrahedron's head, one face of it as the scalp, two roots on it.
std::vector<GlPrimitive> small_package() {
  TriMesh head;
  head.vertices = {{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}, {0, 0, 0.1}};
  head.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  TriMesh scalp;
  scalp.vertices = {{0.1, 0, 0}, {0, 0.1, 0}, {0, 0, 0.1}};
  scalp.faces = {{0, 1, 2}};
  PrimitiveBuilder roots(package_format::kRoots, GlMode::points);
  roots.attribute(package_format::kPosition, 3).attribute(package_format::kNormal, 3).attribute(package_format::kTangent, 4)
      .attribute(package_format::kFace, 1).attribute(package_format::kBarycentric, 3);
  roots.vertex({0.033f, 0.033f, 0.033f, 0.577f, 0.577f, 0.577f, 1, 0, 0, 1, 0, 0.33f, 0.33f, 0.34f});
  roots.vertex({0.05f, 0.03f, 0.02f, 0.577f, 0.577f, 0.577f, 1, 0, 0, 1, 0, 0.5f, 0.3f, 0.2f});
  return {triangle_mesh_primitive(package_format::kHead, head), triangle_mesh_primitive(package_format::kScalp, scalp),
          roots.finish()};
}

std::string usc(const std::vector<std::vector<float>>& strands) {
  std::string b;
  const auto i32 = [&](int v) { b.append(reinterpret_cast<const char*>(&v), 4); };
  i32(int(strands.size()));
  for (const auto& s : strands) {
    i32(int(s.size() / 3));
    b.append(reinterpret_cast<const char*>(s.data()), s.size() * 4);
  }
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: fuzz_seeds OUT [SHARED_ASSETS] [SOURCE_DIR]\n");
    return 2;
  }
  const fs::path out = argv[1];
  const fs::path assets = argc > 2 ? argv[2] : "";
  const fs::path source = argc > 3 ? argv[3] : "";
  const auto prims = small_package();

  put(out / "package" / "small.glb", glb_bytes(prims));
  const fs::path tmp = out / "tmp";
  fs::create_directories(tmp);
  write_gl_raw(tmp / package_format::kRawFile, tmp / package_format::kRawLayoutFile, prims);
  put(out / "gl_raw" / "small", slurp(tmp / package_format::kRawLayoutFile) + std::string(1, '\0') + slurp(tmp / package_format::kRawFile));
  fs::remove_all(tmp);

  RgbaImage img{16, 16, std::vector<uint8_t>(16 * 16 * 4, 255)};
  for (int i = 0; i < 16 * 16; ++i) img.pixels[4 * i] = img.pixels[4 * i + 1] = img.pixels[4 * i + 2] = uint8_t(i);
  put(out / "mask" / "gradient.png", png_bytes(img));
  // The other formats stb_image reads, from stb's own writer.
  const auto to_string = [](void* context, void* data, int size) { static_cast<std::string*>(context)->append(static_cast<char*>(data), size); };
  std::string bmp, tga, jpg;
  stbi_write_bmp_to_func(to_string, &bmp, 16, 16, 4, img.pixels.data());
  stbi_write_tga_to_func(to_string, &tga, 16, 16, 4, img.pixels.data());
  stbi_write_jpg_to_func(to_string, &jpg, 16, 16, 4, img.pixels.data(), 80);
  put(out / "mask" / "gradient.bmp", bmp);
  put(out / "mask" / "gradient.tga", tga);
  put(out / "mask" / "gradient.jpg", jpg);
  put(out / "mask" / "grey.pgm", "P5 4 4 255\n" + std::string(16, char(200)));

  put(out / "face_list" / "spaces.txt", "0 1 2 3\n17 999\n");
  put(out / "face_list" / "commas.txt", "5,4,3,\r\n3,\t998");

  fs::create_directories(out / "hair");
  write_hair(out / "hair" / "two.hair", {3, 2}, {{0, 0, 0}, {0, 1, 0}, {0, 2, 0}, {1, 0, 0}, {1, 1, 0}}, "seed");
  put(out / "usc_hair" / "two.data", usc({{0, 0, 0, 0, 1, 0, 0, 2, 0}, {1, 0, 0}}));

  put(out / "manifest" / "identity.json",
      R"({"frame": {"head_from_file": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}, "source": {"units": "m"}})");
  put(out / "scene" / "minimal.json", R"({"package": "package"})");
  if (!source.empty()) {
    if (fs::exists(source / "results/demo/manifest.json"))
      put(out / "manifest" / "demo.json", slurp(source / "results/demo/manifest.json"));
    for (const fs::path dir : {source / "assets/scenes", source / "tests/cli/scenes"})
      if (fs::is_directory(dir))
        for (const auto& e : fs::directory_iterator(dir)) put(out / "scene" / e.path().filename(), slurp(e.path()));
  }
  if (!assets.empty() && fs::exists(assets / "grooms/Bangs_100.hair"))
    put(out / "hair" / "bangs.hair", slurp(assets / "grooms/Bangs_100.hair"));
  std::printf("fuzz_seeds: wrote the seeds to %s\n", out.string().c_str());
  return 0;
}
