#pragma once
// The strand representation (the paper: "by combining two consequent masses
// of the skeleton via a line segment, the hair strand is automatically
// obtained") as a GL LINES primitive: one segment per pair of consecutive
// masses, each vertex with the strand's tangent as NORMAL (the renderer
// shades lines by it), in a single hair colour.
#include <vector>

#include "gl/gl_buffers.h"

namespace hairlod {

GlPrimitive strand_lines_primitive(const std::vector<Eigen::Vector3f>& positions, int masses_per_strand);

}  // namespace hairlod
