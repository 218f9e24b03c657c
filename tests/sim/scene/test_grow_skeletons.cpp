// Growing skeletons from a package's roots (sim/scene/grow_skeletons.h):
// the seed chooses which roots, all 64 bits of it.
#include "sim/scene/grow_skeletons.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

using namespace hairlod;

namespace {

// 200 roots on the top of a 10 cm sphere.
PackageRoots cap_roots() {
  PackageRoots r;
  for (int i = 0; i < 200; ++i) {
    const double a = 0.7 * i, z = 0.6 + 0.4 * i / 200.0;
    const Eigen::Vector3d d(std::sqrt(1 - z * z) * std::cos(a), z, std::sqrt(1 - z * z) * std::sin(a));
    r.position.push_back(0.1 * d), r.normal.push_back(d), r.face.push_back(i);
  }
  return r;
}

std::vector<Eigen::Vector3d> chosen_roots(uint64_t seed) {
  GrowParams g;
  g.strands = 20, g.masses = 4, g.seed = seed;
  return grow_skeletons(cap_roots(), g).root_head;
}

}  // namespace

TEST(GrowSkeletons, TheWholeSixtyFourBitSeedChoosesTheRoots) {
  EXPECT_EQ(chosen_roots(1), chosen_roots(1));
  // Seeds differing only in their high 32 bits chose the same roots when the
  // seed was cut to 32 bits.
  EXPECT_NE(chosen_roots(1), chosen_roots(1 + (uint64_t(1) << 32)));
  EXPECT_NE(chosen_roots(1 + (uint64_t(1) << 32)), chosen_roots(1 + (uint64_t(2) << 32)));
}

TEST(GrowSkeletons, SeedsBelowTwoToTheThirtyTwoKeepTheirStreams) {
  // What every committed result used: the shuffle of std::mt19937(seed).
  for (uint64_t seed : {1ull, 7ull, 4294967295ull}) {
    std::vector<int> order(200);
    std::iota(order.begin(), order.end(), 0);
    std::mt19937 rng(static_cast<uint32_t>(seed));
    std::shuffle(order.begin(), order.end(), rng);
    order.resize(20);
    std::sort(order.begin(), order.end());
    const PackageRoots roots = cap_roots();
    const std::vector<Eigen::Vector3d> got = chosen_roots(seed);
    ASSERT_EQ(got.size(), 20u);
    for (size_t k = 0; k < 20; ++k) EXPECT_EQ(got[k], roots.position[size_t(order[k])]) << seed;
  }
}

// Combed hair with regions: every strand takes its region's length (the
// centreline's, segment by segment) and wave by its root's azimuth; the back
// region runs through +-180 degrees. A wave lengthens the curve.
TEST(GrowSkeletons, CombedRegionsSetEachStrandsLengthAndWaveByAzimuth) {
  GrowParams g;
  g.strands = 200, g.masses = 20, g.style = HairStyle::combed, g.length_m = 0.15;
  g.regions = {{120, -120, 0.30, 0.0, 0.04}, {-30, 30, 0.10, 0.005, 0.03}};
  GrowLayout layout;
  layout.whorl = Eigen::Vector3d(0, 0.075, -0.066);
  const HairState s = grow_skeletons(cap_roots(), g, layout);
  ASSERT_EQ(s.link_rest_m.size(), s.x.size());
  int back = 0, front = 0, other = 0;
  for (int k = 0; k < s.strands(); ++k) {
    const Eigen::Vector3d r = s.root_head[size_t(k)];
    const double azimuth = std::atan2(r.x(), r.z()) * 180 / M_PI;
    double length = 0;
    for (int m = 1; m < g.masses; ++m) {
      const size_t i = size_t(k * g.masses + m);
      EXPECT_NEAR(s.rest(i), (s.x[i] - s.x[i - 1]).norm(), 1e-15);
      length += s.rest(i);
    }
    if (std::abs(azimuth) >= 120) {
      ++back;
      EXPECT_NEAR(length, 0.30, 1e-9) << azimuth;
    } else if (std::abs(azimuth) < 30) {
      ++front;
      EXPECT_GT(length, 0.10 * 1.01) << azimuth;  // the wave adds length
      EXPECT_LT(length, 0.15) << azimuth;
    } else {
      ++other;
      EXPECT_NEAR(length, 0.15, 1e-9) << azimuth;
    }
  }
  EXPECT_GT(back, 10);
  EXPECT_GT(front, 10);
  EXPECT_GT(other, 10);
}
