#include "geometry/check_count.h"

#include <atomic>
#include <deque>
#include <mutex>

namespace planbench::geometry {
namespace {

// One thread's count: written by that thread alone, read by any (relaxed: a reading taken
// while checks run is a snapshot, as any reading of a running count is).
struct alignas(64) Slot {
  std::atomic<uint64_t> count{0};
};

std::mutex& SlotsMutex() {
  static std::mutex m;
  return m;
}

// Every thread's slot, kept for the process's life, so that the checks of a thread that has
// ended still count. A deque never moves its elements.
std::deque<Slot>& Slots() {
  static std::deque<Slot> slots;
  return slots;
}

thread_local Slot* this_thread_slot = nullptr;

Slot* NewSlot() {
  std::lock_guard<std::mutex> lock(SlotsMutex());
  return &Slots().emplace_back();
}

}  // namespace

uint64_t CollisionChecks() {
  std::lock_guard<std::mutex> lock(SlotsMutex());
  uint64_t total = 0;
  for (const Slot& s : Slots()) total += s.count.load(std::memory_order_relaxed);
  return total;
}

namespace internal {
void CountCollisionCheck() {
  Slot* slot = this_thread_slot;
  if (slot == nullptr) slot = this_thread_slot = NewSlot();
  slot->count.store(slot->count.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
}
}  // namespace internal

}  // namespace planbench::geometry
