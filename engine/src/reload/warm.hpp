#pragma once
// The cache lines a swap will touch that the worker wrote (docs/reload.md, "The swap"). The
// worker made the result, the prepared edits and the fresh nodes: at the swap they sit in the
// other core's cache, and the loop thread reading them one pointer after the other waited for
// each transfer in turn (most of the swap's time, measured). The worker lists their addresses;
// the swap first asks for all of them at once (a prefetch is a hint: it never faults and
// changes nothing), so the transfers overlap.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace libero {

class WarmList {
 public:
  static constexpr std::size_t kLine = 64;
  // At most this many lines (256 KiB, a quarter of a core's L2 here): an edit that replaces a
  // big subtree would otherwise list more than the cache holds, and the swap would wait for
  // transfers its ticks never read. What is past the cap comes when it is read, as before.
  static constexpr std::size_t kMaxLines = 4096;

  // Every cache line of [p, p + bytes), while the list has room.
  void add(const void* p, std::size_t bytes) {
    if (!p || bytes == 0) return;
    const auto first = reinterpret_cast<std::uintptr_t>(p) & ~(kLine - 1);
    const auto end = reinterpret_cast<std::uintptr_t>(p) + bytes;
    for (std::uintptr_t at = first; at < end && lines_.size() < kMaxLines; at += kLine)
      lines_.push_back(reinterpret_cast<const void*>(at));
  }
  template <class T>
  void object(const T* p) {
    add(p, sizeof(T));
  }
  template <class T>
  void items(const std::vector<T>& v) {
    add(v.data(), v.size() * sizeof(T));
  }

  // With intent to write: the swap writes most of these lines, and a line another core holds
  // must then be taken over anyway.
  void prefetch() const {
    for (const void* p : lines_) __builtin_prefetch(p, 1, 3);
  }
  std::size_t size() const { return lines_.size(); }
  const std::vector<const void*>& lines() const { return lines_; }

 private:
  std::vector<const void*> lines_;
};

}  // namespace libero
