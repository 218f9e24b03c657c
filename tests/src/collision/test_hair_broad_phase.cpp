// close_pairs: the paper's exhaustive test is the definition; its strand
// boxes and the uniform grid must return the identical list.
#include "collision/hair_broad_phase.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <random>

#include "core/error.h"

using namespace hairlod;
using Eigen::Vector3d;

namespace {

constexpr BroadPhase kMethods[] = {BroadPhase::exhaustive, BroadPhase::strand_boxes, BroadPhase::uniform_grid};

// Hair-like strands: roots at random points of a 10 cm sphere's cap (within
// 60 degrees of +Y), masses 1.25 mm apart, each step turning the strand
// towards gravity plus a random bend.
StrandSet hanging_hair(int strands, int masses, unsigned seed, const Vector3d& offset) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> cos_polar(0.5, 1), azimuth(0, 2 * M_PI);
  std::normal_distribution<double> bend(0, 0.15);
  StrandSet set;
  set.masses_per_strand = masses;
  set.positions.reserve(size_t(strands) * masses);
  for (int s = 0; s < strands; ++s) {
    const double c = cos_polar(rng), sn = std::sqrt(1 - c * c), phi = azimuth(rng);
    Vector3d dir(sn * std::cos(phi), c, sn * std::sin(phi));  // outward normal at the root
    Vector3d p = 0.1 * dir;
    for (int m = 0; m < masses; ++m) {
      set.positions.push_back(p + offset);
      dir = (dir + Vector3d(0, -0.1, 0) + Vector3d(bend(rng), bend(rng), bend(rng))).normalized();
      p += 0.00125 * dir;
    }
  }
  return set;
}

}  // namespace

TEST(HairBroadPhase, HandMadeCaseHasItsKnownPairs) {
  StrandSet set;
  set.masses_per_strand = 3;
  set.positions = {
      {0, 0, 0}, {0.01, 0, 0}, {0.0001, 0, 0},           // strand 0: masses 0 and 2 are 0.1 mm apart, never a pair
      {0, 0.002, 0}, {0.01, 0.0019, 0}, {0.05, 0.05, 0.05},  // 3 exactly 2 mm from 0; 4 1.9 mm from 1
      {0, -0.0021, 0}, {0.0105, 0.0019, 0.001}, {0.05, 0.05, 0.05},  // 6 2.1 mm from 0; 7 1.1 mm from 4; 8 on 5
  };
  const std::vector<ClosePair> expected = {{0, 3}, {1, 4}, {4, 7}, {5, 8}};
  for (BroadPhase m : kMethods) EXPECT_EQ(close_pairs(set, 0.002, m), expected) << broad_phase_name(m);
}

TEST(HairBroadPhase, MassesAtOnePointPairAcrossStrandsOnly) {
  StrandSet set;
  set.masses_per_strand = 5;
  set.positions.assign(50, Vector3d(0.3, -0.2, 0.1));
  for (BroadPhase m : kMethods)  // C(50, 2) pairs minus 10 strands' C(5, 2)
    EXPECT_EQ(close_pairs(set, 0.001, m).size(), 1225u - 10 * 10) << broad_phase_name(m);
}

TEST(HairBroadPhase, MethodsAgreeOnHangingHair) {
  for (const Vector3d& offset : {Vector3d(0, 0, 0), Vector3d(1e4, -1e4, 1e4)})
    for (double tol : {0.001, 0.002, 0.003}) {
      const StrandSet set = hanging_hair(100, 80, 11, offset);
      BroadPhaseStats st[3];
      const std::vector<ClosePair> truth = close_pairs(set, tol, BroadPhase::exhaustive, &st[0]);
      for (int k = 1; k < 3; ++k)
        EXPECT_EQ(close_pairs(set, tol, kMethods[k], &st[k]), truth) << broad_phase_name(kMethods[k]);
      for (int threads : {2, 3, 7}) {  // runs of cells swept in parallel: the same list, the same tests
        BroadPhaseStats par;
        EXPECT_EQ(close_pairs(set, tol, BroadPhase::uniform_grid, &par, threads), truth) << threads << " threads";
        EXPECT_EQ(par.distance_tests, st[2].distance_tests) << threads << " threads";
      }
      EXPECT_GT(truth.size(), 20u) << "the strands must actually meet";
      for (const ClosePair& p : truth) {
        ASSERT_NE(p.i / 80, p.j / 80);
        ASSERT_LE((set.positions[p.i] - set.positions[p.j]).norm(), tol * (1 + 1e-15));
      }
      std::printf("close pairs offset %-6g tol %.0f mm: %zu pairs; distance tests %s %lld, %s %lld (+%lld box tests), %s %lld\n",
                  offset.x(), tol * 1e3, truth.size(), broad_phase_name(kMethods[0]), st[0].distance_tests,
                  broad_phase_name(kMethods[1]), st[1].distance_tests, st[1].box_tests, broad_phase_name(kMethods[2]),
                  st[2].distance_tests);
    }
}

TEST(HairBroadPhase, OffsetBy10kmFindsTheSamePairs) {
  // Shifting by 10 km rounds each coordinate by at most 1e-12 m; no pair of
  // this seed lies that close to the tolerance, so the lists must match.
  for (double tol : {0.001, 0.002, 0.003})
    EXPECT_EQ(close_pairs(hanging_hair(100, 80, 11, {0, 0, 0}), tol, BroadPhase::uniform_grid),
              close_pairs(hanging_hair(100, 80, 11, {1e4, -1e4, 1e4}), tol, BroadPhase::uniform_grid));
}

TEST(HairBroadPhase, RandomCloudsOfSingleMassStrands) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.01, 0.01);
  StrandSet set;
  set.masses_per_strand = 1;
  for (int k = 0; k < 2000; ++k) set.positions.push_back(Vector3d(u(rng), u(rng), u(rng)));
  const auto truth = close_pairs(set, 0.0007, BroadPhase::exhaustive);
  EXPECT_GT(truth.size(), 100u);
  EXPECT_EQ(close_pairs(set, 0.0007, BroadPhase::strand_boxes), truth);
  EXPECT_EQ(close_pairs(set, 0.0007, BroadPhase::uniform_grid), truth);
  EXPECT_EQ(close_pairs(set, 0.0007, BroadPhase::uniform_grid, nullptr, 2), truth);
}

TEST(HairBroadPhase, TimePerCallFor100StrandsOf80Masses) {
  const StrandSet set = hanging_hair(100, 80, 11, {0, 0, 0});
  for (BroadPhase m : kMethods) {
    const int reps = m == BroadPhase::exhaustive ? 3 : m == BroadPhase::strand_boxes ? 10 : 300;
    size_t pairs = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (int r = 0; r < reps; ++r) pairs += close_pairs(set, 0.002, m).size();
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / reps;
    std::printf("close pairs 100 x 80 tol 2 mm %-18s: %.3f ms per call (%zu pairs)\n", broad_phase_name(m), ms,
                pairs / reps);
  }
}

TEST(HairBroadPhase, RejectsInvalidInput) {
  StrandSet set;
  set.masses_per_strand = 3;
  set.positions.assign(6, Vector3d::Zero());
  for (double tol : {0.0, -1.0, std::nan("")}) EXPECT_THROW(close_pairs(set, tol, BroadPhase::uniform_grid), Error);
  set.positions.push_back(Vector3d::Zero());  // 7 masses: not whole strands of 3
  EXPECT_THROW(close_pairs(set, 0.001, BroadPhase::exhaustive), Error);
  for (int m : {0, -2}) {
    set.masses_per_strand = m;
    EXPECT_THROW(close_pairs(set, 0.001, BroadPhase::strand_boxes), Error);
  }
}
