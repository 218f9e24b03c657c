#pragma once
// Seeded query sets for the collision study (compare-collision): points for
// the point-scalp methods, segment-box pairs, and masses fired through the
// scalp for the tunnelling test. Every set is reproducible from its seed.
#include <cstdint>
#include <string>
#include <vector>

#include "collision/segment_box.h"
#include "geometry/tri_mesh.h"

namespace hairlod {

struct PointQuerySet {
  std::string name;
  std::vector<Eigen::Vector3d> points;
};

// uniform (in the scalp's box grown by 1 cm), near_surface (within 2 mm of
// the scalp along its normal), on_edges_vertices (on the scalp's edges and
// vertices, as rounding leaves them). `offset` is added to every point (the
// caller offsets the scalp by the same amount).
std::vector<PointQuerySet> point_query_sets(const TriMesh& scalp, int per_set, uint32_t seed);

struct SegmentBoxQuery {
  Segment3 segment;
  Box3 box;
};
struct SegmentBoxQuerySet {
  std::string name;
  std::vector<SegmentBoxQuery> queries;
};

// Hair-scale segments (up to 3 cm) around boxes of 1-3 cm side: uniform,
// grazing (in a face's plane), parallel (to an axis, on the slab's edge),
// on_edges (endpoints on box edges and corners), zero_length, zero_extent
// (a box flat in one axis), each also offset by `offset_m` (`_10km`).
std::vector<SegmentBoxQuerySet> segment_box_query_sets(int per_set, uint32_t seed, double offset_m);

// One step of a mass fired straight through the scalp: p1 = p0 + v dt along
// the inward normal of a random scalp point, p0 uniformly up to one step
// above it, so every path crosses the scalp there.
struct FiredMass {
  Eigen::Vector3d p0, p1;
};
std::vector<FiredMass> fired_masses(const TriMesh& scalp, int count, double speed_mps, double dt_s, uint32_t seed);

}  // namespace hairlod
