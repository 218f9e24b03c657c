// Hair-hair contact in the simulator (sim/physics/hair_contact.h): which
// pairs are found, and what the projection response leaves, on two strands
// whose tips are known distances apart.
#include "sim/physics/hair_contact.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <utility>

#include "sim/physics/contact_passes.h"
#include "sim/physics/hair_support.h"

using namespace hairlod;

namespace {

// Two strands of three masses hanging from roots 10 cm apart; their tips
// are brought `gap_m` apart along X, at 5 cm below the roots' midpoint.
HairState two_strands(double gap_m) {
  HairState s;
  s.masses_per_strand = 3;
  s.rest_length_m = 0.05;
  s.mass_kg = 1e-5;
  const Eigen::Vector3d a(-0.05, 0, 0), b(0.05, 0, 0), meet(0, -0.05, 0), half(0.5 * gap_m, 0, 0);
  s.x = {a, 0.5 * (a + meet - half), meet - half, b, 0.5 * (b + meet + half), meet + half};
  s.v.assign(6, Eigen::Vector3d::Zero());
  s.root_head = {a, b};
  s.normal_head = {Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitY()};
  return s;
}

}  // namespace

TEST(HairContact, EveryBroadPhaseFindsTheOnePairOfDifferentStrandsWithinTheTolerance) {
  HairPhysics p;
  StepInputs in;
  in.physics = &p;
  in.response = ContactResponse::projection;
  for (BroadPhase b : {BroadPhase::exhaustive, BroadPhase::strand_boxes, BroadPhase::uniform_grid}) {
    HairState near = two_strands(0.001), far = two_strands(0.004);
    // Masses of one strand are never a pair, however close (its own segments are 5 cm here).
    EXPECT_EQ(resolve_hair_contacts(near, in, b, 0.002), 1) << broad_phase_name(b);
    EXPECT_EQ(resolve_hair_contacts(far, in, b, 0.002), 0) << broad_phase_name(b);
  }
}

TEST(HairContact, ProjectionPushesAPairApartToTheToleranceAndStopsItsClosingSpeed) {
  HairPhysics p;
  StepInputs in;
  in.physics = &p;
  in.response = ContactResponse::projection;
  HairState s = two_strands(0.001);
  s.v[2] = Eigen::Vector3d(1, 0.5, 0), s.v[5] = Eigen::Vector3d(-1, 0, 0);  // closing at 2 m/s along X
  const HairState before = s;
  ASSERT_EQ(resolve_hair_contacts(s, in, BroadPhase::uniform_grid, 0.002), 1);
  EXPECT_NEAR((s.x[5] - s.x[2]).norm(), 0.002, 1e-12);
  // Half each, along their join.
  EXPECT_LT((s.x[2] - (before.x[2] - Eigen::Vector3d(0.0005, 0, 0))).norm(), 1e-12);
  EXPECT_LT((s.x[5] - (before.x[5] + Eigen::Vector3d(0.0005, 0, 0))).norm(), 1e-12);
  // No closing speed along the join is left; the rest of the motion is kept.
  EXPECT_GE((s.v[5] - s.v[2]).x(), -1e-12);
  EXPECT_NEAR(s.v[2].y(), 0.5, 1e-12);
  // Nothing else moved.
  for (int i : {0, 1, 3, 4}) EXPECT_EQ(s.x[size_t(i)], before.x[size_t(i)]) << i;
}

// The paper's response acts once on a collided mass, however many pairs it
// is in: a mass close to two others gets v_before * c dt / m, not its square.
TEST(HairContact, ThePapersResponseActsOncePerMassNotOncePerPair) {
  HairPhysics p;
  p.scalp_friction_n_s_per_m = 0, p.scalp_absorption_n_s_per_m = 0, p.scalp_repulsion_n_s_per_m = 1e-5;
  StepInputs in;
  in.physics = &p;
  in.response = ContactResponse::paper;
  in.dt = 1.0 / 60;
  // Three strands whose tips meet within 2 mm of each other: every tip is in two pairs.
  HairState s;
  s.masses_per_strand = 2;
  s.rest_length_m = 0.05;
  s.mass_kg = 1e-5;
  const Eigen::Vector3d tip(0, -0.05, 0);
  for (int k = 0; k < 3; ++k) {
    const double a = 2.0943951 * k;
    const Eigen::Vector3d offset(0.0005 * std::cos(a), 0, 0.0005 * std::sin(a));
    const Eigen::Vector3d root = tip + offset + Eigen::Vector3d(0.03 * std::cos(a), 0.04, 0.03 * std::sin(a));
    s.x.push_back(root), s.x.push_back(tip + offset);
    s.root_head.push_back(root), s.normal_head.push_back(Eigen::Vector3d::UnitY());
  }
  s.v.assign(6, Eigen::Vector3d(0, -1, 0));
  ASSERT_EQ(resolve_hair_contacts(s, in, BroadPhase::exhaustive, 0.002), 3);
  const double factor = paper_response_coefficient(p) * in.dt / s.mass_kg;  // -1/60
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(s.v[size_t(2 * k + 1)].y(), -factor, 1e-12) << "tip " << k;  // pushed back up at 1/60 m/s
    EXPECT_EQ(s.v[size_t(2 * k)], Eigen::Vector3d(0, -1, 0)) << "root " << k;
  }
}

// A contact only pushes. A pair handed to the response that is already
// farther apart than the tolerance (an earlier push separated it, or a
// wider search found it) stays where it is; the response pulled it back to
// the tolerance before.
TEST(HairContact, AContactPushesAndNeverPullsAPairThatIsAlreadyApart) {
  HairState s = two_strands(0.003);  // tips 3 mm apart, tolerance 2 mm
  const HairState before = s;
  StepInputs in;
  push_apart(s, {{2, 5}}, 0.002, in, true);
  EXPECT_EQ(s.x, before.x);
  EXPECT_EQ(s.v, before.v);
}

// Two straight strands side by side along Y, 1.5 mm apart in X, the second's
// masses 1 mm lower: along their join a pushed pair also slides along the
// strands (the join leans 34 deg off X), and the length restoration after
// it carries that slide to the whole tail. Across the strands the pair
// parts in X alone, to the target, half each, its 1 mm offset kept.
TEST(HairContact, AnAcrossPushPartsSideBySideStrandsSidewaysOnly) {
  HairState s;
  s.masses_per_strand = 4, s.rest_length_m = 0.003, s.mass_kg = 1e-5;
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector3d root(0.0015 * k, -0.001 * k, 0);
    s.root_head.push_back(root), s.normal_head.push_back(Eigen::Vector3d::UnitY());
    for (int m = 0; m < 4; ++m) s.x.push_back(root - m * 0.003 * Eigen::Vector3d::UnitY());
  }
  s.v.assign(s.x.size(), Eigen::Vector3d::Zero());
  const HairState before = s;
  StepInputs in;
  HairState along = s;
  push_apart(along, {{2, 6}}, 0.002, in, false, nullptr, 0.0021);
  const double len = std::hypot(0.0015, 0.001);
  EXPECT_NEAR((along.x[2] - before.x[2]).y(), 0.5 * (0.0021 - len) * 0.001 / len, 1e-15) << "slid along the strands";
  push_apart(s, {{2, 6}}, 0.002, in, false, nullptr, 0.0021, PushAlong::across_strands);
  EXPECT_NEAR((s.x[6] - s.x[2]).norm(), 0.0021, 1e-15);
  for (const size_t i : {size_t(2), size_t(6)}) {
    EXPECT_EQ(s.x[i].y(), before.x[i].y()) << i;
    EXPECT_EQ(s.x[i].z(), before.x[i].z()) << i;
  }
  EXPECT_NEAR(s.x[2].x() - before.x[2].x(), -(s.x[6].x() - before.x[6].x()), 1e-18);  // half each
  // A pair on one line along both strands has no part across them: it parts along its join.
  HairState line = before;
  line.x[6] = line.x[2] - Eigen::Vector3d(0, 0.001, 0);
  push_apart(line, {{2, 6}}, 0.002, in, false, nullptr, 0.0021, PushAlong::across_strands);
  EXPECT_NEAR((line.x[6] - line.x[2]).norm(), 0.0021, 1e-15);
}

// Three tips in a row 0.5 and 0.75 mm apart: one pass of pushes leaves a
// pair under the tolerance; more passes over the same pairs (positions
// only) bring every pair to it. On the way two tips meet at one point
// exactly; they used to be skipped there for ever (no direction to part).
TEST(HairContact, PushesRepeatedOverTheSamePairsConverge) {
  HairState s = two_strands(0.0005);
  s.x.insert(s.x.end(), {Eigen::Vector3d(0, 0.05, 0.1), Eigen::Vector3d(0.0005, -0.0, 0.05),
                         Eigen::Vector3d(0.001, -0.05, 0)});
  s.v.resize(9, Eigen::Vector3d::Zero());
  s.root_head.push_back(s.x[6]), s.normal_head.push_back(Eigen::Vector3d::UnitY());
  StepInputs in;
  const std::vector<ClosePair> pairs = find_close_pairs(s, BroadPhase::exhaustive, 0.002, 1);
  ASSERT_EQ(pairs.size(), 3u);  // the three tips, pairwise
  const auto under = [&] {
    int n = 0;
    for (const ClosePair& p : pairs) n += (s.x[size_t(p.j)] - s.x[size_t(p.i)]).norm() < 0.002 * (1 - 1e-3);  // the report's slack
    return n;
  };
  push_apart(s, pairs, 0.002, in, false);
  EXPECT_GT(under(), 0) << "one pass should not be enough here, or the test shows nothing";
  for (int pass = 0; pass < 30; ++pass) push_apart(s, pairs, 0.002, in, false);
  EXPECT_EQ(under(), 0);
}

namespace {

// Mass pairs of different strands under the 2 mm tolerance the tests below use (less the
// referee's 0.1 %, as sim/physics/accuracy.h counts them), by the exhaustive search.
size_t pairs_left(HairState& t) { return find_close_pairs(t, BroadPhase::exhaustive, 0.002 * (1 - 1e-3), 1).size(); }

// Every segment at the tests' rest length, 3 mm.
void expect_at_rest_length(const HairState& t) {
  for (size_t i = 1; i < t.x.size(); ++i)
    if (!t.is_root(i)) {
      EXPECT_NEAR((t.x[i] - t.x[i - 1]).norm(), 0.003, 1e-12) << i;
    }
}

// A row of `count` strands of 30 masses, roots 2.5 mm apart, fanned through each other by `spread`
// (their tips' lean grows by it from strand to strand), still.
HairState fanned_strands(int count, double spread) {
  HairState s;
  s.masses_per_strand = 30, s.rest_length_m = 0.003, s.mass_kg = 1e-5;
  for (int k = 0; k < count; ++k) {
    const double a = spread * (k - 0.5 * (count - 1));
    const Eigen::Vector3d root(0.0025 * k, 0, 0.0004 * (k % 3)), dir = Eigen::Vector3d(-a, -1, 0.3 * a).normalized();
    s.root_head.push_back(root), s.normal_head.push_back(Eigen::Vector3d::UnitY());
    for (int m = 0; m < 30; ++m) s.x.push_back(root + m * 0.003 * dir);
  }
  s.v.assign(s.x.size(), Eigen::Vector3d::Zero());
  return s;
}

}  // namespace

// Two strands of 20 masses from roots 2.5 mm apart, the second leaning onto the first and crossing
// it at a shallow angle, no scalp: the rounds after a step push the step's pairs apart and restore
// the lengths from the roots. One round leaves pairs under the tolerance, 40 none, every segment at
// rest length, and the pairs under the tolerance before the rounds are reported.
TEST(HairContact, ContactPassesSeparateLayeredStrandsAndKeepTheirLengths) {
  HairState s;
  s.masses_per_strand = 20, s.rest_length_m = 0.003, s.mass_kg = 1e-5;
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector3d root(0.0025 * k, 0, 0), dir = Eigen::Vector3d(-0.05 * k, -1, 0).normalized();
    s.root_head.push_back(root), s.normal_head.push_back(Eigen::Vector3d::UnitY());
    for (int m = 0; m < 20; ++m) s.x.push_back(root + m * 0.003 * dir);
  }
  s.v.assign(s.x.size(), Eigen::Vector3d::Zero());
  HairPhysics p;
  StepInputs in;
  in.physics = &p;
  HairState one = s;
  const PassesStats first = contact_and_length_passes(one, in, BroadPhase::uniform_grid, 0.002, {.passes = 1});
  EXPECT_EQ(size_t(first.pairs_found), find_close_pairs(s, BroadPhase::exhaustive, 0.002, 1).size());
  EXPECT_GE(first.pairs_found, 16);  // masses 4 to 19 of each strand
  EXPECT_GT(pairs_left(one), 0u) << "one round should not be enough here, or the test shows nothing";
  const PassesStats all = contact_and_length_passes(s, in, BroadPhase::uniform_grid, 0.002, {.passes = 40});
  EXPECT_EQ(pairs_left(s), 0u);
  EXPECT_LT(all.rounds, 40);  // stopped when none was left
  expect_at_rest_length(s);
}

// The sweep from the roots before the rounds (contact_passes.h, sweep_first), on the layered
// strands above and on rows of 12 and 160 strands fanned through each other: where one round leaves
// pairs under the tolerance, the sweep and one round leave fewer, every segment at rest length, and
// the answer is the same bit for bit on one thread and on two (160 strands run in pieces).
TEST(HairContact, SweepFromTheRootsPartsPairsAtRestLengthOnAnyThreadCount) {
  HairPhysics p;
  StepInputs in;
  in.physics = &p;
  for (const auto& [count, spread] : {std::pair{12, 0.05}, {12, 0.2}, {160, 0.01}}) {
    const HairState start = fanned_strands(count, spread);
    HairState round = start, swept = start, swept_2 = start;
    contact_and_length_passes(round, in, BroadPhase::uniform_grid, 0.002, {.passes = 1});
    const PassesStats st = contact_and_length_passes(swept, in, BroadPhase::uniform_grid, 0.002, {.passes = 1, .sweep_first = true});
    in.threads = 2;
    contact_and_length_passes(swept_2, in, BroadPhase::uniform_grid, 0.002, {.passes = 1, .sweep_first = true});
    in.threads = 1;
    HairState before = start;
    EXPECT_EQ(size_t(st.pairs_found), find_close_pairs(before, BroadPhase::exhaustive, 0.002, 1).size()) << spread;
    EXPECT_GT(pairs_left(round), 0u) << spread << ": one round should leave pairs, or the test shows nothing";
    EXPECT_LT(pairs_left(swept), pairs_left(round)) << spread;
    EXPECT_EQ(swept.x, swept_2.x) << spread;
    expect_at_rest_length(swept);
    std::printf("spread %.2f: found %d, one round leaves %zu, the sweep and one round %zu\n", spread, st.pairs_found,
                pairs_left(round), pairs_left(swept));
  }
}

// The pairs found again during the rounds (contact_passes.h, refind_every), on rows of 40 strands
// fanned through each other: the rounds carry masses farther than the watched list's reach, so
// pairs nobody watched end under the tolerance; with the pairs found again every 8 rounds, 32
// rounds leave about half as many (under 60 % here; at 8 rounds or fewer it can be more: the new pairs
// need rounds too). Rounds that stop before their cap leave none anywhere (a fresh search), at
// rest length. The pairs are found again only while one may be missed: never for two strands that
// barely touch, whose pushes move masses far less than half the tolerance.
TEST(HairContact, PairsFoundAgainWhenTheRoundsMayHaveCarriedMassesIntoUnwatchedOnes) {
  HairPhysics p;
  StepInputs in;
  in.physics = &p;
  for (const double spread : {0.05, 0.2}) {
    HairState watched = fanned_strands(40, spread), refound = watched;
    const PassesStats a = contact_and_length_passes(watched, in, BroadPhase::uniform_grid, 0.002, {.passes = 32});
    const PassesStats b =
        contact_and_length_passes(refound, in, BroadPhase::uniform_grid, 0.002, {.passes = 32, .refind_every = 8});
    EXPECT_EQ(a.rounds, 32) << spread << ": the rounds should not converge, or the test shows nothing";
    EXPECT_EQ(a.refinds, 0) << spread;
    EXPECT_GT(b.refinds, 0) << spread;
    EXPECT_LT(double(pairs_left(refound)), 0.6 * double(pairs_left(watched))) << spread;
    expect_at_rest_length(refound);
    std::printf("spread %.2f: 32 rounds leave %zu, with the pairs found again every 8 rounds (%d times) %zu\n", spread,
                pairs_left(watched), b.refinds, pairs_left(refound));
    HairState all = fanned_strands(40, spread);
    const PassesStats c =
        contact_and_length_passes(all, in, BroadPhase::uniform_grid, 0.002, {.passes = 200, .refind_every = 1});
    EXPECT_LT(c.rounds, 200) << spread;
    EXPECT_EQ(pairs_left(all), 0u) << spread;
    expect_at_rest_length(all);
  }
  HairState two;
  two.masses_per_strand = 10, two.rest_length_m = 0.003, two.mass_kg = 1e-5;
  for (int k = 0; k < 2; ++k) {  // roots 2.1 mm apart, tips 1.9 mm
    const Eigen::Vector3d root(0.0021 * k, 0, 0), dir = Eigen::Vector3d(-0.0002 * k / 0.027, -1, 0).normalized();
    two.root_head.push_back(root), two.normal_head.push_back(Eigen::Vector3d::UnitY());
    for (int m = 0; m < 10; ++m) two.x.push_back(root + m * 0.003 * dir);
  }
  two.v.assign(two.x.size(), Eigen::Vector3d::Zero());
  const PassesStats d =
      contact_and_length_passes(two, in, BroadPhase::uniform_grid, 0.002, {.passes = 8, .refind_every = 1});
  EXPECT_GT(d.pairs_found, 0);
  EXPECT_GT(d.rounds, 0);
  EXPECT_EQ(d.refinds, 0);
  EXPECT_EQ(pairs_left(two), 0u);
}

// Hair resting on hair (sim/physics/hair_support.h): three strands' masses stacked 2 mm apart above
// a mass on the scalp (its last step's contact normal +Y), everything still. Without support the
// step's gravity would move each by g dt^2 (2.7 mm at 1/60 s) into the one below; with enough sweeps
// the stack is held: every supported speed v + dt g is upward or still, to a thousandth of g dt. One
// sweep is not enough, so the sweeps are what hold it. A pair 1 mm beyond the tolerance may close
// by that gap in the step, no more.
TEST(HairSupport, SweepsHoldAStackOnTheScalpAgainstTheStepsGravity) {
  HairPhysics p;
  StepInputs in;
  in.physics = &p, in.dt = 1.0 / 60;
  const double g_dt = p.gravity_mps2 * in.dt;
  const auto stack = [&](double top_gap_m) {
    HairState s;
    s.masses_per_strand = 2, s.rest_length_m = 0.01, s.mass_kg = 1e-5;
    for (int k = 0; k < 4; ++k) {
      const double y = 0.002 * k + (k == 3 ? top_gap_m : 0);
      const Eigen::Vector3d root(0.01 * (k + 1), y, 0);  // roots beside the stack, never a pair with it
      s.root_head.push_back(root), s.normal_head.push_back(Eigen::Vector3d::UnitY());
      s.x.push_back(root), s.x.push_back(Eigen::Vector3d(0, y, 0));
    }
    s.v.assign(s.x.size(), Eigen::Vector3d::Zero());
    return s;
  };
  StepScratch last;
  last.contact_normal.assign(8, Eigen::Vector3d::Zero());
  last.contact_normal[1] = Eigen::Vector3d::UnitY();  // the lowest mass touched the scalp
  const auto supported = [&](HairState s, int sweeps) {
    const std::vector<ClosePair> pairs = find_close_pairs(s, BroadPhase::exhaustive, 1.5 * 0.002 + 1e-9, 1);
    support_hair(s, in, pairs, 0.002, sweeps, &last);
    std::vector<double> vy;
    for (int k = 0; k < 4; ++k) vy.push_back(s.v[size_t(2 * k + 1)].y() - g_dt);  // the step's speed
    return vy;
  };
  for (const double vy : supported(stack(0), 40)) EXPECT_GT(vy, -1e-3 * g_dt);
  EXPECT_LT(supported(stack(0), 1)[3], -0.1 * g_dt);
  // The top mass 1 mm beyond the tolerance from the one below: it may fall that gap in the step, no further.
  const std::vector<double> gap = supported(stack(0.001), 40);
  EXPECT_NEAR(gap[3], -0.001 / in.dt, 1e-3 * g_dt);
}
