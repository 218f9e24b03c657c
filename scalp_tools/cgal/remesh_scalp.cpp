#include "scalp_tools/cgal/remesh_scalp.h"

#include <CGAL/Polygon_mesh_processing/angle_and_area_smoothing.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>

#include <algorithm>
#include <cmath>
#include <future>

#include "core/error.h"
#include "geometry/collapse_short_border_edges.h"
#include "geometry/flip_to_improve_angles.h"
#include "geometry/triangle_quality.h"
#include "scalp_tools/cgal/surface_mesh.h"

namespace hairlod {
namespace PMP = CGAL::Polygon_mesh_processing;
// CGAL's bounded-error Hausdorff returns the distance within
// kHausdorffErrorBound_m. It is the costliest step of the preprocess (scan:
// 0.3 s remeshed -> input, 1.6 s input -> remeshed; remeshing itself 0.7 s);
// a bound of 1e-4 m saved only 25% (measured), so the bound stays tight.
using cgal::SurfaceMesh;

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
  // Border vertices stay where they are (relax_constraints false): border
  // edges are still split and collapsed, so the boundary keeps to the input's
  // polyline. Letting them slide moved them up to 2.3 mm off it (measured).
  PMP::isotropic_remeshing(faces(sm), out.target_edge_m, sm,
                           CGAL::parameters::number_of_iterations(params.iterations)
                               .number_of_relaxation_steps(params.relaxation_steps)
                               .relax_constraints(false));
  sm.collect_garbage();
  if (params.angle_smoothing_iterations > 0)
    PMP::angle_and_area_smoothing(faces(sm), sm,
                                  CGAL::parameters::number_of_iterations(params.angle_smoothing_iterations)
                                      .use_area_smoothing(false)
                                      .use_safety_constraints(true));
  out.mesh = cgal::to_tri_mesh(sm);
  out.border_collapses = collapse_short_border_edges(out.mesh, 0.5 * out.target_edge_m);
  out.flips = flip_to_improve_angles(out.mesh);
  // The two one-sided distances on two threads (this machine has two cores).
  const SurfaceMesh result = cgal::to_surface_mesh(out.mesh);
  auto to_input = std::async(std::launch::async, [&] {
    return PMP::bounded_error_Hausdorff_distance<CGAL::Sequential_tag>(result, input, kHausdorffErrorBound_m);
  });
  const double from_input =
      PMP::bounded_error_Hausdorff_distance<CGAL::Sequential_tag>(input, result, kHausdorffErrorBound_m);
  out.hausdorff_m = std::max(to_input.get(), from_input);
  return out;
}

}  // namespace hairlod
