// CellMap against std::map under the same operations: every key inserted is
// found with its value through several growths, absent keys are not, and
// for_each visits each entry once.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "modules.hpp"
#include "oto/core/cell_map.hpp"

namespace oto::testing {
namespace {

TEST(CellMap, AgreesWithStdMapThroughGrowth) {
  CellMap<double> map(4);  // starts at 16 slots: grows many times below
  std::map<size_t, double> reference;
  std::mt19937_64 rng(7);
  // Keys clustered like grid cells of one region (runs of neighbours), with
  // repeats so that try_emplace finds existing entries.
  for (int i = 0; i < 20000; ++i) {
    const size_t cell = 1'000'000 + (rng() % 300) * 1000 + rng() % 120;
    const double value = static_cast<double>(rng() % 1000);
    auto [v, inserted] = map.try_emplace(cell);
    const bool reference_inserted = reference.find(cell) == reference.end();
    ASSERT_EQ(inserted, reference_inserted) << cell;
    if (inserted) {
      EXPECT_EQ(v, 0.0);  // value-initialised
    }
    v = value;
    reference[cell] = value;
  }
  ASSERT_EQ(map.size(), reference.size());
  for (const auto& [cell, value] : reference) {
    const double* v = map.find(cell);
    ASSERT_NE(v, nullptr) << cell;
    EXPECT_EQ(*v, value) << cell;
  }
  EXPECT_EQ(map.find(0), nullptr);
  EXPECT_EQ(map.find(1'000'000 + 500), nullptr);  // within a run's span, never inserted (offset >= 120)
  size_t visited = 0;
  map.for_each([&](size_t cell, double value) {
    ++visited;
    const auto it = reference.find(cell);
    ASSERT_NE(it, reference.end()) << cell;
    EXPECT_EQ(value, it->second);
  });
  EXPECT_EQ(visited, reference.size());
}

}  // namespace
}  // namespace oto::testing
