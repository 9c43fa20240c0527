// An open-addressing hash map from 64-bit keys to 32-bit values, for the graph's word edges
// (private): one flat array, linear probing, power-of-two size, so a lookup is one or two cache
// lines where std::unordered_map chases pointers.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace toon::dialog {

class FlatMap {
 public:
  // The value of `key`, or 0 (values are never 0: they are node indices above the root).
  uint32_t find(uint64_t key) const {
    if (slots_.empty()) return 0;
    for (size_t i = index(key);; i = (i + 1) & mask_) {
      const Slot& s = slots_[i];
      if (s.value == 0) return 0;
      if (s.key == key) return s.value;
    }
  }

  // The value of `key`, inserting `value` where it is absent.
  uint32_t findOrInsert(uint64_t key, uint32_t value) {
    if ((count_ + 1) * 4 > slots_.size() * 3) grow(slots_.empty() ? 1024 : slots_.size() * 2);
    for (size_t i = index(key);; i = (i + 1) & mask_) {
      Slot& s = slots_[i];
      if (s.value == 0) {
        s = {key, value};
        ++count_;
        return value;
      }
      if (s.key == key) return s.value;
    }
  }

  void reserve(size_t n) {
    size_t want = 1024;
    while (want * 3 < n * 4)
      want *= 2;
    if (want > slots_.size()) grow(want);
  }
  size_t size() const { return count_; }

 private:
  struct Slot {
    uint64_t key = 0;
    uint32_t value = 0;
  };
  size_t index(uint64_t key) const {
    return static_cast<size_t>((key * 0x9e3779b97f4a7c15ull) >> shift_) & mask_;
  }
  void grow(size_t n) {
    std::vector<Slot> old = std::move(slots_);
    slots_.assign(n, Slot{});
    mask_ = n - 1;
    shift_ = 64;
    for (size_t k = n; k > 1; k >>= 1)
      --shift_;
    count_ = 0;
    for (const Slot& s : old) {
      if (s.value != 0) findOrInsert(s.key, s.value);
    }
  }
  std::vector<Slot> slots_;
  size_t mask_ = 0;
  unsigned shift_ = 64;
  size_t count_ = 0;
};

}  // namespace toon::dialog

namespace toon::dialog {

// Interned words: id ↔ text, in one flat table (private). Ids start at `first_id`.
class WordTable {
 public:
  explicit WordTable(uint32_t first_id) : first_(first_id) {}

  // The id of a word, or kMissing.
  static constexpr uint32_t kMissing = 0xffffffff;
  uint32_t find(std::string_view w) const {
    if (slots_.empty()) return kMissing;
    const uint64_t h = hash(w);
    for (size_t i = h & mask_;; i = (i + 1) & mask_) {
      const Slot& s = slots_[i];
      if (s.id == kMissing) return kMissing;
      if (s.hash == static_cast<uint32_t>(h >> 32) && words_[s.id - first_] == w) return s.id;
    }
  }

  uint32_t intern(std::string_view w) {
    if ((words_.size() + 1) * 4 > slots_.size() * 3)
      grow(slots_.empty() ? 4096 : slots_.size() * 2);
    const uint64_t h = hash(w);
    for (size_t i = h & mask_;; i = (i + 1) & mask_) {
      Slot& s = slots_[i];
      if (s.id == kMissing) {
        s = {static_cast<uint32_t>(h >> 32), static_cast<uint32_t>(words_.size()) + first_};
        words_.emplace_back(w);
        return s.id;
      }
      if (s.hash == static_cast<uint32_t>(h >> 32) && words_[s.id - first_] == w) return s.id;
    }
  }

  size_t size() const { return words_.size(); }
  void reserve(size_t n) {
    size_t want = 4096;
    while (want * 3 < n * 4)
      want *= 2;
    if (want > slots_.size()) grow(want);
  }

 private:
  struct Slot {
    uint32_t hash = 0;
    uint32_t id = kMissing;
  };
  static uint64_t hash(std::string_view w) {
    uint64_t h = 1469598103934665603ull;  // FNV-1a, then mixed
    for (unsigned char c : w)
      h = (h ^ c) * 1099511628211ull;
    return h ^ (h >> 29);
  }
  void grow(size_t n) {
    slots_.assign(n, Slot{});
    mask_ = n - 1;
    for (size_t k = 0; k < words_.size(); ++k) {
      const uint64_t h = hash(words_[k]);
      for (size_t i = h & mask_;; i = (i + 1) & mask_) {
        if (slots_[i].id == kMissing) {
          slots_[i] = {static_cast<uint32_t>(h >> 32), static_cast<uint32_t>(k) + first_};
          break;
        }
      }
    }
  }
  uint32_t first_;
  std::vector<std::string> words_;
  std::vector<Slot> slots_;
  size_t mask_ = 0;
};

}  // namespace toon::dialog
