#include "scalp_tools/cgal/sample_surface.h"

#include <CGAL/Polygon_mesh_processing/distance.h>

#include <iterator>

#include "scalp_tools/cgal/surface_mesh.h"

namespace hairlod {

std::vector<Eigen::Vector3d> random_surface_samples(const TriMesh& mesh, long long count, unsigned seed) {
  const cgal::SurfaceMesh sm = cgal::to_surface_mesh(mesh);
  std::vector<cgal::Point> points;
  CGAL::Polygon_mesh_processing::sample_triangle_mesh(
      sm, std::back_inserter(points),
      CGAL::parameters::use_random_uniform_sampling(true)
          .number_of_points_on_faces(static_cast<std::size_t>(count))
          .do_sample_vertices(false)
          .do_sample_edges(false)
          .random_seed(seed));
  std::vector<Eigen::Vector3d> out;
  out.reserve(points.size());
  for (const auto& p : points) out.emplace_back(p.x(), p.y(), p.z());
  return out;
}

}  // namespace hairlod
