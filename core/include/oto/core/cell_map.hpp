#pragma once
// A hash map from dense grid cell index to a small value, with open
// addressing (linear probing) in one flat array: no allocation per entry,
// which matters for searches that reach 10^5 cells every planning cycle
// (std::unordered_map spent more time in malloc and rehashing than the
// search itself). Cells are never erased.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace oto {

template <class Value>
class CellMap {
 public:
  struct Slot {
    size_t cell = kEmpty;
    Value value{};
  };

  explicit CellMap(size_t expected_size = 64) {
    size_t capacity = 16;
    shift_ = 60;
    while (capacity < 2 * expected_size) {
      capacity *= 2;
      --shift_;
    }
    slots_.assign(capacity, Slot{});
  }

  size_t size() const { return size_; }

  const Value* find(size_t cell) const {
    for (size_t i = home(cell);; i = (i + 1) & mask()) {
      const Slot& s = slots_[i];
      if (s.cell == cell) return &s.value;
      if (s.cell == kEmpty) return nullptr;
    }
  }
  Value* find(size_t cell) { return const_cast<Value*>(std::as_const(*this).find(cell)); }

  // The value of `cell`, and whether it was inserted (value-initialised) now.
  // The reference stays valid until the next insertion.
  std::pair<Value&, bool> try_emplace(size_t cell) {
    if (2 * (size_ + 1) > slots_.size()) grow();
    for (size_t i = home(cell);; i = (i + 1) & mask()) {
      Slot& s = slots_[i];
      if (s.cell == cell) return {s.value, false};
      if (s.cell == kEmpty) {
        s.cell = cell;
        ++size_;
        return {s.value, true};
      }
    }
  }

  // Visits (cell, value) in slot order, which depends on the capacity and
  // insertion history: callers that need an order sort.
  template <class F>
  void for_each(F&& f) const {
    for (const Slot& s : slots_)
      if (s.cell != kEmpty) f(s.cell, s.value);
  }

 private:
  static constexpr size_t kEmpty = std::numeric_limits<size_t>::max();
  size_t mask() const { return slots_.size() - 1; }
  // Fibonacci hashing (the top log2(capacity) bits of cell * 2^64/phi):
  // neighbouring cells spread over the table.
  size_t home(size_t cell) const { return (cell * 0x9E3779B97F4A7C15ull) >> shift_; }

  void grow() {
    std::vector<Slot> old;
    old.swap(slots_);
    slots_.assign(2 * old.size(), Slot{});
    --shift_;
    size_ = 0;
    for (const Slot& s : old)
      if (s.cell != kEmpty) try_emplace(s.cell).first = s.value;
  }

  std::vector<Slot> slots_;
  size_t size_ = 0;
  int shift_ = 0;
};

}  // namespace oto
