#pragma once
// The strand representation (the paper: "by combining two consequent masses
// of the skeleton via a line segment, the hair strand is automatically
// obtained") as a GL LINES primitive: one segment per pair of consecutive
// masses, each vertex with the strand's tangent as NORMAL (the renderer
// shades lines by it), in a single hair colour.
#include <vector>

#include "gl/gl_buffers.h"
#include "gl/read_package.h"
#include "sim/lod/hair_surface.h"

namespace hairlod {

// The package's head and scalp moved to `pose` (head -> world): "head" and
// "scalp" primitives as the renderer draws (and frames) them.
std::vector<GlPrimitive> posed_head_primitives(const Package& package, const Eigen::Isometry3d& pose);

GlPrimitive strand_lines_primitive(const std::vector<Eigen::Vector3f>& positions, int masses_per_strand);
// The same into p, reusing its buffers: frame after frame nothing is
// allocated once they are big enough, and the indices (which depend on the
// counts alone) are made only when the counts change.
void write_strand_lines(const std::vector<Eigen::Vector3f>& positions, int masses_per_strand, GlPrimitive& p);
// One strand's n points x as line vertices (6 floats each: the point, then
// its tangent towards the next point, the last point's from the one before,
// +Y where two points coincide or the strand has one) into v, as
// write_strand_lines writes them.
void write_strand_line_vertices(const Eigen::Vector3f* x, int n, float* v);
// The LINES indices of `strands` strands of n points each, strand after strand.
void strand_line_indices(size_t strands, int n, std::vector<uint32_t>& indices);

// A cluster's or a strip's surface as textured triangles: POSITION, NORMAL,
// TANGENT, TEXCOORD_0, with the generated hair texture (about 30 strands
// across, alpha between them) and its normal map for bump mapping.
GlPrimitive surface_primitive(const HairSurface& surface, const std::string& name);
void write_surface(const HairSurface& surface, const std::string& name, GlPrimitive& p);

}  // namespace hairlod
