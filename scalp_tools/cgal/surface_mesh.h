#pragma once
// TriMesh <-> CGAL::Surface_mesh over the inexact-constructions kernel.
// Included only by the CGAL translation units in this folder.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include "geometry/tri_mesh.h"

namespace hairlod::cgal {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;

inline SurfaceMesh to_surface_mesh(const TriMesh& m) {
  SurfaceMesh sm;
  std::vector<SurfaceMesh::Vertex_index> v;
  v.reserve(m.vertices.size());
  for (const auto& p : m.vertices) v.push_back(sm.add_vertex(Point(p.x(), p.y(), p.z())));
  for (const auto& f : m.faces) sm.add_face(v[f[0]], v[f[1]], v[f[2]]);
  return sm;
}

inline TriMesh to_tri_mesh(const SurfaceMesh& sm) {
  TriMesh m;
  std::vector<int> index(sm.number_of_vertices() + sm.number_of_removed_vertices(), -1);
  for (auto v : sm.vertices()) {
    index[v.idx()] = static_cast<int>(m.vertices.size());
    const Point& p = sm.point(v);
    m.vertices.emplace_back(p.x(), p.y(), p.z());
  }
  for (auto f : sm.faces()) {
    Eigen::Vector3i t;
    int k = 0;
    for (auto v : sm.vertices_around_face(sm.halfedge(f))) t[k++] = index[v.idx()];
    m.faces.push_back(t);
  }
  return m;
}

}  // namespace hairlod::cgal
