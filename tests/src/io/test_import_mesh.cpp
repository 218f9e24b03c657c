#include "io/import_mesh.h"

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>

#include "core/error.h"
#include "geometry/mesh_topology.h"
#include "io/write_obj.h"
#include "support/test_paths.h"
#include "synth/synthetic_head.h"

using namespace hairlod;

namespace {

ImportResult load(const std::filesystem::path& path, std::optional<LengthUnit> units = std::nullopt,
                  HeadFrame frame = {}) {
  ImportRequest r;
  r.path = path;
  r.units = units;
  r.frame_source = FrameSource::axes;
  r.frame = frame;
  return import_mesh(r);
}

// Writes `mesh` with every coordinate divided by metres_per_unit(u) and `to_file` applied.
std::filesystem::path write_as(const TriMesh& mesh, LengthUnit u, const std::string& name,
                               const Eigen::Matrix3d& to_file = Eigen::Matrix3d::Identity()) {
  TriMesh m = mesh;
  for (auto& v : m.vertices) v = to_file * v / metres_per_unit(u);
  const auto path = test::temp_dir("import") / name;
  write_obj(m, path);
  return path;
}

}  // namespace

TEST(ImportMesh, LeePerrySmithScanIsOneClosedGenusZeroSurfaceInMetres) {
  ASSERT_TRUE(test::have(test::lee_perry_smith()));
  const ImportResult r = load(test::lee_perry_smith());
  const MeshTopology t = mesh_topology(r.mesh);
  EXPECT_EQ(t.vertices, 8844);
  EXPECT_EQ(t.faces, 2 * 8842);  // quads, triangulated
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.border_edges, 0);
  EXPECT_EQ(t.nonmanifold_edges, 0);
  EXPECT_EQ(t.euler_characteristic(), 2);
  EXPECT_EQ(r.report.units, LengthUnit::m);
  EXPECT_TRUE(r.report.units_detected);
  EXPECT_GT(r.report.merged_vertices, 0);  // assimp split it at UV seams
  EXPECT_EQ(r.mesh.corner_uv.size(), 3 * r.mesh.faces.size());
}

TEST(ImportMesh, RescaledScanIsDetectedInItsUnitAndComesBackInMetres) {
  ASSERT_TRUE(test::have(test::lee_perry_smith()));
  const ImportResult metres = load(test::lee_perry_smith(), LengthUnit::m);
  const double height = bounds(metres.mesh.vertices).extent().y();
  for (LengthUnit u : {LengthUnit::mm, LengthUnit::cm, LengthUnit::dm, LengthUnit::in}) {
    const ImportResult r = load(write_as(metres.mesh, u, "scan_" + unit_name(u) + ".obj"));
    EXPECT_EQ(r.report.units, u);
    EXPECT_NEAR(bounds(r.mesh.vertices).extent().y(), height, 0.1 * height) << unit_name(u);
  }
}

TEST(ImportMesh, FullBodyColladaIsDetectedInMetres) {
  ASSERT_TRUE(test::have(test::human_zae()));
  const ImportResult r = load(test::human_zae());
  EXPECT_EQ(r.report.units, LengthUnit::m);
  const double height = bounds(r.mesh.vertices).extent().y();
  EXPECT_GT(height, 1.4);  // an adult standing, within the right unit
  EXPECT_LT(height, 2.1);
  EXPECT_GT(r.report.head_breadth_m, 0.13);
  EXPECT_LT(r.report.head_breadth_m, 0.21);
}

TEST(ImportMesh, ZUpFileComesInYUp) {
  SyntheticHeadParams p;
  p.subdivisions = 3;
  const TriMesh head = make_synthetic_head(p);
  // File frame of 3ds Max: up +Z, front -Y; file = M * head.
  Eigen::Matrix3d file_from_head;
  file_from_head << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  const auto path = write_as(head, LengthUnit::cm, "zup_cm.obj", file_from_head);
  const ImportResult r = load(path, std::nullopt, HeadFrame{{2, +1}, {1, -1}});
  EXPECT_EQ(r.report.units, LengthUnit::cm);
  ASSERT_EQ(r.mesh.vertices.size(), head.vertices.size());
  // Back in the head frame and in metres: every vertex on the analytic surface again.
  for (const auto& v : r.mesh.vertices) ASSERT_NEAR(synthetic_head_radial_gap(p, v), 0, 1e-7);
  EXPECT_NEAR(bounds(r.mesh.vertices).max.y(), bounds(head.vertices).max.y(), 1e-7);
}

TEST(ImportMesh, ObjRoundTripKeepsGroupsAsParts) {
  SyntheticHeadParams p;
  p.subdivisions = 3;
  const TriMesh head = make_synthetic_head(p);
  const ImportResult r = load(write_as(head, LengthUnit::m, "groups.obj"), LengthUnit::m);
  ASSERT_EQ(r.mesh.faces.size(), head.faces.size());
  int scalp_faces = 0, expected = 0;
  for (size_t f = 0; f < head.faces.size(); ++f) {
    expected += head.face_part[f] == 1;
    scalp_faces += r.mesh.parts[r.mesh.face_part[f]].name == "scalp";
  }
  EXPECT_EQ(scalp_faces, expected);
  EXPECT_GT(expected, 0);
}

TEST(ImportMesh, HostileHeaderIsRefusedBeforeAssimpAllocates) {
  const auto path = test::assimp_models() / "invalid/OutOfMemory.off";
  ASSERT_TRUE(test::have(path));
  const auto start = std::chrono::steady_clock::now();
  try {
    load(path);
    FAIL() << "OutOfMemory.off was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("OutOfMemory.off"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("353535235358"), std::string::npos);
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 2.0);
}

TEST(ImportMesh, NonPerpendicularFrameIsAUserError) {
  EXPECT_THROW(load(test::synthetic_head_obj(), std::nullopt, HeadFrame{{1, 1}, {1, -1}}), Error);
}

// assimp is handed a canonical path; its warnings must still name files the
// way the user did (committed manifests carried this machine's folders).
TEST(ImportMesh, WarningsNameFilesByThePathGivenNotTheCanonicalOne) {
  ASSERT_TRUE(test::have(test::lee_perry_smith()));
  const std::filesystem::path given = std::filesystem::relative(test::lee_perry_smith());
  const std::string canonical = std::filesystem::weakly_canonical(given).parent_path().string() + "/";
  ASSERT_TRUE(given.is_relative());
  bool named = false;
  const std::string given_dir = given.parent_path().string() + "/";
  for (const std::string& w : load(given).report.warnings) {
    if (w.find(".mtl") == std::string::npos) continue;
    named = true;  // the scan's OBJ names a material file it does not ship
    // The canonical folder may appear only inside the given one (a relative
    // path through a symlink can spell it out).
    std::string rest = w;
    for (size_t at; (at = rest.find(given_dir)) != std::string::npos;) rest.erase(at, given_dir.size());
    EXPECT_EQ(rest.find(canonical), std::string::npos) << w;
  }
  EXPECT_TRUE(named) << "no warning about the scan's missing material file";
}
