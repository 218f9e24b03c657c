#include "scalp_tools/collision_queries.h"

#include <random>

#include "geometry/triangle_quality.h"

namespace hairlod {
namespace {

// Area-weighted random point on the mesh with its face's unit normal.
struct SurfaceSampler {
  const TriMesh& mesh;
  std::discrete_distribution<int> face;
  explicit SurfaceSampler(const TriMesh& m) : mesh(m) {
    std::vector<double> areas;
    for (int f = 0; f < int(m.faces.size()); ++f) areas.push_back(face_area(m, f));
    face = std::discrete_distribution<int>(areas.begin(), areas.end());
  }
  std::pair<Eigen::Vector3d, Eigen::Vector3d> operator()(std::mt19937& rng) {
    const Eigen::Vector3i& t = mesh.faces[face(rng)];
    std::uniform_real_distribution<double> u(0, 1);
    double a = u(rng), b = u(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    const Eigen::Vector3d &p = mesh.vertices[t[0]], &q = mesh.vertices[t[1]], &r = mesh.vertices[t[2]];
    return {p + a * (q - p) + b * (r - p), (q - p).cross(r - p).normalized()};
  }
};

}  // namespace

std::vector<PointQuerySet> point_query_sets(const TriMesh& scalp, int per_set, uint32_t seed) {
  std::mt19937 rng(seed);
  SurfaceSampler sample(scalp);
  std::uniform_real_distribution<double> u(0, 1), offset(-0.002, 0.002);
  Bounds3 box = bounds(scalp.vertices);
  box.min.array() -= 0.01, box.max.array() += 0.01;
  PointQuerySet uniform{"uniform", {}}, near{"near_surface", {}}, edges{"on_edges_vertices", {}};
  std::uniform_int_distribution<int> face(0, int(scalp.faces.size()) - 1), corner(0, 2);
  for (int i = 0; i < per_set; ++i) {
    uniform.points.push_back(box.min + (box.max - box.min).cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng))));
    const auto [p, n] = sample(rng);
    near.points.push_back(p + offset(rng) * n);
    const Eigen::Vector3i& t = scalp.faces[face(rng)];
    const int k = corner(rng);
    const Eigen::Vector3d &a = scalp.vertices[t[k]], &b = scalp.vertices[t[(k + 1) % 3]];
    edges.points.push_back(i % 4 == 0 ? a : a + u(rng) * (b - a));  // a quarter on vertices
  }
  return {uniform, near, edges};
}

std::vector<SegmentBoxQuerySet> segment_box_query_sets(int per_set, uint32_t seed, double offset_m) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1), side(0.01, 0.03);
  std::uniform_int_distribution<int> axis(0, 2), bit(0, 1);
  const char* kinds[] = {"uniform", "grazing", "parallel", "on_edges", "zero_length", "zero_extent"};
  std::vector<SegmentBoxQuerySet> out;
  for (const char* kind : kinds) {
    SegmentBoxQuerySet set{kind, {}};
    const std::string k = kind;
    for (int i = 0; i < per_set; ++i) {
      const Eigen::Vector3d size(side(rng), side(rng), side(rng));
      Box3 box{Eigen::Vector3d::Zero(), size};
      // Endpoints in the box grown by half its size on every side.
      auto around = [&]() -> Eigen::Vector3d { return Eigen::Vector3d(-0.5 + 2 * u(rng), -0.5 + 2 * u(rng), -0.5 + 2 * u(rng)).cwiseProduct(size); };
      Segment3 s{around(), around()};
      if (k == "grazing") {
        const int a = axis(rng);
        s.a[a] = s.b[a] = bit(rng) * size[a];
      } else if (k == "parallel") {  // along one axis, on a slab boundary in another
        const int a = axis(rng), b = (a + 1 + bit(rng)) % 3;
        s.b = s.a, s.b[a] = -0.5 * size[a] + 2 * u(rng) * size[a];
        s.a[b] = s.b[b] = bit(rng) * size[b];
      } else if (k == "on_edges") {
        for (Eigen::Vector3d* p : {&s.a, &s.b}) {
          const int a = axis(rng);
          for (int j = 0; j < 3; ++j) (*p)[j] = j == a ? u(rng) * size[j] : bit(rng) * size[j];
        }
      } else if (k == "zero_length") {
        s.b = s.a;
      } else if (k == "zero_extent") {
        const int a = axis(rng);
        box.max[a] = box.min[a] = 0.5 * size[a];
      }
      set.queries.push_back({s, box});
    }
    out.push_back(set);
  }
  const size_t base = out.size();
  for (size_t i = 0; i < base; ++i) {
    SegmentBoxQuerySet far{out[i].name + "_10km", out[i].queries};
    const Eigen::Vector3d d = Eigen::Vector3d::Constant(offset_m);
    for (auto& q : far.queries) q.segment.a += d, q.segment.b += d, q.box.min += d, q.box.max += d;
    out.push_back(far);
  }
  return out;
}

std::vector<FiredMass> fired_masses(const TriMesh& scalp, int count, double speed_mps, double dt_s, uint32_t seed) {
  std::mt19937 rng(seed);
  SurfaceSampler sample(scalp);
  std::uniform_real_distribution<double> u(0, 1);
  const double step = speed_mps * dt_s;
  std::vector<FiredMass> out;
  for (int i = 0; i < count; ++i) {
    const auto [p, n] = sample(rng);
    const Eigen::Vector3d p0 = p + u(rng) * step * n;
    out.push_back({p0, p0 - step * n});
  }
  return out;
}

}  // namespace hairlod
