#pragma once
// Area-weighted vertex normals: the sum of the incident faces' cross
// products, normalised; the zero vector where a vertex has no area around it
// (callers choose their fallback).
#include <vector>

#include "geometry/tri_mesh.h"

namespace hairlod {

std::vector<Eigen::Vector3d> vertex_normals(const TriMesh& mesh);

}  // namespace hairlod
