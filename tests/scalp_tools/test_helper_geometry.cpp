// Character exports: a head with the helper geometry character generators
// write beside the skin (eyeballs and a tongue inside, eyelashes, a
// hair-proxy shell 1 cm outside the skull, joint-marker cubes, a clothing
// sheet), each a group of its own, gives the scalp of the bare head within
// 2 % of its area, with no flags, and lists every helper as left out.
#include <gtest/gtest.h>

#include "geometry/vertex_normals.h"
#include "io/write_obj.h"
#include "scalp_tools/preprocess.h"
#include "support/test_paths.h"
#include "synth/synthetic_head.h"

using namespace hairlod;

namespace {

// Appends `piece` to `mesh` as a part of its own named `name`.
void add_part(TriMesh& mesh, const TriMesh& piece, const std::string& name) {
  const int base = static_cast<int>(mesh.vertices.size()), part = static_cast<int>(mesh.parts.size());
  if (mesh.face_part.empty()) {
    mesh.parts.push_back({"skin", ""});
    mesh.face_part.assign(mesh.faces.size(), 0);
    mesh.corner_uv.clear();
    return add_part(mesh, piece, name);
  }
  mesh.parts.push_back({name, ""});
  mesh.vertices.insert(mesh.vertices.end(), piece.vertices.begin(), piece.vertices.end());
  for (const auto& f : piece.faces) mesh.faces.push_back(f + Eigen::Vector3i::Constant(base)), mesh.face_part.push_back(part);
}

TriMesh ellipsoid(const Eigen::Vector3d& centre, const Eigen::Vector3d& semi_axes) {
  SyntheticHeadParams p;
  p.subdivisions = 2;
  TriMesh m = make_synthetic_head(p);
  m.parts.clear(), m.face_part.clear(), m.corner_uv.clear();
  for (auto& v : m.vertices) v = centre + v.normalized().cwiseProduct(semi_axes);
  return m;
}

TriMesh box(const Eigen::Vector3d& centre, double side) {
  TriMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back(centre + side * (Eigen::Vector3d(i & 1, (i >> 1) & 1, (i >> 2) & 1) - Eigen::Vector3d::Constant(0.5)));
  m.faces = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
             {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

// A flat rectangle split into n x n quads, corner at `origin`, spanned by u and v.
TriMesh sheet(const Eigen::Vector3d& origin, const Eigen::Vector3d& u, const Eigen::Vector3d& v, int n) {
  TriMesh m;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) m.vertices.push_back(origin + u * (double(i) / n) + v * (double(j) / n));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int a = i * (n + 1) + j;
      m.faces.emplace_back(a, a + n + 1, a + 1);
      m.faces.emplace_back(a + 1, a + n + 1, a + n + 2);
    }
  return m;
}

// The skull above 0.5 S below the crown, pushed 1 cm out along the normals: an open cap.
TriMesh shell(const TriMesh& head, const HeadLandmarks& l) {
  const auto normals = vertex_normals(head);
  TriMesh cap;
  std::vector<int> index(head.vertices.size(), -1);
  for (const auto& f : head.faces) {
    bool keep = true;
    for (int k = 0; k < 3; ++k) keep &= head.vertices[f[k]].y() > l.crown.y() - 0.5 * l.cap_breadth_m;
    if (!keep) continue;
    Eigen::Vector3i g;
    for (int k = 0; k < 3; ++k) {
      if (index[f[k]] < 0) {
        index[f[k]] = static_cast<int>(cap.vertices.size());
        cap.vertices.push_back(head.vertices[f[k]] + 0.01 * normals[f[k]]);
      }
      g[k] = index[f[k]];
    }
    cap.faces.push_back(g);
  }
  return cap;
}

// Eyes 1.8 cm behind the face's front at eye height, a tongue behind the lips,
// lashes in front of the eyes, the shell, cubes at the neck and shoulders, a shirt sheet.
TriMesh character_export(const TriMesh& head, const HeadLandmarks& l) {
  const double s = l.cap_breadth_m;
  TriMesh m = head;
  m.parts.clear(), m.face_part.clear(), m.corner_uv.clear();
  auto front_at = [&](double x, double y) {
    double z = -1e300;
    for (const auto& v : head.vertices)
      if (std::abs(v.x() - x) < 0.03 * s && std::abs(v.y() - y) < 0.03 * s) z = std::max(z, v.z());
    return z;
  };
  const double eye_y = l.crown.y() - 0.72 * s, mouth_y = l.crown.y() - 1.12 * s;
  for (double side : {-1.0, 1.0}) {
    const double x = l.crown.x() + side * 0.2 * s, z = front_at(x, eye_y);
    add_part(m, ellipsoid({x, eye_y, z - 0.018}, Eigen::Vector3d::Constant(0.012)), side < 0 ? "EyeRight" : "EyeLeft");
    add_part(m, sheet({x - 0.012, eye_y + 0.008, z + 0.004}, {0.024, 0, 0}, {0, 0.002, 0.006}, 4),
             side < 0 ? "LashesRight" : "LashesLeft");
  }
  add_part(m, ellipsoid({l.crown.x(), mouth_y, front_at(l.crown.x(), mouth_y) - 0.045}, {0.02, 0.008, 0.03}), "Tongue");
  add_part(m, shell(head, l), "HairProxy");
  for (double side : {-1.0, 1.0})
    for (double depth : {1.6, 2.0}) add_part(m, box({l.crown.x() + side * 0.5 * s, l.crown.y() - depth * s, l.crown.z()}, 0.02), "Joint");
  add_part(m, sheet({l.crown.x() - 0.2, l.crown.y() - 2.3 * s, l.crown.z() + 0.12}, {0.4, 0, 0}, {0, 0.25, 0}, 8), "Shirt");
  return m;
}

PreprocessResult automatic(const std::filesystem::path& path) {
  PreprocessRequest req;
  req.import.path = path;
  req.roots.count = 2000;
  return preprocess(req);
}

}  // namespace

TEST(HelperGeometry, CharacterExportsGiveTheBareHeadsScalp) {
  struct Case {
    std::string name;
    std::filesystem::path path;
    HeadFrame axes;
    std::optional<LengthUnit> units;
  };
  for (const Case& c : {Case{"lee_perry_smith", test::lee_perry_smith(), {}, LengthUnit::m},
                        Case{"synthetic", test::synthetic_head_obj(), {}, LengthUnit::m},
                        Case{"bangs", test::bangs_head(), {{0, +1}, {1, -1}}, LengthUnit::mm}}) {
    SCOPED_TRACE(c.name);
    ASSERT_TRUE(test::have(c.path));
    // The bare head in the head frame, metres, as the file's stated axes give it.
    PreprocessRequest stated;
    stated.import.path = c.path;
    stated.import.frame_source = FrameSource::axes;
    stated.import.frame = c.axes;
    stated.import.units = c.units;
    stated.roots.count = 2000;
    const PreprocessResult bare_stated = preprocess(stated);
    const auto dir = test::temp_dir(c.name);
    TriMesh bare = bare_stated.imported.mesh;
    bare.parts.clear(), bare.face_part.clear(), bare.corner_uv.clear();
    write_obj(bare, dir / "bare.obj");
    write_obj(character_export(bare, bare_stated.landmarks), dir / "character.obj");

    const PreprocessResult plain = automatic(dir / "bare.obj"), dressed = automatic(dir / "character.obj");
    std::printf("%s: scalp %.1f cm2 bare, %.1f cm2 with helpers (%+.2f%%); %zu pieces left out:", c.name.c_str(),
                plain.scalp_area_m2 * 1e4, dressed.scalp_area_m2 * 1e4,
                100 * (dressed.scalp_area_m2 / plain.scalp_area_m2 - 1), dressed.imported.skin.left_out.size());
    for (const auto& p : dressed.imported.skin.left_out) std::printf(" %s (%s)", p.parts.c_str(), p.inside ? "inside" : "outside");
    std::printf("\n");
    EXPECT_NEAR(dressed.scalp_area_m2, plain.scalp_area_m2, 0.02 * plain.scalp_area_m2);
    EXPECT_EQ(dressed.imported.skin.left_out.size(), 11u);  // 2 eyes, 2 lashes, tongue, shell, 4 cubes, shirt
    // Inside or outside: on the synthetic head, whose eyes and tongue are
    // inside by construction (its analytic surface); on the scan the helpers
    // are placed by rule of thumb and may poke through its eye sockets.
    if (c.name == "synthetic")
      for (const auto& p : dressed.imported.skin.left_out) {
        const bool should_be_inside = p.parts.rfind("Eye", 0) == 0 || p.parts == "Tongue";
        EXPECT_EQ(p.inside, should_be_inside) << p.parts;
      }
    for (const Gate& g : dressed.gates) EXPECT_TRUE(g.pass) << g.message();
  }
}
