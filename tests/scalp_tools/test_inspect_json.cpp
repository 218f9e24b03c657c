#include "scalp_tools/inspect_command.h"

#include <gtest/gtest.h>

#include "support/test_paths.h"
#include "synth/synthetic_head.h"

using namespace hairlod;

TEST(InspectJson, SyntheticHeadReportHasEveryKeyWithTheRightValues) {
  ImportRequest request;
  request.path = test::synthetic_head_obj();
  ASSERT_TRUE(test::have(request.path));
  const ImportResult imported = import_mesh(request);
  const nlohmann::json j = inspection_json(request, imported, mesh_topology(imported.mesh));
  EXPECT_EQ(j["vertices"], 10242);
  EXPECT_EQ(j["faces"], 20480);
  EXPECT_EQ(j["components"], 1);
  EXPECT_EQ(j["border_edges"], 0);
  EXPECT_EQ(j["nonmanifold_edges"], 0);
  EXPECT_EQ(j["euler_characteristic"], 2);
  EXPECT_EQ(j["units"], "m");
  EXPECT_EQ(j["frame"]["up"], "+Y");
  EXPECT_EQ(j["frame"]["front"], "+Z");
  // Bounds: the neck's flat bottom and the crown (the cranium's vertical semi-axis).
  const SyntheticHeadParams p;
  EXPECT_NEAR(j["bbox_m"]["min"][1].get<double>(), p.neck_bottom_y_m, 1e-3);
  EXPECT_NEAR(j["bbox_m"]["max"][1].get<double>(), p.cranium_semi_axes_m.y(), 1e-3);
}
