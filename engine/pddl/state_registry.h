// SPDX-License-Identifier: Apache-2.0
#pragma once

// Packed search states: one bit per fact, stored contiguously; an open-addressing hash set
// maps a state to its dense id (0, 1, 2, ... in insertion order, so ids are deterministic).

#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

namespace ts::pddl {

using StateId = std::uint32_t;
inline constexpr StateId kNoState = 0xffffffffu;

class StateRegistry {
public:
    explicit StateRegistry(std::size_t words) : words_(words) { table_.assign(1024, kNoState); }

    [[nodiscard]] std::size_t words() const { return words_; }
    [[nodiscard]] std::size_t size() const { return hashes_.size(); }
    [[nodiscard]] const std::uint64_t* state(StateId id) const {
        return data_.data() + std::size_t(id) * words_;
    }
    /// Bytes held by the registry (states, hashes and table).
    [[nodiscard]] std::size_t bytes() const {
        return data_.capacity() * 8 + hashes_.capacity() * 4 + table_.capacity() * 4;
    }

    /// Returns the id of the state and whether it was new.
    std::pair<StateId, bool> insert(const std::uint64_t* s) {
        std::uint32_t h = hash(s);
        std::size_t mask = table_.size() - 1;
        std::size_t i = h & mask;
        while (table_[i] != kNoState) {
            StateId id = table_[i];
            if (hashes_[id] == h && std::memcmp(state(id), s, words_ * 8) == 0) return {id, false};
            i = (i + 1) & mask;
        }
        StateId id = StateId(hashes_.size());
        data_.insert(data_.end(), s, s + words_);
        hashes_.push_back(h);
        table_[i] = id;
        if (hashes_.size() * 2 > table_.size()) grow();
        return {id, true};
    }

    void clear() {
        data_.clear();
        hashes_.clear();
        std::fill(table_.begin(), table_.end(), kNoState);
    }

private:
    std::uint32_t hash(const std::uint64_t* s) const {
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
    void grow() {
        std::vector<StateId> table(table_.size() * 2, kNoState);
        std::size_t mask = table.size() - 1;
        for (StateId id = 0; id < hashes_.size(); ++id) {
            std::size_t i = hashes_[id] & mask;
            while (table[i] != kNoState)
                i = (i + 1) & mask;
            table[i] = id;
        }
        table_ = std::move(table);
    }

    std::size_t words_;
    std::vector<std::uint64_t> data_;
    std::vector<std::uint32_t> hashes_;
    std::vector<StateId> table_;
};

} // namespace ts::pddl
