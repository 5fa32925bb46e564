// A hash table on 64-bit keys (open addressing, linear probing) that a new stamp
// empties in O(1). The heuristics' per-polygon sets: about a hundred entries each,
// filled and emptied once per polygon of the list; and, never emptied, density's room
// memo of every source pair met.
#pragma once
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace afpack::detail {

// Where a std::unordered_set allocated a node per insertion and its clear() walked every
// bucket it had ever grown (density heuristic scenes of my own: 3x the time).
template <class V>
class Stamped_table {
 public:
  void clear() {
    if (++m_stamp == 0) {  // wrapped: no slot may carry an old stamp equal to the new one
      for (Slot& s : m_slots) s.stamp = 0;
      m_stamp = 1;
    }
    m_size = 0;
  }
  std::size_t size() const { return m_size; }
  /// The entry of `key`, or nullptr.
  V* find(std::uint64_t key) {
    for (std::size_t k = home(key);; k = (k + 1) & (m_slots.size() - 1)) {
      Slot& s = m_slots[k];
      if (s.stamp != m_stamp) return nullptr;
      if (s.key == key) return &s.value;
    }
  }
  /// The entry of `key` (a new one value-initialized), and whether it is new.
  std::pair<V*, bool> insert(std::uint64_t key) {
    if (2 * (m_size + 1) > m_slots.size()) grow();  // at most half full
    for (std::size_t k = home(key);; k = (k + 1) & (m_slots.size() - 1)) {
      Slot& s = m_slots[k];
      if (s.stamp != m_stamp) {
        s = {key, m_stamp, V{}};
        ++m_size;
        return {&s.value, true};
      }
      if (s.key == key) return {&s.value, false};
    }
  }

 private:
  struct Slot {
    std::uint64_t key = 0;
    unsigned stamp = 0;
    V value{};
  };
  std::size_t home(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 32) & (m_slots.size() - 1);
  }
  void grow() {
    std::vector<Slot> previous(2 * m_slots.size());
    previous.swap(m_slots);
    m_size = 0;
    for (const Slot& s : previous)
      if (s.stamp == m_stamp) *insert(s.key).first = s.value;
  }
  std::vector<Slot> m_slots = std::vector<Slot>(256);
  unsigned m_stamp = 1;
  std::size_t m_size = 0;
};

}  // namespace afpack::detail
