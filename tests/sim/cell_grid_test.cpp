// The shared grid pieces (cell_grid.hpp): every id is listed in exactly the
// cells it was given, ascending (insertion order) within a cell, empty cells
// are empty runs, and positions on cell boundaries or outside the grid's box
// fall in the cells the grids have always given them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "triflock/sim/cell_grid.hpp"

namespace triflock::sim {
namespace {

std::vector<std::int32_t> Ids(std::span<const std::int32_t> run) { return {run.begin(), run.end()}; }

TEST(CellGrid, SortListsEveryIdOnceInItsCellAscending) {
  std::mt19937_64 rng(3);
  const std::size_t cells = 37;
  const std::size_t n = 500;
  std::vector<std::uint32_t> cell_of(n);
  for (auto& c : cell_of) c = static_cast<std::uint32_t>(rng() % (cells - 5));  // the last cells stay empty
  CellGrid grid;
  std::vector<std::size_t> placed(n, n);
  grid.Sort(cells, n, [&](std::size_t i) { return cell_of[i]; }, [&](std::size_t k, std::size_t i) { placed[i] = k; });
  ASSERT_EQ(grid.cell_count(), cells);
  EXPECT_EQ(grid.starts()[0], 0);
  EXPECT_EQ(grid.starts()[cells], static_cast<std::int32_t>(n));
  std::vector<int> seen(n, 0);
  for (std::size_t c = 0; c < cells; ++c) {
    std::vector<std::int32_t> expected;
    for (std::size_t i = 0; i < n; ++i) {
      if (cell_of[i] == c) expected.push_back(static_cast<std::int32_t>(i));
    }
    EXPECT_EQ(Ids(grid.Cell(c)), expected) << "cell " << c;
    if (c >= cells - 5) EXPECT_TRUE(grid.Cell(c).empty());
    for (std::int32_t id : grid.Cell(c)) ++seen[static_cast<std::size_t>(id)];
  }
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(seen[i], 1) << "id " << i;
    ASSERT_LT(placed[i], n);
    EXPECT_EQ(grid.ids()[placed[i]], static_cast<std::int32_t>(i)) << "place() got the id's slot";
  }
  // a run of cells is the cells' ids one after the other
  std::vector<std::int32_t> run;
  for (std::size_t c = 4; c <= 9; ++c) {
    for (std::int32_t id : grid.Cell(c)) run.push_back(id);
  }
  EXPECT_EQ(Ids(grid.Cells(4, 9)), run);
}

TEST(CellGrid, BucketListsIdsInEveryCellTheyCover) {
  // id i covers cells i % 7 .. i % 7 + i % 3 of 10; id 5 covers none
  const std::size_t cells = 10;
  const std::size_t n = 40;
  auto covers = [](std::size_t i, std::size_t c) { return i != 5 && c >= i % 7 && c <= i % 7 + i % 3; };
  CellGrid grid;
  grid.Bucket(cells, n, [&](std::size_t i, auto&& add) {
    if (i == 5) return;
    for (std::size_t c = i % 7 + i % 3 + 1; c-- > i % 7;) add(c);  // any order
  });
  ASSERT_EQ(grid.cell_count(), cells);
  for (std::size_t c = 0; c < cells; ++c) {
    std::vector<std::int32_t> expected;
    for (std::size_t i = 0; i < n; ++i) {
      if (covers(i, c)) expected.push_back(static_cast<std::int32_t>(i));
    }
    EXPECT_EQ(Ids(grid.Cell(c)), expected) << "cell " << c;
  }
  EXPECT_TRUE(grid.Cell(9).empty());
}

TEST(CellGrid, RebuildsSmallerAndLargerAndEmpty) {
  CellGrid grid;
  grid.Sort(100, 50, [](std::size_t i) { return static_cast<std::uint32_t>(i * 2); });
  EXPECT_EQ(Ids(grid.Cell(98)), std::vector<std::int32_t>{49});
  grid.Sort(3, 4, [](std::size_t i) { return static_cast<std::uint32_t>(i % 3); });
  ASSERT_EQ(grid.cell_count(), 3u);
  EXPECT_EQ(Ids(grid.Cell(0)), (std::vector<std::int32_t>{0, 3}));
  EXPECT_EQ(Ids(grid.Cell(1)), std::vector<std::int32_t>{1});
  EXPECT_EQ(Ids(grid.Cell(2)), std::vector<std::int32_t>{2});
  EXPECT_EQ(grid.starts()[3], 4);
  grid.Sort(5, 0, [](std::size_t) { return 0u; });
  for (std::size_t c = 0; c < 5; ++c) EXPECT_TRUE(grid.Cell(c).empty());
  EXPECT_TRUE(grid.Cells(0, 4).empty());
}

// one axis of cells 0.5 m wide from -1 m, `dims` of them
std::int32_t Index(double v, std::int32_t dims = 4, double inv_cell = 2.0) {
  const double inv[3] = {inv_cell, 1.0, 1.0};
  const std::int32_t d[3] = {dims, 1, 1};
  return GridFrame({-1.0, 0.0, 0.0}, inv, d).Index(v, 0);
}

TEST(GridFrame, BoundariesAndOutsideClamp) {
  // 4 cells: [-1, -0.5), [-0.5, 0), [0, 0.5), [0.5, ...)
  EXPECT_EQ(Index(-1.0), 0);
  EXPECT_EQ(Index(-0.5), 1);  // a boundary belongs to the cell above it
  EXPECT_EQ(Index(-1e-12), 1);
  EXPECT_EQ(Index(0.0), 2);
  EXPECT_EQ(Index(0.4999999), 2);
  EXPECT_EQ(Index(0.5), 3);
  EXPECT_EQ(Index(1.0), 3);  // the grid's far edge and beyond: the last cell
  EXPECT_EQ(Index(1e300), 3);
  EXPECT_EQ(Index(std::numeric_limits<double>::infinity()), 3);
  EXPECT_EQ(Index(-1.0000001), 0);  // below the origin: the first cell
  EXPECT_EQ(Index(-1e300), 0);
  EXPECT_EQ(Index(-std::numeric_limits<double>::infinity()), 0);
  EXPECT_EQ(Index(std::nan("")), 0);
  EXPECT_EQ(Index(123.0, 1, 0.0), 0);  // an undivided axis
  EXPECT_EQ(Index(-123.0, 1, 0.0), 0);
  EXPECT_EQ(Index(0.7, 1), 0);  // one cell
}

TEST(GridFrame, IndexIsTheClampedFloorAlongEachAxis) {
  // against the formula the grids have always used, at random positions in
  // and around a grid of odd-sized cells
  const double inv[3] = {1.0 / 0.37, 1.0 / 1.3, 0.0};
  const std::int32_t d[3] = {17, 5, 1};
  const Vec3 origin{-3.0, 2.0, 0.5};
  const GridFrame f(origin, inv, d);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-10.0, 20.0);
  for (int k = 0; k < 20000; ++k) {
    for (int a = 0; a < 3; ++a) {
      const double v = u(rng);
      const double t = (v - origin[a]) * inv[a];
      const std::int32_t want = !(t >= 0.0) ? 0 : t >= d[a] - 1 ? d[a] - 1 : static_cast<std::int32_t>(t);
      ASSERT_EQ(f.Index(v, a), want) << "axis " << a << " at " << v;
    }
  }
}

TEST(GridFrame, CellsAreRowMajorAndFlatGridsIgnoreHeight) {
  const double inv[3] = {1.0, 1.0, 1.0};
  const std::int32_t d[3] = {4, 3, 2};
  GridFrame f({0.0, 10.0, -1.0}, inv, d);
  EXPECT_EQ(f.cells(), 24u);
  EXPECT_EQ(f.dims(0), 4);
  EXPECT_EQ(f.CellOf(0.0, 10.0, -1.0), 0u);
  EXPECT_EQ(f.CellOf(1.0, 10.0, -1.0), 1u);  // x fastest
  EXPECT_EQ(f.CellOf(0.0, 11.0, -1.0), 4u);  // then y
  EXPECT_EQ(f.CellOf(0.0, 10.0, 0.0), 12u);  // then z
  EXPECT_EQ(f.CellOf(3.5, 12.5, 0.5), 23u);
  EXPECT_EQ(f.Row(1, 2), 20u);
  EXPECT_EQ(f.CellOf(Vec3{-5.0, 100.0, 9.0}), f.Row(1, 2));  // outside: the nearest edge cells
  const std::int32_t flat[3] = {4, 3, 1};
  f = GridFrame({0.0, 10.0, -1.0}, inv, flat);
  EXPECT_EQ(f.CellOf(2.0, 11.0, 50.0), 6u);  // one layer: any height
  EXPECT_EQ(f.CellOf(2.0, 11.0, std::nan("")), 6u);
}

}  // namespace
}  // namespace triflock::sim
