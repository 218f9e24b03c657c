// The continuous (swept) point-scalp test: its segment-triangle predicate
// against exact CGAL on every face, the collider's earliest contact against
// brute force, and tunnelling against the discrete test.
//
// Tolerance band: a disagreement with the exact referee is allowed only where
// a perturbation of size eps gives our answer exactly, eps = 1e-10 * the
// largest coordinate involved (about 1e-11 m on a head):
//   we say contact, exact says none: the segment passes within eps of the
//     triangle (or p1 within eps of every plane of a shell);
//   we say none, exact says contact: moving the segment, or one of its ends,
//     by eps along an axis parts them.
// (Axis moves alone do not do for the first kind: a segment lying within
// 1e-18 m of a face's plane, or passing 1e-19 m beside a vertex with a narrow
// corner, stays apart from the triangle under all six.)
// Why that size: each orientation test is a product of three rounded
// differences, right in sign unless the exact value is within a few tens of
// ulps of the coordinates' scale times the conditioning of the configuration
// (short edges, a segment nearly in the plane); 1e-10 is ~5e5 ulps, room for
// that conditioning and still far below anything a simulation resolves. The
// tests print the largest distance actually seen. Every other disagreement
// fails.
#include <gtest/gtest.h>

#include <random>

#include "collision/point_scalp.h"
#include "collision/segment_triangle.h"
#include "collision/swept_point_scalp.h"
#include "reference/exact_cgal.h"
#include "scalp_tools/preprocess.h"
#include "support/scalps.h"

using namespace hairlod;
using test::flat_patch;

namespace {

struct Tri {
  Eigen::Vector3d a, b, c;
};
Tri tri(const TriMesh& m, int f) {
  return {m.vertices[m.faces[f][0]], m.vertices[m.faces[f][1]], m.vertices[m.faces[f][2]]};
}
Eigen::Vector3d normal_of(const Tri& t) { return (t.b - t.a).cross(t.c - t.a).normalized(); }
// A uniform point on t (two draws from rng).
Eigen::Vector3d point_on(const Tri& t, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  double x = u(rng), y = u(rng);
  if (x + y > 1) x = 1 - x, y = 1 - y;
  return t.a + x * (t.b - t.a) + y * (t.c - t.a);
}
std::vector<TrianglePlanes> planes_of(const TriMesh& m) {
  std::vector<TrianglePlanes> out;
  for (int f = 0; f < static_cast<int>(m.faces.size()); ++f)
    out.push_back(triangle_planes(tri(m, f).a, tri(m, f).b, tri(m, f).c));
  return out;
}

// Exact comparison of boxes: disjoint boxes mean no contact, exactly.
bool boxes_overlap(const Segment3& s, const Tri& t, double margin = 0) {
  const Eigen::Vector3d lo = t.a.cwiseMin(t.b).cwiseMin(t.c).array() - margin;
  const Eigen::Vector3d hi = t.a.cwiseMax(t.b).cwiseMax(t.c).array() + margin;
  return (s.a.cwiseMin(s.b).array() <= hi.array()).all() && (s.a.cwiseMax(s.b).array() >= lo.array()).all();
}
bool exact_contact(const Segment3& s, const Tri& t) {
  return boxes_overlap(s, t) && exact::segment_intersects_triangle(s, t.a, t.b, t.c);
}

// Whether p is within the triangle's box grown by twice the shell: a
// conservative filter (the shell lies inside the box grown by the shell).
bool near_box(const Eigen::Vector3d& p, const Tri& t, const ShellParams& shell) {
  const double g = 2 * (shell.thickness_m + shell.tolerance_m);
  const Eigen::Vector3d lo = t.a.cwiseMin(t.b).cwiseMin(t.c).array() - g,
                        hi = t.a.cwiseMax(t.b).cwiseMax(t.c).array() + g;
  return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
}

double eps_for(const Segment3& s, const Tri& t) {
  double m = 0;
  for (const Eigen::Vector3d* v : {&s.a, &s.b, &t.a, &t.b, &t.c}) m = std::max(m, v->cwiseAbs().maxCoeff());
  return 1e-10 * m;
}

// Distance from a segment to a triangle they do not touch: attained between
// the segment and an edge (exact, rounded once) or between an end and the
// triangle's interior (its plane distance where it projects inside; double
// rounding of ~1e-17 m, far below eps).
double segment_triangle_distance(const Segment3& s, const Tri& t) {
  const Eigen::Vector3d v[3] = {t.a, t.b, t.c};
  double d2 = 1e300;
  for (int k = 0; k < 3; ++k) d2 = std::min(d2, exact::segment_squared_distance(s, {v[k], v[(k + 1) % 3]}));
  const Eigen::Vector3d n = normal_of(t);
  for (const Eigen::Vector3d* p : {&s.a, &s.b}) {
    bool inside = true;
    for (int k = 0; k < 3; ++k) inside = inside && n.cross(v[(k + 1) % 3] - v[k]).dot(*p - v[k]) >= 0;
    if (inside) d2 = std::min(d2, std::pow(n.dot(*p - t.a), 2));
  }
  return std::sqrt(d2);
}

// Whether p is within eps of every plane of the triangle's shell.
bool near_shell(const Eigen::Vector3d& p, const Tri& t, const ShellParams& shell, double eps) {
  const Eigen::Vector3d n = normal_of(t), v[3] = {t.a, t.b, t.c};
  const double s = n.dot(p - t.a);
  if (s < -shell.thickness_m - eps || s > shell.tolerance_m + eps) return false;
  for (int k = 0; k < 3; ++k)
    if (n.cross(v[(k + 1) % 3] - v[k]).normalized().dot(p - v[k]) < -eps) return false;
  return true;
}

// Whether moving the segment, or one end, by eps along an axis changes the exact answer.
template <class Predicate>
bool exact_flips_nearby(const Segment3& s, double eps, const Predicate& exact_answer) {
  const bool at = exact_answer(s);
  for (int k = 0; k < 3; ++k)
    for (double sign : {-1.0, 1.0})
      for (int moved : {0, 1, 2}) {  // both ends, a, b
        Segment3 t = s;
        if (moved != 2) t.a[k] += sign * eps;
        if (moved != 1) t.b[k] += sign * eps;
        if (exact_answer(t) != at) return true;
      }
  return false;
}

// Seeded segment sets near the scalp, each probing one hard case.
std::vector<Segment3> segments(const TriMesh& m, const std::string& kind, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> face(0, static_cast<int>(m.faces.size()) - 1), corner(0, 2);
  std::uniform_real_distribution<double> u(0, 1), wide(-0.5, 1.5), step(-0.005, 0.005), offset(-0.004, 0.004);
  const auto on_face = [&](const Tri& t) { return point_on(t, rng); };
  const auto random_step = [&] { return Eigen::Vector3d(step(rng), step(rng), step(rng)); };
  std::vector<Segment3> out;
  for (int i = 0; i < n; ++i) {
    const Tri t = tri(m, face(rng));
    const Eigen::Vector3d v[3] = {t.a, t.b, t.c};
    Segment3 s;
    if (kind == "near_scalp") {  // from within 4 mm of the scalp, up to 8.7 mm long
      s.a = on_face(t) + offset(rng) * normal_of(t);
      s.b = s.a + random_step();
    } else if (kind == "in_face_plane") {  // both ends in the face's plane, often across its edges
      s.a = t.a + wide(rng) * (t.b - t.a) + wide(rng) * (t.c - t.a);
      s.b = t.a + wide(rng) * (t.b - t.a) + wide(rng) * (t.c - t.a);
    } else if (kind == "through_vertex") {
      const Eigen::Vector3d r = random_step();
      const Eigen::Vector3d& c = v[corner(rng)];
      s = {c + r, c - r};
    } else if (kind == "through_edge") {
      const int k = corner(rng);
      const Eigen::Vector3d e = v[k] + u(rng) * (v[(k + 1) % 3] - v[k]), r = random_step();
      s = {e + r, e - r};
    } else if (kind == "ending_on_face") {
      s.b = i % 2 ? on_face(t) : v[corner(rng)];
      s.a = s.b + random_step();
    } else if (kind == "zero_length") {  // a vertex, or a point near the scalp
      s.a = i % 2 ? v[corner(rng)] : Eigen::Vector3d(on_face(t) + offset(rng) * 1e-3 * normal_of(t));
      s.b = s.a;
    }
    out.push_back(s);
  }
  return out;
}

struct Agreement {
  long long pairs = 0, exact_hits = 0, disagreements = 0, in_band = 0;
  double widest = 0;  // largest distance between a segment and a triangle we said it touched
};

// The predicate on every face of m against the exact referee.
Agreement compare_on_all_faces(const TriMesh& m, const std::vector<Segment3>& segs) {
  const std::vector<TrianglePlanes> planes = planes_of(m);
  Agreement a;
  for (const Segment3& s : segs)
    for (int f = 0; f < static_cast<int>(m.faces.size()); ++f) {
      const Tri t = tri(m, f);
      const bool mine = segment_triangle_contact(s.a, s.b, planes[f]) >= 0, exact = exact_contact(s, t);
      ++a.pairs;
      a.exact_hits += exact;
      if (mine == exact) continue;
      ++a.disagreements;
      const double eps = eps_for(s, t);
      bool band = false;
      if (mine) {
        const double d = segment_triangle_distance(s, t);
        a.widest = std::max(a.widest, d);
        band = d <= eps;
      } else {
        band = exact_flips_nearby(s, eps, [&](const Segment3& q) { return exact_contact(q, t); });
      }
      a.in_band += band;
      EXPECT_TRUE(band) << "ours " << mine << " exact " << exact << " segment " << s.a.transpose() << " -> "
                        << s.b.transpose() << " face " << f << ": " << t.a.transpose() << " | " << t.b.transpose()
                        << " | " << t.c.transpose();
    }
  return a;
}

}  // namespace

TEST(SweptPointScalp, SingleTriangleCases) {
  TriMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.faces = {{0, 1, 2}};  // outward +Z
  const SweptPointScalpCollider c(m, ShellParams{0.002, 0.0});
  SweptHit h = c.query({0.2, 0.2, 1}, {0.2, 0.2, -1});
  EXPECT_TRUE(h.hit);
  EXPECT_EQ(h.face, 0);
  EXPECT_DOUBLE_EQ(h.t, 0.5);
  EXPECT_EQ(h.point, Eigen::Vector3d(0.2, 0.2, 0));
  EXPECT_EQ(h.normal, Eigen::Vector3d(0, 0, 1));
  EXPECT_TRUE(c.query({0.2, 0.2, 1}, {0.2, 0.2, 0}).hit) << "touching at the end";
  EXPECT_EQ(c.query({0.5, 0.5, 1}, {0.5, 0.5, -1}).t, 0.5) << "through the hypotenuse";
  EXPECT_TRUE(c.query({0, 0, 1}, {0, 0, -1}).hit) << "through a vertex";
  EXPECT_EQ(c.query({-1, 0.5, 0}, {1, 0.2, 0}).t, 0.5) << "in the plane, entering at x = 0";
  EXPECT_TRUE(c.query({0.3, 0.3, 0}, {0.3, 0.3, 0}).hit) << "a point on the triangle";
  EXPECT_FALSE(c.query({0.6, 0.6, 0}, {0.6, 0.6, 0}).hit) << "a point in the plane, outside";
  EXPECT_FALSE(c.query({-1, 2.5, 0}, {2.5, -1, 0}).hit) << "in the plane, passing beyond the hypotenuse";
  h = c.query({0.2, 0.2, -0.0005}, {0.2, 0.2, -0.001});
  EXPECT_TRUE(h.hit) << "no crossing, but the end is in the shell";
  EXPECT_EQ(h.t, 1);
  EXPECT_EQ(h.point, Eigen::Vector3d(0.2, 0.2, 0));
  EXPECT_FALSE(c.query({0.2, 0.2, -0.001}, {0.2, 0.2, -0.003}).hit) << "leaving the shell backwards";
  EXPECT_FALSE(c.query({0.8, 0.8, 1}, {0.8, 0.8, -1}).hit) << "beside the triangle";
}

// Found when the face grid stopped filtering faces by their boxes: a segment
// 1.4e-17 m off a face's plane (its end exactly on it, as computed) and
// 0.26 mm beside the triangle. Its edge sides are products of rounding noise;
// they came out of one sign and the predicate said "touching at t = 1".
// Exact CGAL: no contact.
TEST(SweptPointScalp, SegmentAlmostInTheFacePlaneBesideTheTriangleDoesNotTouchIt) {
  const Eigen::Vector3d a(-0x1.ba2e34a15aea4p-5, -0x1.62771ca2cecefp-8, -0x1.282af000d662cp-4);
  const Eigen::Vector3d b(-0x1.b99a29922283ep-5, -0x1.26b5b97f2380ap-7, -0x1.27595fb66fc9p-4);
  const Eigen::Vector3d c(-0x1.c873b3b56b371p-5, -0x1.d3ed410b559cap-8, -0x1.1ea7eeb73f616p-4);
  const Segment3 s{{-0x1.b41e0f09c2f3fp-5, -0x1.ba4b3e216726ap-9, -0x1.2ca2f0bd4cabdp-4},
                   {-0x1.b9f3a07a0783cp-5, -0x1.51fd3828c538ap-8, -0x1.2864d6ac63cfdp-4}};
  ASSERT_FALSE(exact::segment_intersects_triangle(s, a, b, c));
  EXPECT_GT(segment_triangle_distance(s, {a, b, c}), 2e-4);
  EXPECT_LT(segment_triangle_contact(s.a, s.b, triangle_planes(a, b, c)), 0);
}

TEST(SweptPointScalp, PredicateAgreesWithExactCgalOnEveryFace) {
  const TriMesh& scalp = test::remeshed_synthetic_scalp();
  unsigned seed = 20;
  for (const std::string kind :
       {"near_scalp", "in_face_plane", "through_vertex", "through_edge", "ending_on_face", "zero_length"}) {
    const Agreement a = compare_on_all_faces(scalp, segments(scalp, kind, 400, seed++));
    std::printf(
        "segment-triangle, %s: %lld segment-face pairs, %lld exact contacts, %lld disagreements, %lld in the "
        "band (eps 1e-10 relative); largest distance where we said contact %.1e m\n",
        kind.c_str(), a.pairs, a.exact_hits, a.disagreements, a.in_band, a.widest);
    EXPECT_EQ(a.disagreements, a.in_band);
    EXPECT_GT(a.exact_hits, 0);
  }
}

TEST(SweptPointScalp, PredicateIsExactOnRepresentableCoplanarAndVertexCases) {
  // Dyadic coordinates (1/8 steps) make every difference and product exact:
  // segments lying exactly in the plane, through vertices and along edges.
  const TriMesh patch = flat_patch(1, 8);
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> grid(-2, 10), lift(-2, 2);
  std::vector<Segment3> segs;
  for (int i = 0; i < 600; ++i) {
    const Eigen::Vector3d a(grid(rng) / 8.0, grid(rng) / 8.0, 0), b(grid(rng) / 8.0, grid(rng) / 8.0, 0);
    const Eigen::Vector3d up(0, 0, lift(rng) / 8.0);
    segs.push_back(i % 3 == 0 ? Segment3{a, b} : i % 3 == 1 ? Segment3{a + up, a - up} : Segment3{a, a});
  }
  const Agreement a = compare_on_all_faces(patch, segs);
  std::printf("segment-triangle on a dyadic flat patch: %lld pairs, %lld exact contacts, %lld disagreements\n", a.pairs,
              a.exact_hits, a.disagreements);
  EXPECT_EQ(a.disagreements, 0);
  EXPECT_GT(a.exact_hits, 1000);
}

class SweptBroadPhases : public ::testing::TestWithParam<SweptBroadPhase> {};
INSTANTIATE_TEST_SUITE_P(Both, SweptBroadPhases, ::testing::Values(SweptBroadPhase::face_grid, SweptBroadPhase::box_tree),
                         [](const auto& p) {
                           return std::string(p.param == SweptBroadPhase::face_grid ? "face_grid" : "box_tree");
                         });

TEST_P(SweptBroadPhases, ColliderFindsTheEarliestContactAndNeverLessThanTheDiscreteTest) {
  const TriMesh& scalp = test::remeshed_synthetic_scalp();
  const ShellParams shell;
  const SweptPointScalpCollider swept(scalp, shell, GetParam());
  const PointScalpCollider discrete(scalp, shell, PointScalpMethod::bvh);
  const std::vector<TrianglePlanes> planes = planes_of(scalp);
  long long queries = 0, hits = 0, shell_only = 0, disagreements = 0, in_band = 0;
  unsigned seed = 40;
  for (const std::string kind : {"near_scalp", "through_edge", "ending_on_face", "zero_length"})
    for (const Segment3& s : segments(scalp, kind, 300, seed++)) {
      const SweptHit h = swept.query(s.a, s.b);
      ++queries;
      hits += h.hit;
      // Brute force over every face with the same predicate: earliest t, ties to the lower face.
      double t_first = 2;
      int f_first = -1;
      for (int f = 0; f < static_cast<int>(scalp.faces.size()); ++f) {
        const double c = segment_triangle_contact(s.a, s.b, planes[f]);
        if (c >= 0 && c < t_first) t_first = c, f_first = f;
      }
      if (f_first >= 0) {
        ASSERT_TRUE(h.hit);
        ASSERT_EQ(h.face, f_first);
        ASSERT_EQ(h.t, t_first);
      } else {
        const PointHit p = discrete.query(s.b);
        ASSERT_EQ(h.hit, p.hit) << "no crossing: the discrete test at p1 decides";
        shell_only += p.hit;
        if (p.hit) {
          ASSERT_EQ(h.face, p.face);
        }
      }
      if (discrete.query(s.b).hit) {
        ASSERT_TRUE(h.hit) << "never less than the discrete test at p1";
      }
      // The whole answer against exact CGAL: any face crossed or touched, or p1 in a shell.
      const auto exact_answer = [&](const Segment3& q) {
        for (int f = 0; f < static_cast<int>(scalp.faces.size()); ++f) {
          const Tri t = tri(scalp, f);
          if (exact_contact(q, t) ||
              (near_box(q.b, t, shell) && exact::point_in_triangle_shell(q.b, t.a, t.b, t.c, shell)))
            return true;
        }
        return false;
      };
      if (h.hit == exact_answer(s)) continue;
      ++disagreements;
      const double eps = 1e-10 * std::max(s.a.cwiseAbs().maxCoeff(), s.b.cwiseAbs().maxCoeff());
      bool band = false;
      if (h.hit) {
        for (int f = 0; f < static_cast<int>(scalp.faces.size()) && !band; ++f) {
          const Tri t = tri(scalp, f);
          band = (boxes_overlap(s, t, eps) && segment_triangle_distance(s, t) <= eps) || near_shell(s.b, t, shell, eps);
        }
      } else {
        band = exact_flips_nearby(s, eps, exact_answer);
      }
      in_band += band;
      EXPECT_TRUE(band) << "ours " << h.hit << " face " << h.face << " t " << h.t << ", segment " << s.a.transpose()
                        << " -> " << s.b.transpose();
    }
  std::printf(
      "swept collider: %lld queries, %lld hits (%lld by the shell at p1 alone); against exact CGAL %lld "
      "disagreements, %lld in the band\n",
      queries, hits, shell_only, disagreements, in_band);
  EXPECT_GT(shell_only, 0);
}

// The two broad phases offer different faces in a different order; the
// answer (hit, face, t, point) must not depend on it. Hair resting on the
// scalp is the case the grid is for: short segments 0-1 mm above a face,
// nearly parallel to it, as a parent-to-child segment of a draped strand;
// also every kind above, and all of it 10 km from the origin.
TEST(SweptPointScalp, FaceGridAndBoxTreeGiveTheSameAnswer) {
  const TriMesh& base = test::remeshed_synthetic_scalp();
  const ShellParams shell;
  long long queries = 0, hits = 0;
  for (const double shift : {0.0, 1e4}) {
    TriMesh scalp = base;
    for (auto& v : scalp.vertices) v.array() += shift;
    const SweptPointScalpCollider grid(scalp, shell, SweptBroadPhase::face_grid);
    const SweptPointScalpCollider tree(scalp, shell, SweptBroadPhase::box_tree);
    std::vector<Segment3> all;
    unsigned seed = 90;
    for (const std::string kind :
         {"near_scalp", "in_face_plane", "through_vertex", "through_edge", "ending_on_face", "zero_length"}) {
      const std::vector<Segment3> more = segments(scalp, kind, 500, seed++);
      all.insert(all.end(), more.begin(), more.end());
    }
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> face(0, static_cast<int>(scalp.faces.size()) - 1);
    std::uniform_real_distribution<double> u(0, 1), height(0, 0.001), tilt(-0.2, 0.2);
    for (int i = 0; i < 3000; ++i) {  // resting: 3 mm segments 0-1 mm above a face
      const Tri t = tri(scalp, face(rng));
      const Eigen::Vector3d on = point_on(t, rng), n = normal_of(t), along = (t.b - t.a).normalized();
      const Eigen::Vector3d a = on + height(rng) * n;
      const double angle = 6.2832 * u(rng);
      const Eigen::Vector3d dir = (std::cos(angle) * along + std::sin(angle) * n.cross(along) + tilt(rng) * n).normalized();
      all.push_back({a, a + 0.003 * dir});
    }
    for (const Segment3& s : all) {
      const SweptHit g = grid.query(s.a, s.b), b = tree.query(s.a, s.b);
      ++queries;
      hits += g.hit;
      ASSERT_EQ(g.hit, b.hit) << s.a.transpose() << " -> " << s.b.transpose() << " grid face " << g.face << " tree face " << b.face;
      ASSERT_EQ(g.face, b.face);
      ASSERT_EQ(g.t, b.t);
      ASSERT_EQ(g.point, b.point);
    }
  }
  std::printf("face grid and box tree: %lld queries, %lld hits, identical\n", queries, hits);
  EXPECT_GT(hits, queries / 10);
  EXPECT_LT(hits, queries);
}

// A long segment is taken in pieces about a grid cell long, and a face is
// dropped on its prism's radius before its corners are read: neither may
// change an answer. Segments 5 mm to 5 cm long, as a strand's segment from
// its parent on the scalp or a fast mass: lying 0-1 mm over the surface,
// crossing it at every angle, grazing it; the box tree (none of this) is
// the referee.
TEST(SweptPointScalp, LongSegmentsInPiecesGiveTheBoxTreesAnswer) {
  const TriMesh& scalp = test::remeshed_synthetic_scalp();
  const ShellParams shell;
  const SweptPointScalpCollider grid(scalp, shell, SweptBroadPhase::face_grid);
  const SweptPointScalpCollider tree(scalp, shell, SweptBroadPhase::box_tree);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> face(0, static_cast<int>(scalp.faces.size()) - 1);
  std::uniform_real_distribution<double> u(0, 1), length(0.005, 0.05), height(0, 0.001), steep(-1, 1);
  long long hits = 0, crossings = 0;
  const int queries = 20000;
  for (int i = 0; i < queries; ++i) {
    const Tri t = tri(scalp, face(rng));
    const Eigen::Vector3d on = point_on(t, rng), n = normal_of(t), along = (t.b - t.a).normalized();
    const Eigen::Vector3d a = on + height(rng) * n;
    const double angle = 6.2832 * u(rng);
    // A quarter lying along the surface (tilt under 0.05), the rest at any angle.
    const double tilt = i % 4 == 0 ? 0.05 * steep(rng) : steep(rng) * 3;
    const Eigen::Vector3d dir = (std::cos(angle) * along + std::sin(angle) * n.cross(along) + tilt * n).normalized();
    const double l = length(rng);
    const Eigen::Vector3d b = a + l * dir;
    for (const auto& [p, q] : {std::pair{a, b}, std::pair{b, a}}) {
      const SweptHit g = grid.query(p, q), r = tree.query(p, q);
      hits += g.hit, crossings += g.hit && g.t < 1;
      ASSERT_EQ(g.hit, r.hit) << p.transpose() << " -> " << q.transpose() << " grid face " << g.face << " tree face " << r.face;
      ASSERT_EQ(g.face, r.face);
      ASSERT_EQ(g.t, r.t);
      ASSERT_EQ(g.point, r.point);
    }
  }
  std::printf("long segments: %d queries, %lld hits (%lld crossings), face grid and box tree identical\n", 2 * queries,
              hits, crossings);
  EXPECT_GT(crossings, queries / 4);
  EXPECT_LT(hits, 2 * queries);
}

TEST(SweptPointScalp, ContinuousNeverTunnelsWhereTheDiscreteTestDoes) {
  // Masses 1 cm above random scalp points move along the inward normal for
  // one step of dt = 1/60 s. A path longer than 1 cm crosses the scalp; it
  // tunnels when the test reports nothing.
  const TriMesh& scalp = test::remeshed_synthetic_scalp();
  const ShellParams shell;
  const SweptPointScalpCollider swept(scalp, shell);
  const PointScalpCollider discrete(scalp, shell, PointScalpMethod::bvh);
  const double dt = 1.0 / 60;
  std::mt19937 rng(9);
  std::uniform_int_distribution<int> face(0, static_cast<int>(scalp.faces.size()) - 1);
  struct Start {
    Eigen::Vector3d surface, normal;
  };
  std::vector<Start> starts;
  for (int i = 0; i < 2000; ++i) {
    const Tri t = tri(scalp, face(rng));
    starts.push_back({point_on(t, rng), normal_of(t)});
  }
  for (double speed : {0.1, 0.7, 1.0, 5.0, 10.0, 20.0, 50.0}) {
    const bool crosses = speed * dt > 0.01;
    int discrete_tunnels = 0, swept_tunnels = 0, swept_hits = 0;
    for (const Start& s : starts) {
      const Eigen::Vector3d p0 = s.surface + 0.01 * s.normal, p1 = p0 - speed * dt * s.normal;
      const SweptHit h = swept.query(p0, p1);
      swept_hits += h.hit;
      if (!crosses) continue;
      discrete_tunnels += !discrete.query(p1).hit;
      swept_tunnels += !h.hit;
      if (h.hit) {
        EXPECT_LT((h.point - s.surface).norm(), 1e-9) << "first contact: where the path meets the scalp";
      }
    }
    if (crosses)
      std::printf("tunnelling at %4.1f m/s (%.1f mm per step): discrete %.1f%% (%d of %zu), continuous %.1f%% (%d)\n",
                  speed, speed * dt * 1e3, 100.0 * discrete_tunnels / starts.size(), discrete_tunnels, starts.size(),
                  100.0 * swept_tunnels / starts.size(), swept_tunnels);
    else
      std::printf("at %4.1f m/s (%.1f mm per step) the path stays %.1f mm in front: continuous hits %d of %zu\n", speed,
                  speed * dt * 1e3, (0.01 - speed * dt) * 1e3, swept_hits, starts.size());
    EXPECT_EQ(swept_tunnels, 0) << speed << " m/s";
    if (!crosses) {
      EXPECT_EQ(swept_hits, 0) << "nothing to hit in front of the scalp";
    }
  }
}

// A 10 cm sphere's cap of 28 560 faces 1.5-2 mm across (the scan scalp's
// size), centred at `at`.
TriMesh fine_cap(const Eigen::Vector3d& at) {
  TriMesh cap;
  const int rings = 60, segments = 240;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double th = 0.6 * M_PI * i / rings / 2, ph = 2 * M_PI * j / segments;
      cap.vertices.push_back(at + Eigen::Vector3d(0.1 * std::sin(th) * std::cos(ph), 0.1 * std::cos(th),
                                                  0.1 * std::sin(th) * std::sin(ph)));
    }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const int a = i * segments + j, b = i * segments + (j + 1) % segments, c = a + segments, d = b + segments;
      if (i > 0) cap.faces.emplace_back(a, d, b);
      cap.faces.emplace_back(a, c, d);
    }
  return cap;
}

// A face is listed only in the grid cells its shell's prism may meet, not in
// every cell of its box: no answer may change. Masses anywhere in and around
// the shells of a fine, curved scalp (a 10 cm sphere's cap of 1.5-2 mm faces,
// its cells about a face wide, as the scan's), from 0.5 mm in front to 0.5 mm
// past the 2 mm shell, still or moving 0.5 or 3 mm; the box tree (no grid)
// is the referee.
TEST(SweptPointScalp, CellsListOnlyTheFacesWhosePrismMayMeetThem) {
  const TriMesh cap = fine_cap(Eigen::Vector3d::Zero());
  const ShellParams shell;
  const SweptPointScalpCollider grid(cap, shell, SweptBroadPhase::face_grid);
  const SweptPointScalpCollider tree(cap, shell, SweptBroadPhase::box_tree);
  std::mt19937 rng(12);
  std::uniform_int_distribution<int> face(0, static_cast<int>(cap.faces.size()) - 1);
  std::uniform_real_distribution<double> depth(-0.0025, 0.0005), dir(-1, 1);
  long long hits = 0, shell_hits = 0;
  const int queries = 60000;
  for (int i = 0; i < queries; ++i) {
    const Tri t = tri(cap, face(rng));
    const Eigen::Vector3d on = point_on(t, rng);
    const Eigen::Vector3d p = on + depth(rng) * normal_of(t);
    const double length = i % 3 == 0 ? 0.0 : i % 3 == 1 ? 0.0005 : 0.003;
    const Eigen::Vector3d q = p + length * Eigen::Vector3d(dir(rng), dir(rng), dir(rng)).normalized();
    const SweptHit g = grid.query(q, p), r = tree.query(q, p);
    hits += g.hit, shell_hits += g.hit && g.t == 1;
    ASSERT_EQ(g.hit, r.hit) << q.transpose() << " -> " << p.transpose() << " grid face " << g.face << " tree face " << r.face;
    ASSERT_EQ(g.face, r.face);
    ASSERT_EQ(g.t, r.t);
    ASSERT_EQ(g.point, r.point);
  }
  std::printf("fine cap of %zu faces: %d queries, %lld hits (%lld in a shell at the end), face grid and box tree identical\n",
              cap.faces.size(), queries, hits, shell_hits);
  EXPECT_GT(shell_hits, queries / 4);
  EXPECT_LT(hits, queries);
}

// The cell entries are tested first in float32, four at a time, and a face
// is dropped there only by margins that cover the float's rounding: no
// answer may change. Masses within a few float ulps (7e-9 m at the cap's
// 10 cm, from the grid's corner) of every boundary those tests decide on:
// the shell's front (the surface) and back, the vertices (the prism's
// reach), crossings through them and along the surface; on a cap where a
// head sits (1.6 m up), so that the double tests' own rounding is a
// head's. The box tree (no grid, no filter) is the referee.
TEST(SweptPointScalp, CellPlanesInFloatDropNoFaceTheExactTestsKeep) {
  const TriMesh cap = fine_cap(Eigen::Vector3d(0.03, 1.6, 0.05));
  const ShellParams shell;
  const SweptPointScalpCollider grid(cap, shell, SweptBroadPhase::face_grid);
  const SweptPointScalpCollider tree(cap, shell, SweptBroadPhase::box_tree);
  std::mt19937 rng(13);
  std::uniform_int_distribution<int> face(0, static_cast<int>(cap.faces.size()) - 1), nm(-60, 60), corner(0, 2);
  std::uniform_real_distribution<double> dir(-1, 1), move(0, 0.001), tilt(-2e-5, 2e-5);
  // Each draw its own statement: the order of a call's arguments, or of +'s operands, is unspecified.
  const auto random_dir = [&] {
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k) v[k] = dir(rng);
    return v.normalized();
  };
  const auto nudge = [&] {  // up to 60 nm in any direction
    const double size = 1e-9 * nm(rng);
    return Eigen::Vector3d(size * random_dir());
  };
  long long hits = 0, shell_hits = 0;
  const int queries = 60000;
  for (int i = 0; i < queries; ++i) {
    const Tri t = tri(cap, face(rng));
    const Eigen::Vector3d n = normal_of(t), at_corner = i % 2 ? t.a : corner(rng) == 0 ? t.b : t.c;
    const Eigen::Vector3d on = i % 4 < 2 ? point_on(t, rng) : Eigen::Vector3d(at_corner + nudge());
    const double level = i % 3 == 0 ? -shell.thickness_m : 0.0;  // the shell's back or its front
    Eigen::Vector3d p1 = on + (level + 1e-9 * nm(rng)) * n;
    const double far = move(rng);
    Eigen::Vector3d p0 = p1;
    switch (i % 5) {
      case 0: break;                                       // still
      case 1: p0 = p1 + far * n, p0 += nudge(); break;     // down onto it
      case 2: p0 = p1 + far * random_dir(); break;         // from anywhere near
      case 3: p0 = p1 + nudge(); break;                    // a few ulps away
      case 4: {                                            // along the surface, or 20 um across it
        const Eigen::Vector3d along = random_dir().cross(n).normalized();
        const double across = i % 2 ? 1e-9 * nm(rng) : tilt(rng);
        p0 = p1 + far * along + across * n;
        break;
      }
    }
    if (i / 5 % 2) std::swap(p0, p1);  // and the other way
    const SweptHit g = grid.query(p0, p1), r = tree.query(p0, p1);
    hits += g.hit, shell_hits += g.hit && g.t == 1;
    ASSERT_EQ(g.hit, r.hit) << p0.transpose() << " -> " << p1.transpose() << " grid face " << g.face << " tree face " << r.face;
    ASSERT_EQ(g.face, r.face) << i;
    ASSERT_EQ(g.t, r.t);
    ASSERT_EQ(g.point, r.point);
  }
  std::printf("boundaries in float's rounding: %d queries, %lld hits (%lld in a shell at the end), face grid and box tree identical\n",
              queries, hits, shell_hits);
  EXPECT_GT(hits, queries / 4);
  EXPECT_LT(hits, queries);
}
