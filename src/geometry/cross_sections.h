#pragma once
// Horizontal cross-sections of a mesh in head axes (+Y up), from its top
// down: the X and Z extents of where each plane y = top - depth cuts it.
#include <vector>

#include "geometry/tri_mesh.h"

namespace hairlod {

struct Section {
  double xmin = 1e300, xmax = -1e300, zmin = 1e300, zmax = -1e300;
  bool hit() const { return xmax >= xmin; }
  double width() const { return hit() ? xmax - xmin : 0.0; }  // left-right (X)
};

struct SectionProfile {
  double top = 0;             // max Y of the mesh
  double step = 0;            // depth between sections
  std::vector<Section> at;    // at[i]: depth i * step, i = 0..slices
};

SectionProfile section_profile(const TriMesh& mesh, int slices);
Section section_at(const TriMesh& mesh, double depth);

// First i >= 1 where the section is no wider than twice its depth (see
// head_landmarks.h), or -1 when none is.
int cap_fixed_point(const SectionProfile& profile);

}  // namespace hairlod
