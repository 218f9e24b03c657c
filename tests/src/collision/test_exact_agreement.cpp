// Our segment-box and point-shell tests against the exact CGAL referee.
// Tolerance band: a disagreement is allowed only where the exact answer
// itself flips when the query moves by eps along an axis, i.e. the query is
// within eps of the decision boundary, with eps = 1e-10 * max(1, |coordinate|)
// (about 500 ulps of the largest coordinate: the slab method divides once per
// axis, the shell test normalises one normal). Every other disagreement fails.
#include <gtest/gtest.h>

#include <random>

#include "collision/point_scalp.h"
#include "collision/segment_box.h"
#include "reference/exact_cgal.h"

using namespace hairlod;

namespace {

double eps_for(double magnitude) { return 1e-10 * std::max(1.0, magnitude); }

struct Counts {
  int queries = 0, hits = 0, disagreements = 0, in_band = 0;
};

// Segment sets around the box [0, 1]^3 shifted by `offset`.
std::vector<Segment3> segment_set(const std::string& kind, int n, std::mt19937& rng, const Eigen::Vector3d& offset) {
  std::uniform_real_distribution<double> u(-0.5, 1.5), unit(0, 1);
  std::uniform_int_distribution<int> axis(0, 2), side(0, 1);
  std::vector<Segment3> out;
  for (int i = 0; i < n; ++i) {
    Segment3 s{Eigen::Vector3d(u(rng), u(rng), u(rng)), Eigen::Vector3d(u(rng), u(rng), u(rng))};
    if (kind == "grazing") {  // lying in a face's plane
      const int k = axis(rng);
      s.a[k] = s.b[k] = side(rng);
    } else if (kind == "on_edges") {  // endpoints on the box's edges and corners
      for (Eigen::Vector3d* p : {&s.a, &s.b}) {
        const int k = axis(rng);
        for (int j = 0; j < 3; ++j) (*p)[j] = j == k ? unit(rng) : side(rng);
      }
    } else if (kind == "zero_length") {
      s.b = s.a;
    }
    s.a += offset, s.b += offset;
    out.push_back(s);
  }
  return out;
}

bool exact_flips_nearby(const Segment3& s, const Box3& box, double eps) {
  const bool at = exact::segment_intersects_box(s, box);
  for (int k = 0; k < 3; ++k)
    for (double sign : {-1.0, 1.0}) {
      Segment3 t = s;
      t.a[k] += sign * eps, t.b[k] += sign * eps;
      if (exact::segment_intersects_box(t, box) != at) return true;
    }
  return false;
}

}  // namespace

TEST(ExactAgreement, SegmentBoxSlabMethodAgreesWithCgalOutsideTheBand) {
  std::mt19937 rng(17);
  for (const Eigen::Vector3d& offset : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1e4, -1e4, 1e4)})
    for (const std::string kind : {"uniform", "grazing", "on_edges", "zero_length", "zero_extent_box"}) {
      Box3 box{offset, offset + Eigen::Vector3d::Ones()};
      if (kind == "zero_extent_box") box.max = box.min + Eigen::Vector3d(1, 1, 0);  // a rectangle
      Counts c;
      for (const Segment3& s : segment_set(kind == "zero_extent_box" ? "uniform" : kind, 1500, rng, offset)) {
        const bool ours = segment_intersects_box(s, box), truth = exact::segment_intersects_box(s, box);
        ++c.queries;
        c.hits += truth;
        if (ours == truth) continue;
        ++c.disagreements;
        const bool band = exact_flips_nearby(s, box, eps_for(offset.cwiseAbs().maxCoeff() + 2));
        c.in_band += band;
        EXPECT_TRUE(band) << kind << " offset " << offset.x() << ": ours " << ours << ", exact " << truth << ", segment "
                          << s.a.transpose() << " -> " << s.b.transpose();
      }
      std::printf("segment-box %-15s offset %-6g: %d queries, %d exact hits, %d disagreements (%d in band)\n",
                  kind.c_str(), offset.x(), c.queries, c.hits, c.disagreements, c.in_band);
      EXPECT_GT(c.hits, 0);
      // Segments ending on the box's edges always touch it; every other set must also miss.
      if (kind != "on_edges") {
        EXPECT_LT(c.hits, c.queries) << kind;
      }
    }
}

TEST(ExactAgreement, PaperShellTestAgreesWithCgalOutsideTheBand) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-0.2, 1.2), z(-0.004, 0.002);
  const ShellParams shell;
  for (const Eigen::Vector3d& offset : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1e4, 1e4, -1e4)}) {
    // A tilted triangle, so the plane is not axis-aligned.
    const Eigen::Vector3d a = offset, b = offset + Eigen::Vector3d(0.01, 0.002, 0.001),
                          c = offset + Eigen::Vector3d(0.001, 0.012, -0.002);
    TriMesh tri;
    tri.vertices = {a, b, c};
    tri.faces = {{0, 1, 2}};
    const PointScalpCollider ours(tri, shell, PointScalpMethod::exhaustive);
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    const double eps = eps_for(offset.cwiseAbs().maxCoeff() + 1);
    Counts counts;
    for (int i = 0; i < 20000; ++i) {
      const double s = u(rng), t = u(rng);
      const Eigen::Vector3d p = a + s * (b - a) + t * (c - a) + z(rng) * n;
      const bool mine = ours.query(p).hit, truth = exact::point_in_triangle_shell(p, a, b, c, shell);
      ++counts.queries;
      counts.hits += truth;
      if (mine == truth) continue;
      ++counts.disagreements;
      bool band = false;
      for (int k = 0; k < 3 && !band; ++k)
        for (double sign : {-1.0, 1.0}) {
          Eigen::Vector3d q = p;
          q[k] += sign * eps;
          band |= exact::point_in_triangle_shell(q, a, b, c, shell) != truth;
        }
      counts.in_band += band;
      EXPECT_TRUE(band) << "offset " << offset.x() << ": ours " << mine << ", exact " << truth;
    }
    std::printf("point-shell offset %-6g: %d queries, %d exact hits, %d disagreements (%d in band)\n", offset.x(),
                counts.queries, counts.hits, counts.disagreements, counts.in_band);
    EXPECT_GT(counts.hits, 1000);
  }
}
