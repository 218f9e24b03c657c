#pragma once
// Counts that tell whether a mesh is one closed surface: components, border
// and non-manifold edges, Euler characteristic V - E + F (2 for a closed
// genus-0 surface).
#include <algorithm>

#include "geometry/tri_mesh.h"

namespace hairlod {

struct MeshTopology {
  long long vertices = 0;           // vertices referenced by at least one face
  long long edges = 0;              // undirected edges
  long long faces = 0;
  int components = 0;               // connected through shared edges
  long long border_edges = 0;       // edges with one incident face
  long long nonmanifold_edges = 0;  // edges with three or more incident faces
  long long euler_characteristic() const { return vertices - edges + faces; }
};

MeshTopology mesh_topology(const TriMesh& mesh);

// Key of the undirected edge {a, b}: the same for (a, b) and (b, a).
inline unsigned long long undirected_edge_key(int a, int b) {
  return (static_cast<unsigned long long>(std::min(a, b)) << 32) | static_cast<unsigned>(std::max(a, b));
}

// Component id (0..n-1) of each face, faces joined through shared edges.
std::vector<int> face_components(const TriMesh& mesh);

// Faces of the component that holds the highest vertex (max Y): the crown's
// piece of a head in the head frame. Empty for an empty mesh.
std::vector<int> top_component_faces(const TriMesh& mesh);

// Closed loops of border edges, each a list of vertex indices in order.
// Throws Error when the border is not a set of simple loops (a non-manifold vertex).
std::vector<std::vector<int>> boundary_loops(const TriMesh& mesh);

// The mesh restricted to `faces` (indices into mesh.faces), vertices compacted;
// UVs and parts carried along.
TriMesh submesh(const TriMesh& mesh, const std::vector<int>& faces);

}  // namespace hairlod
