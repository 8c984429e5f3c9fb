// Triangle geometry and the lattice leader-follower tree (docs/algorithm.md §5).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "triflock/core/formation.hpp"

namespace triflock::core {
namespace {

double Distance(Vec3d a, Vec3d b) {
  const Vec3d d = a - b;
  return std::sqrt(Dot(d, d));
}

constexpr double kDeg = kPiD / 180.0;

TEST(Triangle, ThirtyDegreesGivesAnEquilateralTriangle) {
  for (double spacing : {0.6, 1.0, 1.5, 2.25, 10.0}) {
    const Vec3d leader{0, 0, 0};
    const Vec3d left = SlotOffset(Side::kLeft, spacing, 30 * kDeg);
    const Vec3d right = SlotOffset(Side::kRight, spacing, 30 * kDeg);
    EXPECT_NEAR(Distance(leader, left), spacing, 1e-5) << "leader-left, spacing " << spacing;
    EXPECT_NEAR(Distance(leader, right), spacing, 1e-5) << "leader-right, spacing " << spacing;
    EXPECT_NEAR(Distance(left, right), spacing, 1e-5) << "left-right, spacing " << spacing;
  }
}

TEST(Triangle, FollowersAreBehindTheLeaderLeftAndRight) {
  for (double theta_deg : {20.0, 30.0, 45.0, 60.0}) {
    const double theta = theta_deg * kDeg;
    const Vec3d left = SlotOffset(Side::kLeft, 1.2, theta);
    const Vec3d right = SlotOffset(Side::kRight, 1.2, theta);
    // F = L + I_d (-cos theta, +-sin theta, 0)
    EXPECT_NEAR(left.x, -1.2 * std::cos(theta), 1e-5);
    EXPECT_NEAR(left.y, 1.2 * std::sin(theta), 1e-5);
    EXPECT_NEAR(right.x, -1.2 * std::cos(theta), 1e-5);
    EXPECT_NEAR(right.y, -1.2 * std::sin(theta), 1e-5);
    EXPECT_EQ(left.z, 0.0);
    EXPECT_EQ(right.z, 0.0);
    // the half interior angle at the leader is theta
    EXPECT_NEAR(std::atan2(left.y, -left.x), theta, 1e-5);
  }
}

struct Layout {
  std::vector<FormationLink> links;
  std::vector<Vec3d> slots;
};

Layout Lattice(std::int32_t count, double spacing, double theta = 30 * kDeg) {
  Layout l;
  l.links.resize(static_cast<std::size_t>(count));
  l.slots.resize(static_cast<std::size_t>(count));
  std::vector<std::int32_t> scratch(static_cast<std::size_t>(count));
  LatticeFormation(count, l.links.data());
  SlotPositions(count, l.links.data(), spacing, theta, l.slots.data(), scratch.data());
  return l;
}

TEST(LatticeTree, EveryCountUpTo64IsAValidTree) {
  for (std::int32_t n = 1; n <= 64; ++n) {
    for (double spacing : {1.0, 0.75}) {
      SCOPED_TRACE("count " + std::to_string(n) + " spacing " + std::to_string(spacing));
      const Layout l = Lattice(n, spacing);
      std::vector<std::int32_t> scratch(static_cast<std::size_t>(n));
      EXPECT_TRUE(IsFormationTree(n, l.links.data(), scratch.data()));
      EXPECT_EQ(l.links[0].leader, -1);
      EXPECT_EQ(l.slots[0], (Vec3d{0, 0, 0}));

      std::vector<int> left(static_cast<std::size_t>(n), 0);
      std::vector<int> right(static_cast<std::size_t>(n), 0);
      for (std::int32_t i = 1; i < n; ++i) {
        const FormationLink& link = l.links[static_cast<std::size_t>(i)];
        ASSERT_GE(link.leader, 0) << "UAV " << i << " has no leader";
        ASSERT_LT(link.leader, n);
        ASSERT_NE(link.leader, i);
        // the leader is adjacent, in the row ahead
        EXPECT_EQ(LatticeRow(link.leader), LatticeRow(i) - 1) << "UAV " << i;
        (link.side == Side::kLeft ? left : right)[static_cast<std::size_t>(link.leader)]++;
        const Vec3d expected = l.slots[static_cast<std::size_t>(link.leader)] + SlotOffset(link.side, spacing, 30 * kDeg);
        EXPECT_NEAR(Distance(l.slots[static_cast<std::size_t>(i)], expected), 0.0, 1e-5) << "UAV " << i;
        EXPECT_NEAR(Distance(l.slots[static_cast<std::size_t>(i)], l.slots[static_cast<std::size_t>(link.leader)]),
                    spacing, 1e-5)
            << "UAV " << i << " is not at the spacing from its leader";
        // followers are behind their leader
        EXPECT_LT(l.slots[static_cast<std::size_t>(i)].x, l.slots[static_cast<std::size_t>(link.leader)].x);
      }
      for (std::int32_t i = 0; i < n; ++i) {
        EXPECT_LE(left[static_cast<std::size_t>(i)], 1) << "UAV " << i << " has two left followers";
        EXPECT_LE(right[static_cast<std::size_t>(i)], 1) << "UAV " << i << " has two right followers";
      }
      for (std::int32_t i = 0; i < n; ++i) {
        for (std::int32_t j = i + 1; j < n; ++j) {
          EXPECT_GE(Distance(l.slots[static_cast<std::size_t>(i)], l.slots[static_cast<std::size_t>(j)]),
                    spacing - 1e-5)
              << "slots " << i << " and " << j << " are closer than the spacing";
        }
      }
    }
  }
}

TEST(LatticeTree, RowsFillLeftToRight) {
  const Layout l = Lattice(10, 1.0);
  // row r holds r + 1 slots, at x = -r h, y = (r/2 - k) w
  const double h = std::cos(30 * kDeg);
  const double w = 2 * std::sin(30 * kDeg);
  std::int32_t id = 0;
  for (std::int32_t r = 0; r < 4; ++r) {
    for (std::int32_t k = 0; k <= r; ++k, ++id) {
      EXPECT_EQ(LatticeRow(id), r) << "UAV " << id;
      EXPECT_NEAR(l.slots[static_cast<std::size_t>(id)].x, -r * h, 1e-5) << "UAV " << id;
      EXPECT_NEAR(l.slots[static_cast<std::size_t>(id)].y, (r / 2.0 - k) * w, 1e-5) << "UAV " << id;
    }
  }
}

TEST(LatticeTree, FiveUavsGiveThePapersLayout) {
  std::vector<FormationLink> links(5);
  LatticeFormation(5, links.data());
  EXPECT_EQ(links[0].leader, -1);
  EXPECT_EQ(links[1].leader, 0);
  EXPECT_EQ(links[1].side, Side::kLeft);
  EXPECT_EQ(links[2].leader, 0);
  EXPECT_EQ(links[2].side, Side::kRight);
  EXPECT_EQ(links[3].leader, 1);
  EXPECT_EQ(links[3].side, Side::kLeft);
  EXPECT_EQ(links[4].leader, 1);
  EXPECT_EQ(links[4].side, Side::kRight);
}

TEST(LatticeTree, TreeCheckRejectsBadLinks) {
  std::vector<std::int32_t> scratch(8);
  auto is_tree = [&](std::vector<FormationLink> links) {
    return IsFormationTree(static_cast<std::int32_t>(links.size()), links.data(), scratch.data());
  };
  const FormationLink root{-1, Side::kLeft};
  // a valid explicit tree (a chain of left followers)
  EXPECT_TRUE(is_tree({root, {0, Side::kLeft}, {1, Side::kLeft}, {2, Side::kRight}}));
  // a cycle 1 -> 2 -> 1 not reaching UAV 0
  EXPECT_FALSE(is_tree({root, {2, Side::kLeft}, {1, Side::kLeft}}));
  // a longer cycle 1 -> 3 -> 2 -> 1
  EXPECT_FALSE(is_tree({root, {0, Side::kLeft}, {3, Side::kLeft}, {4, Side::kRight}, {2, Side::kRight}}));
  // self-leadership
  EXPECT_FALSE(is_tree({root, {1, Side::kLeft}}));
  // two followers on one side of a leader
  EXPECT_FALSE(is_tree({root, {0, Side::kLeft}, {0, Side::kLeft}}));
  EXPECT_FALSE(is_tree({root, {0, Side::kRight}, {1, Side::kLeft}, {0, Side::kRight}}));
  // a leader id out of range
  EXPECT_FALSE(is_tree({root, {5, Side::kLeft}}));
  EXPECT_FALSE(is_tree({root, {-1, Side::kLeft}}));
  EXPECT_FALSE(is_tree({root, {-7, Side::kLeft}}));
  // UAV 0 must be the root
  EXPECT_FALSE(is_tree({{1, Side::kLeft}, {0, Side::kLeft}}));
  EXPECT_FALSE(IsFormationTree(0, nullptr, scratch.data()));
}

TEST(LatticeTree, ExplicitTreeSlotsFollowTheLinks) {
  // UAV 3 follows UAV 2, which follows UAV 0 on the right: listed out of order
  const std::vector<FormationLink> links = {{-1, Side::kLeft}, {3, Side::kLeft}, {0, Side::kRight}, {2, Side::kRight}};
  std::vector<std::int32_t> scratch(4);
  ASSERT_TRUE(IsFormationTree(4, links.data(), scratch.data()));
  std::vector<Vec3d> slots(4);
  SlotPositions(4, links.data(), 1.0, 30 * kDeg, slots.data(), scratch.data());
  const Vec3d r = SlotOffset(Side::kRight, 1.0, 30 * kDeg);
  const Vec3d l = SlotOffset(Side::kLeft, 1.0, 30 * kDeg);
  EXPECT_NEAR(Distance(slots[2], r), 0, 1e-5);
  EXPECT_NEAR(Distance(slots[3], r + r), 0, 1e-5);
  EXPECT_NEAR(Distance(slots[1], r + r + l), 0, 1e-5);
}

}  // namespace
}  // namespace triflock::core
