#pragma once
// The search's bookkeeping (planner/search.cpp only): the node table and the open list's
// entries and order.

#include <cstdint>
#include <limits>
#include <vector>

namespace liondance::planner::search_detail {

constexpr std::uint32_t kNone = 0xffffffffu;

// Open-addressing map from configuration keys to node indices. Cleared by forgetting only
// the slots a search touched, so small searches stay cheap on a big table.
class NodeTable {
 public:
  std::uint32_t* find_or_insert(std::uint64_t key, std::uint32_t value, bool& inserted,
                                const std::vector<std::uint64_t>& keys) {
    if ((used_.size() + 1) * 2 > slots_.size()) grow(keys);
    std::size_t mask = slots_.size() - 1;
    for (std::size_t i = hash(key) & mask;; i = (i + 1) & mask) {
      if (slots_[i] == kNone) {
        slots_[i] = value;
        used_.push_back(std::uint32_t(i));
        inserted = true;
        return &slots_[i];
      }
      if (keys[slots_[i]] == key) {
        inserted = false;
        return &slots_[i];
      }
    }
  }

  void clear() {
    for (std::uint32_t i : used_)
      slots_[i] = kNone;
    used_.clear();
  }

 private:
  static std::size_t hash(std::uint64_t k) {
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdULL;
    k ^= k >> 33;
    return std::size_t(k);
  }

  void grow(const std::vector<std::uint64_t>& keys) {
    std::vector<std::uint32_t> old;
    for (std::uint32_t i : used_)
      old.push_back(slots_[i]);
    slots_.assign(std::max<std::size_t>(1024, slots_.size() * 2), kNone);
    used_.clear();
    std::size_t mask = slots_.size() - 1;
    for (std::uint32_t v : old) {
      std::size_t i = hash(keys[v]) & mask;
      while (slots_[i] != kNone)
        i = (i + 1) & mask;
      slots_[i] = v;
      used_.push_back(std::uint32_t(i));
    }
  }

  std::vector<std::uint32_t> slots_;
  std::vector<std::uint32_t> used_;
};

// A node to expand; or, with `lion_done` finite, the rest of a closed node's lion's jumps:
// those whose bound on f is above lion_done (partial expansion, docs/planner.md, Search).
struct OpenEntry {
  double priority;
  double g;
  std::uint32_t node;
  double lion_done = -std::numeric_limits<double>::infinity();
};

// Lowest priority first; among equals the deeper node (larger g), then the older node, so
// the order (and the plan) is the same on every run and machine.
struct OpenOrder {
  bool operator()(const OpenEntry& a, const OpenEntry& b) const {
    if (a.priority != b.priority) return a.priority > b.priority;
    if (a.g != b.g) return a.g < b.g;
    return a.node > b.node;
  }
};

}  // namespace liondance::planner::search_detail
