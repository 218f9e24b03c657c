#pragma once
// The hair drawn at its level of detail, from the moved base skeletons,
// every frame (the paper: one skeleton per hair segment, three looks):
//   strands   the skeleton's masses joined by line segments
//   clusters  three identical copies of the skeleton placed left, right and
//             behind around it (120 degrees apart, `cluster_radius_m` from
//             it, narrowing to half at the tip), their nodes joined into a
//             textured generalized cylinder (cluster_surface)
//   strips    two control points per node across the hair, `strip_width_m`
//             apart, subdivided by Catmull-Clark (strip_surface)
// A scene simulated as clusters (three skeletons per root) gives its three
// skeletons to the cluster as they are, and its first one to the strand and
// the strip. Each segment has its own level; all segments of one level go
// into one primitive ("strands", "clusters", "strips").
#include <vector>

#include "gl/gl_buffers.h"
#include "sim/lod/hair_surface.h"
#include "sim/lod/lod_select.h"

namespace hairlod {

struct LodStyle {
  float cluster_radius_m = 0.004f;
  float strip_width_m = 0.012f;
  int strip_levels = 2;
  int ring = 12;
};

// A style for `segments` segments spread over a scalp of `scalp_area_m2`:
// with s = sqrt(area / segments) the roots' spacing, clusters of radius
// 0.6 s and strips 1.5 s wide, so neighbours overlap a little.
LodStyle lod_style_for(double scalp_area_m2, int segments);

struct LodCounts {
  int strands = 0, clusters = 0, strips = 0;  // segments drawn at each level
  size_t vertices = 0, triangles = 0, lines = 0;
};

// The three levels' primitives, rebuilt in place frame after frame (an
// unused level is left with no vertices).
struct LodPrimitives {
  GlPrimitive strands, clusters, strips;
  std::vector<const GlPrimitive*> drawn() const;  // those with vertices
};

class LodGeometry {
 public:
  // masses per skeleton and skeletons per segment (1, or 3 for a scene simulated as clusters).
  LodGeometry(int masses, int skeletons_per_segment, const LodStyle& style);

  // x: every skeleton mass in the world frame, skeleton after skeleton;
  // level: one per segment; centre: the head's centre (strips lie across
  // "outward" from it). Empty levels give no primitive.
  std::vector<GlPrimitive> build(const std::vector<Eigen::Vector3f>& x, const std::vector<HairLevel>& level,
                                 const Eigen::Vector3f& centre, LodCounts* counts = nullptr) const;
  // The same into `out`, reusing its buffers and this object's scratch: once
  // they are big enough a frame allocates nothing large (not thread-safe).
  void build_into(const std::vector<Eigen::Vector3f>& x, const std::vector<HairLevel>& level,
                  const Eigen::Vector3f& centre, LodPrimitives& out, LodCounts* counts = nullptr) const;

  const LodStyle& style() const { return style_; }
  int segments(size_t masses_total) const { return int(masses_total / size_t(masses_ * per_segment_)); }

 private:
  int masses_, per_segment_;
  LodStyle style_;
  StripSubdivision strip_;
  struct Scratch {
    std::vector<Eigen::Vector3f> strand_points, a, b, c;
    HairSurface clusters, strips;
  };
  mutable Scratch scratch_;
};

// The three copies of one skeleton a cluster is made of, around it.
void cluster_skeletons(const Eigen::Vector3f* x, int masses, const Eigen::Vector3f& centre, float radius_m,
                       std::vector<Eigen::Vector3f>& a, std::vector<Eigen::Vector3f>& b,
                       std::vector<Eigen::Vector3f>& c);

}  // namespace hairlod
