// Character exports: a head with the helper geometry character generators
// write beside the skin (eyeballs and a tongue inside, eyelashes, a
// hair-proxy shell 1 cm outside the skull, joint-marker cubes, a clothing
// sheet), each a group of its own, gives the scalp of the bare head within
// 2 % of its area, with no flags, and lists every helper as left out.
#include <gtest/gtest.h>

#include "core/error.h"
#include "io/write_obj.h"
#include "scalp_tools/character_helpers.h"
#include "scalp_tools/preprocess.h"
#include "support/meshes.h"
#include "support/test_paths.h"

using namespace hairlod;

namespace {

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
    write_obj(add_character_helpers(bare, bare_stated.landmarks), dir / "character.obj");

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

TEST(HelperGeometry, APedestalLargerThanTheHeadIsNamedAndCanBeExcluded) {
  // A bust on a plinth exported as two pieces, the plinth the larger: the
  // largest piece is no head, so the run stops naming --exclude-group, and
  // excluding the plinth's group gives the bare head's scalp.
  const auto dir = test::temp_dir("pedestal");
  PreprocessRequest bare_request;
  bare_request.import.path = test::synthetic_head_obj();
  bare_request.roots.count = 1000;
  const PreprocessResult bare = preprocess(bare_request);
  TriMesh bust = bare.imported.mesh;
  bust.parts = {{"skin", ""}};
  bust.face_part.assign(bust.faces.size(), 0);
  bust.corner_uv.clear();
  TriMesh plinth = test::cube();  // 50 x 50 cm, 50 cm tall, under the neck
  for (auto& v : plinth.vertices) v = Eigen::Vector3d(0.5 * v.x() - 0.25, -0.7 + 0.5 * v.y(), 0.5 * v.z() - 0.25);
  const int base = static_cast<int>(bust.vertices.size());
  bust.parts.push_back({"Plinth", ""});
  bust.vertices.insert(bust.vertices.end(), plinth.vertices.begin(), plinth.vertices.end());
  for (const auto& f : plinth.faces) bust.faces.push_back(f + Eigen::Vector3i::Constant(base)), bust.face_part.push_back(1);
  write_obj(bust, dir / "bust.obj");

  PreprocessRequest req = bare_request;
  req.import.path = dir / "bust.obj";
  try {
    preprocess(req);
    ADD_FAILURE() << "a plinth taken for the head gave no error";
  } catch (const Error& e) {
    std::printf("bust on a plinth: %s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("--exclude-group"), std::string::npos);
  }
  req.import.exclude_groups = {"Plin*"};
  const PreprocessResult r = preprocess(req);
  EXPECT_NEAR(r.scalp_area_m2, bare.scalp_area_m2, 0.02 * bare.scalp_area_m2);
  EXPECT_EQ(r.imported.report.excluded_faces, 12);
}
