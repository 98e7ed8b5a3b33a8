// SPDX-License-Identifier: Apache-2.0
#pragma once

// Packed search states: one bit per fact, stored contiguously; an open-addressing hash set
// maps a state to its dense id (0, 1, 2, ... in insertion order, so ids are deterministic).

#include <cstdint>
#include <cstring>
#include <memory>
#include <utility>
#include <vector>

namespace ts::pddl {

using StateId = std::uint32_t;
inline constexpr StateId kNoState = 0xffffffffu;

class StateRegistry {
public:
    explicit StateRegistry(std::size_t words) : words_(words) { table_.assign(1024, kEmpty); }

    [[nodiscard]] std::size_t words() const { return words_; }
    [[nodiscard]] std::size_t size() const { return size_; }
    /// Stays valid while the registry lives: states are stored in fixed-size chunks, never
    /// moved.
    [[nodiscard]] const std::uint64_t* state(StateId id) const {
        return chunks_[id >> kChunkBits].get() + std::size_t(id & kChunkMask) * words_;
    }
    /// Bytes held by the registry (states and table).
    [[nodiscard]] std::size_t bytes() const {
        return chunks_.size() * (std::size_t(1) << kChunkBits) * words_ * 8 + table_.capacity() * 8;
    }

    /// Returns the id of the state and whether it was new.
    std::pair<StateId, bool> insert(const std::uint64_t* s) { return insert(s, hash(s)); }

    /// The hash insert() uses; with prefetch() a caller can overlap the table's cache misses
    /// of several states before inserting them.
    [[nodiscard]] std::uint32_t hash(const std::uint64_t* s) const {
        std::uint64_t h = 0x9e3779b97f4a7c15ull ^ words_;
        for (std::size_t w = 0; w < words_; ++w) {
            h ^= s[w] + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
            h *= 0xff51afd7ed558ccdull;
        }
        h ^= h >> 33;
        h *= 0xc4ceb9fe1a85ec53ull;
        h ^= h >> 29;
        return std::uint32_t(h);
    }
    void prefetch(std::uint32_t h) const {
        __builtin_prefetch(table_.data() + (h & (table_.size() - 1)));
    }

    /// insert() with the state's hash already computed.
    std::pair<StateId, bool> insert(const std::uint64_t* s, std::uint32_t h) {
        const std::uint64_t tag = std::uint64_t(h) << 32;
        std::size_t mask = table_.size() - 1;
        std::size_t i = h & mask;
        while (table_[i] != kEmpty) {
            // An entry is (hash << 32 | id): most mismatches are decided without the state.
            const std::uint64_t entry = table_[i];
            if ((entry & kHashMask) == tag && equal(state(StateId(entry)), s))
                return {StateId(entry), false};
            i = (i + 1) & mask;
        }
        const auto id = StateId(size_);
        if (chunks_.size() <= (id >> kChunkBits))
            chunks_.emplace_back(new std::uint64_t[(std::size_t(1) << kChunkBits) * words_]);
        std::memcpy(chunks_[id >> kChunkBits].get() + std::size_t(id & kChunkMask) * words_, s,
                    words_ * 8);
        ++size_;
        table_[i] = tag | id;
        if (size_ * 2 > table_.size()) grow();
        return {id, true};
    }

    void clear() {
        size_ = 0;
        if (chunks_.size() > 1) chunks_.resize(1);
        std::fill(table_.begin(), table_.end(), kEmpty);
    }

private:
    static constexpr std::uint64_t kEmpty = ~0ull;
    static constexpr std::uint64_t kHashMask = 0xffffffff00000000ull;
    static constexpr unsigned kChunkBits = 12;
    static constexpr StateId kChunkMask = (StateId(1) << kChunkBits) - 1;

    bool equal(const std::uint64_t* a, const std::uint64_t* b) const {
        for (std::size_t w = 0; w < words_; ++w)
            if (a[w] != b[w]) return false;
        return true;
    }
    void grow() {
        std::vector<std::uint64_t> table(table_.size() * 2, kEmpty);
        std::size_t mask = table.size() - 1;
        for (std::uint64_t entry : table_) {
            if (entry == kEmpty) continue;
            std::size_t i = (entry >> 32) & mask;
            while (table[i] != kEmpty)
                i = (i + 1) & mask;
            table[i] = entry;
        }
        table_ = std::move(table);
    }

    std::size_t words_;
    std::size_t size_ = 0;
    std::vector<std::unique_ptr<std::uint64_t[]>> chunks_;
    std::vector<std::uint64_t> table_;
};

} // namespace ts::pddl
