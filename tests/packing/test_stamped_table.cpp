// Stamped_table (src/packing/heuristic/stamped_table.h), the heuristics' per-polygon
// sets, against std::unordered_map: random keys with repeats and deliberate collisions
// (multiples of a power of two), sets of 1 to 3000 entries (the table grows from 256
// slots), emptied by clear() between rounds; every insert's "new?" answer, every value,
// and find() of keys present and absent must agree.
#include <gtest/gtest.h>

#include <cstdint>
#include <unordered_map>

#include "../../src/packing/heuristic/stamped_table.h"
#include "afpack/core/rng.h"

using afpack::Rng;
using afpack::detail::Stamped_table;

TEST(StampedTable, AgreesWithAnUnorderedMapAcrossClears) {
  Rng rng(11);
  Stamped_table<int> table;
  long checks = 0;
  for (int round = 0; round < 200; ++round) {
    table.clear();
    std::unordered_map<std::uint64_t, int> ref;
    const int n = 1 + static_cast<int>(rng.below(round % 10 == 0 ? 3000 : 120));
    for (int i = 0; i < n; ++i) {
      const std::uint64_t key = rng.below(2) ? rng.below(4 * n) : (rng.below(64) << 32);
      const auto [value, fresh] = table.insert(key);
      const auto [it, ref_fresh] = ref.insert({key, 0});
      ASSERT_EQ(fresh, ref_fresh) << "round " << round << " key " << key;
      ASSERT_EQ(*value, it->second);
      *value = it->second = i;
      ++checks;
    }
    EXPECT_EQ(table.size(), ref.size());
    for (int i = 0; i < 300; ++i) {
      const std::uint64_t key = rng.below(8 * n);
      const int* v = table.find(key);
      const auto it = ref.find(key);
      ASSERT_EQ(v != nullptr, it != ref.end()) << "round " << round << " key " << key;
      if (v) {
        EXPECT_EQ(*v, it->second);
      }
    }
    for (const auto& [key, value] : ref) {
      const int* v = table.find(key);
      ASSERT_NE(v, nullptr);
      EXPECT_EQ(*v, value);
    }
  }
  EXPECT_GT(checks, 10000);
  table.clear();
  EXPECT_EQ(table.find(0), nullptr);  // nothing survives a clear
}
