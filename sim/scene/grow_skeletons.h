#pragma once
// One base skeleton per chosen root (the paper: ~80 masses per hair
// segment). Strands are taken from the package's roots by a seeded
// shuffle. Each is draped from its root: it walks downhill around
// `drape_centre` (the tangent of steepest descent on the sphere through the
// current mass) to the centre's equator, then hangs straight down, every
// mass kept 2 mm outside the scalp (the scalp as a radius per direction
// from the centre, read off all the package's roots). It starts resting on
// the head rather than sticking out or through it; the simulator then lets
// it settle. That is the style "drape" (the paper's scenes).
//
// The style "combed" grows a hairstyle instead: from its root each strand
// lifts off the scalp and follows the comb field (comb_field.h: back from the
// face, away from a side parting, round a crown whorl) to the centre's
// equator, then hangs; each mass 2 mm outside the scalp at the root, rising
// to 10 mm at the tip (the hair from the front lies over the hair behind it).
// A wave of curl_amplitude_m and curl_period_m along the strand, across its
// way and along the head, starts over its first 3 cm. Length and wave can be
// set per region of the scalp (HairRegion). Its rest lengths are
// the grown curve's; the simulator holds the shape with the shape force from
// its rest shape (sim/physics/rest_shape.h) and does not settle it.
#include <cstdint>

#include "gl/read_package.h"
#include "sim/physics/hair_state.h"
#include "sim/physics/rest_shape.h"

namespace hairlod {

enum class HairStyle { drape, combed };

// Combed hair: a region of the scalp by the root's azimuth about the drape
// centre's vertical (0 the front, +90 the head's left (+X), +-180 the back),
// from_deg to to_deg (through the back when from_deg > to_deg), with its own
// length and wave.
struct HairRegion {
  double from_deg = -180, to_deg = 180;
  double length_m = 0.25, curl_amplitude_m = 0, curl_period_m = 0.04;
  bool operator==(const HairRegion&) const = default;
};

// The hair's own parameters (the scene's "hair" keys).
struct GrowParams {
  int strands = 100;              // roots chosen
  int masses = 80;                // per skeleton (the paper's 80)
  double length_m = 0.25;         // rest length of a skeleton
  double strand_mass_kg = 0.001;  // total mass of a skeleton
  uint64_t seed = 1;              // the roots' shuffle
  HairStyle style = HairStyle::drape;
  double parting_x_m = 0.025;     // combed: the side parting's x, head frame
  double curl_amplitude_m = 0;    // combed: the wave's amplitude (0: straight)
  double curl_period_m = 0.04;    // combed: its period along the strand
  RestShape rest_shape = RestShape::sag_free;  // combed hair and grooms: the shape force's rest
  // combed: the first region holding a root's azimuth sets its length and
  // wave; elsewhere length_m and curl_* above.
  std::vector<HairRegion> regions{};
  bool operator==(const GrowParams&) const = default;
};

// Where the skeletons go, from the package and the representation.
struct GrowLayout {
  // Clusters (the paper): three skeletons per root, placed left, right and
  // behind around the root (cluster_offset_m along the scalp), strand after
  // strand; 1 for plain strands.
  int skeletons_per_root = 1;
  double cluster_offset_m = 0.003;
  Eigen::Vector3d drape_centre = Eigen::Vector3d::Zero();  // see drape_centre()
  Eigen::Vector3d whorl = Eigen::Vector3d::Zero();  // combed: see crown_whorl()
};

// A centre for the drape: the middle of the scalp's box, lowered by 40 % of
// its height (near the cranium's centre for a scalp that reaches the ears).
Eigen::Vector3d drape_centre(const TriMesh& scalp);

// The crown whorl: the root farthest along kWhorlDirection from the centre.
Eigen::Vector3d crown_whorl(const PackageRoots& roots, const Eigen::Vector3d& centre);

// In the head frame (the identity pose); `strands` roots give strands *
// skeletons_per_root skeletons. Throws Error when the package has fewer
// roots than strands asked.
HairState grow_skeletons(const PackageRoots& roots, const GrowParams& params, const GrowLayout& layout = {});

}  // namespace hairlod
