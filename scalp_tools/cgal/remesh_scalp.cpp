#include "scalp_tools/cgal/remesh_scalp.h"

#include <CGAL/Polygon_mesh_processing/angle_and_area_smoothing.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include "core/error.h"
#include "geometry/collapse_short_border_edges.h"
#include "geometry/flip_to_improve_angles.h"
#include "geometry/mesh_topology.h"
#include "geometry/triangle_quality.h"
#include "scalp_tools/cgal/surface_mesh.h"

namespace hairlod {
namespace PMP = CGAL::Polygon_mesh_processing;
using cgal::SurfaceMesh;

namespace {

// The input's faces in `parts` spatially coherent groups: sorted by centroid
// along the axis of largest extent and cut into equal runs.
std::vector<TriMesh> spatial_parts(const TriMesh& mesh, int parts) {
  const int axis = [&] { Eigen::Vector3d e = bounds(mesh.vertices).extent(); int a; e.maxCoeff(&a); return a; }();
  std::vector<std::pair<double, int>> order;
  for (int f = 0; f < int(mesh.faces.size()); ++f) {
    const Eigen::Vector3i& t = mesh.faces[f];
    order.push_back({mesh.vertices[t[0]][axis] + mesh.vertices[t[1]][axis] + mesh.vertices[t[2]][axis], f});
  }
  std::sort(order.begin(), order.end());
  std::vector<TriMesh> out;
  for (int k = 0; k < parts; ++k) {
    std::vector<int> faces;
    for (size_t i = order.size() * k / parts; i < order.size() * (k + 1) / parts; ++i) faces.push_back(order[i].second);
    if (!faces.empty()) out.push_back(submesh(mesh, faces));
  }
  return out;
}

using VertexPointMap = decltype(get(CGAL::vertex_point, std::declval<const SurfaceMesh&>()));
using FaceTree = CGAL::AABB_tree<
    CGAL::AABB_traits<cgal::Kernel, CGAL::AABB_face_graph_triangle_primitive<SurfaceMesh, VertexPointMap>>>;

// CGAL's bounded-error one-sided Hausdorff distance from `from` to the mesh
// `to` (its tree built by the caller and shared between threads), with the
// culling seeded by `lower_m`, a distance known not to exceed the final
// symmetric answer: pieces of `from` whose upper bound is below it are
// dropped at once. CGAL's public call always starts from zero; seeding needs
// its internal function (present in 5.3-5.6); other versions fall back to
// the public call, which is slower but gives the same distance.
double one_sided_hausdorff(const SurfaceMesh& from, const SurfaceMesh& to, const FaceTree& to_tree, double lower_m) {
#if CGAL_VERSION_NR >= 1050301000 && CGAL_VERSION_NR < 1060001000
  FaceTree from_tree(faces(from).begin(), faces(from).end(), from, get(CGAL::vertex_point, from));
  from_tree.build();
  from_tree.do_not_accelerate_distance_queries();
  const CGAL::Bbox_3 bb = PMP::bbox(from) + PMP::bbox(to);
  const double infinity =  // CGAL's own choice: twice the diagonal, squared
      4 * (CGAL::square(bb.xmax() - bb.xmin()) + CGAL::square(bb.ymax() - bb.ymin()) + CGAL::square(bb.zmax() - bb.zmin()));
  const double sq_lower = std::max(lower_m * lower_m, kHausdorffErrorBound_m * kHausdorffErrorBound_m);
  auto no_output = CGAL::Emptyset_iterator();
  return std::sqrt(PMP::internal::bounded_error_squared_Hausdorff_distance_impl<cgal::Kernel>(
      from, to, get(CGAL::vertex_point, from), get(CGAL::vertex_point, to), from_tree, to_tree,
      kHausdorffErrorBound_m, sq_lower, /*no early stop*/ -1.0, infinity, no_output));
#else
  (void)to_tree;
  return std::max(lower_m, PMP::bounded_error_Hausdorff_distance<CGAL::Sequential_tag>(from, to, kHausdorffErrorBound_m));
#endif
}

// Maximum over `parts` of their one-sided distance to `to`, the parts taken
// from a queue by one thread per core.
double one_sided_hausdorff_parallel(const std::vector<TriMesh>& parts, const TriMesh& to, double lower_m) {
  const SurfaceMesh to_sm = cgal::to_surface_mesh(to);
  FaceTree to_tree(faces(to_sm).begin(), faces(to_sm).end(), to_sm, get(CGAL::vertex_point, to_sm));
  to_tree.build();
  to_tree.accelerate_distance_queries();  // built here, read-only in the threads
  std::vector<double> result(parts.size(), 0.0);
  std::atomic<size_t> next{0};
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < std::max(1u, std::thread::hardware_concurrency()); ++t)
    pool.emplace_back([&] {
      for (size_t k; (k = next++) < parts.size();)
        result[k] = one_sided_hausdorff(cgal::to_surface_mesh(parts[k]), to_sm, to_tree, lower_m);
    });
  for (auto& t : pool) t.join();
  double h = lower_m;
  for (double r : result) h = std::max(h, r);
  return h;
}

// Border vertices where the boundary turns by more than `min_turn_rad`,
// measured between the points half an edge `h` back and forth along it: in
// each run of such vertices, the one turning most. Collapsing those away
// cuts the corner (the sideburn turning up over an ear).
std::vector<char> border_corners(const TriMesh& m, double h, double min_turn_rad) {
  std::vector<char> corner(m.vertices.size(), 0);
  for (const auto& loop : boundary_loops(m)) {
    const int n = static_cast<int>(loop.size());
    if (n < 3) continue;
    auto at = [&](int i) -> const Eigen::Vector3d& { return m.vertices[loop[((i % n) + n) % n]]; };
    std::vector<double> turn(n, 0);
    for (int i = 0; i < n; ++i) {
      int b = i - 1, f = i + 1;
      while (b > i - n && (at(b) - at(i)).norm() < 0.5 * h) --b;
      while (f < i + n && (at(f) - at(i)).norm() < 0.5 * h) ++f;
      const Eigen::Vector3d u = (at(i) - at(b)).normalized(), w = (at(f) - at(i)).normalized();
      turn[i] = std::acos(std::clamp(u.dot(w), -1.0, 1.0));
    }
    for (int i = 0; i < n; ++i)
      if (turn[i] > min_turn_rad && turn[i] >= turn[(i + n - 1) % n] && turn[i] > turn[(i + 1) % n]) corner[loop[i]] = 1;
  }
  return corner;
}

}  // namespace

// A one-sided distance is a maximum over its source surface, so each
// direction is split into spatial parts computed concurrently; the maximum
// over the parts is the same distance within the same bound. The cheap
// direction (remeshed -> input: few, small input triangles to search) runs
// first and seeds the culling of the costly one. Scan, 120k-root preprocess,
// measured in one session: CGAL's two one-sided calls on two threads 1.7 s
// wall; four unseeded parts 1.3 s; this 1.0 s. Same distance to 1e-9 m.
double symmetric_hausdorff(const TriMesh& a, const TriMesh& b) {
  const int threads = std::max(1, int(std::thread::hardware_concurrency()));
  const double ab = one_sided_hausdorff_parallel(spatial_parts(a, threads), b, 0.0);
  return one_sided_hausdorff_parallel(spatial_parts(b, 4 * threads), a, ab);
}

double symmetric_hausdorff_cgal(const TriMesh& a, const TriMesh& b) {
  return PMP::bounded_error_symmetric_Hausdorff_distance<CGAL::Sequential_tag>(
      cgal::to_surface_mesh(a), cgal::to_surface_mesh(b), kHausdorffErrorBound_m);
}

RemeshResult remesh_scalp(const TriMesh& scalp, const RemeshParams& params) {
  RemeshResult out;
  out.target_edge_m = params.target_edge_m;
  if (params.target_faces) {
    if (*params.target_faces < 1) throw Error("--scalp-triangles must be at least 1");
    // Equilateral triangle of area A/N: edge = sqrt(4 A / (sqrt(3) N)).
    out.target_edge_m = std::sqrt(4 * surface_area(scalp) / (std::sqrt(3.0) * *params.target_faces));
  }
  if (!(out.target_edge_m > 0)) throw Error("remesh: target edge length must be positive");

  const SurfaceMesh input = cgal::to_surface_mesh(scalp);
  SurfaceMesh sm = input;
  const std::vector<char> corners =
      border_corners(scalp, out.target_edge_m, params.corner_turn_deg * 3.14159265358979323846 / 180);
  auto fixed = sm.add_property_map<SurfaceMesh::Vertex_index, bool>("v:corner", false).first;
  for (auto v : sm.vertices()) fixed[v] = corners[v.idx()];
  // Border vertices stay where they are (relax_constraints false): border
  // edges are still split and collapsed, so the boundary keeps to the input's
  // polyline. Letting them slide moved them up to 2.3 mm off it (measured).
  // Its corners are never collapsed away (border_corners): not collapsing
  // any border edge instead left slivers there (scan's smallest angle 24.6
  // against 26.6 deg, roots' min distance ratio 0.26 against 0.44).
  PMP::isotropic_remeshing(faces(sm), out.target_edge_m, sm,
                           CGAL::parameters::number_of_iterations(params.iterations)
                               .number_of_relaxation_steps(params.relaxation_steps)
                               .relax_constraints(false)
                               .vertex_is_constrained_map(fixed));
  sm.collect_garbage();
  if (params.angle_smoothing_iterations > 0)
    PMP::angle_and_area_smoothing(faces(sm), sm,
                                  CGAL::parameters::number_of_iterations(params.angle_smoothing_iterations)
                                      .use_area_smoothing(false)
                                      .use_safety_constraints(true));
  out.mesh = cgal::to_tri_mesh(sm);
  out.border_collapses = collapse_short_border_edges(out.mesh, 0.5 * out.target_edge_m);
  out.flips = flip_to_improve_angles(out.mesh);
  out.hausdorff_m = symmetric_hausdorff(out.mesh, scalp);
  return out;
}

}  // namespace hairlod
