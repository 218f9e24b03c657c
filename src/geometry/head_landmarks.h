#pragma once
// Landmarks of a head mesh in the head frame, measured from horizontal
// cross-sections taken from the top down (cross_sections.h): the crown and
// the skull cap's breadth S. A sphere's section at depth d is 2 sqrt(d (D-d)),
// wider than 2d above its equator and narrower below; the first depth d*
// where the section is no wider than 2d is found on a head of any scale,
// above the ears, and S = 2 d*. The vertical axis passes through the centre
// of that section. Ears are found either side among the surface points
// (find_ears).
#include <optional>
#include <string>

#include "geometry/hairline_model.h"
#include "geometry/tri_mesh.h"

namespace hairlod {

struct CapSection {
  double depth = 0;          // d*, below the mesh's top
  Eigen::Vector3d centre;    // centre of the section's X and Z extents, at its height
  double top_width_ratio = 0;  // section width at 0.1 d* over 2 d*: 0.44 for a sphere, 1 for a box
};

// Nullopt when no section reaches the fixed point (a flat or degenerate mesh).
std::optional<CapSection> cap_section(const TriMesh& mesh, int slices = 400);

HeadLandmarks head_landmarks(const TriMesh& mesh, const CapSection& cap);

// Either side of the vertical axis (crown and S set in `head`), from surface
// points in the head frame:
// - found: points 0.45-1.1 S below the crown, 45-135 deg from the front,
//   stand out beyond 0.54 S (the cap's half-breadth is 0.5 S). Their |azimuth|
//   span and highest point are the ear's span; the tip is the outermost of
//   them 0.55-1.0 S down.
// - absent: nothing 0.55-1.0 S down stands out more than 0.01 S beyond the
//   side's widest point 0.3-0.55 S down (the side narrows below the cap, as
//   on a CT head or a scan whose ears were smoothed away).
// - unclear: anything between.
void find_ears(const std::vector<Eigen::Vector3d>& points, HeadLandmarks& head);

// Why this mesh cannot be a human head in metres, or empty when it can:
// its cap breadth outside 10-25 cm, or its top not rounded (a box, a plane).
std::string implausible_head(const std::optional<CapSection>& cap);

}  // namespace hairlod
