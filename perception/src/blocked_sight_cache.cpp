#include "oto/perception/blocked_sight_cache.hpp"

#include <stdexcept>
#include <utility>

namespace oto::perception {

namespace {

constexpr size_t kIndexLimit = size_t{1} << 32;

size_t line_key(size_t eye_floor, size_t target) { return (eye_floor << 32) | target; }

}  // namespace

std::optional<size_t> BlockedSightCache::blocker(size_t eye_floor, size_t target) const {
  if (eye_floor >= kIndexLimit || target >= kIndexLimit) return std::nullopt;
  const uint32_t* b = last_.find(line_key(eye_floor, target));
  if (b == nullptr) return std::nullopt;
  return *b;
}

void BlockedSightCache::note(size_t eye_floor, size_t target, size_t blocker) {
  if (eye_floor >= kIndexLimit || target >= kIndexLimit || blocker >= kIndexLimit)
    throw std::out_of_range("BlockedSightCache: grid index beyond 2^32");
  now_.try_emplace(line_key(eye_floor, target)).first = static_cast<uint32_t>(blocker);
}

void BlockedSightCache::next_cycle() {
  const size_t expected = now_.size();
  last_ = std::move(now_);
  now_ = CellMap<uint32_t>(expected);
}

}  // namespace oto::perception
