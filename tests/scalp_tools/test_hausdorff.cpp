// The parallel, seeded Hausdorff distance remesh_scalp reports, against
// analytic answers and against CGAL's public sequential call on real scalps.
#include <gtest/gtest.h>

#include "scalp_tools/cgal/remesh_scalp.h"
#include "scalp_tools/preprocess.h"
#include "support/scalps.h"

using namespace hairlod;

namespace {

// n x n squares of side `side` metres (support/scalps.h), the centre vertex
// lifted by `apex` (n even).
TriMesh grid(int n, double side, double apex = 0) {
  TriMesh m = test::flat_patch(n * side, n);
  m.vertices[size_t((n / 2) * (n + 1) + n / 2)].z() = apex;
  return m;
}

}  // namespace

TEST(Hausdorff, ParallelCopyIsItsOffset) {
  const TriMesh a = grid(16, 1e-3);
  TriMesh b = a;
  for (auto& v : b.vertices) v.z() += 0.7e-3;
  EXPECT_NEAR(symmetric_hausdorff(a, b), 0.7e-3, kHausdorffErrorBound_m);
}

TEST(Hausdorff, TentAgainstItsBaseIsTheApexHeight) {
  // Flat -> tent is under the apex height (the tent's sides slope away), tent -> flat is the apex itself.
  const TriMesh flat = grid(16, 1e-3), tent = grid(16, 1e-3, 1.3e-3);
  EXPECT_NEAR(symmetric_hausdorff(flat, tent), 1.3e-3, kHausdorffErrorBound_m);
  EXPECT_NEAR(symmetric_hausdorff(tent, flat), 1.3e-3, kHausdorffErrorBound_m);
}

TEST(Hausdorff, AgreesWithCgalsSequentialCallOnRealScalps) {
  for (const auto& path : {test::synthetic_head_obj(), test::lee_perry_smith()}) {
    ASSERT_TRUE(test::have(path));
    PreprocessRequest req;
    req.import.path = path;
    req.roots.count = 100;
    const PreprocessResult r = preprocess(req);
    const double ours = symmetric_hausdorff(r.remeshed.mesh, r.separated.mesh);
    const double cgal = symmetric_hausdorff_cgal(r.remeshed.mesh, r.separated.mesh);
    std::printf("%s: Hausdorff ours %.6f mm, CGAL sequential %.6f mm\n", path.filename().c_str(), ours * 1e3,
                cgal * 1e3);
    // Both are within the error bound of the true distance.
    EXPECT_NEAR(ours, cgal, 2 * kHausdorffErrorBound_m);
    EXPECT_EQ(r.remeshed.hausdorff_m, ours);
  }
}
