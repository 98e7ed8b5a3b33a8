// SPDX-License-Identifier: Apache-2.0
#pragma once

// Packed search states: one bit per fact, stored contiguously; an open-addressing hash set
// maps a state to its dense id (0, 1, 2, ... in insertion order, so ids are deterministic).
// Large searches touch hundreds of MB at random; the storage here comes from page-aligned
// blocks backed by transparent huge pages where the kernel offers them (madvise), which
// removes most TLB misses of the hash table and the per-state arrays.

#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

namespace ts::pddl {

using StateId = std::uint32_t;
inline constexpr StateId kNoState = 0xffffffffu;

/// Zero-filled memory; blocks of a few MB and more are mapped from the operating system and
/// marked for huge pages.
class PageBuffer {
public:
    PageBuffer() = default;
    explicit PageBuffer(std::size_t bytes);
    PageBuffer(const PageBuffer&) = delete;
    PageBuffer& operator=(const PageBuffer&) = delete;
    PageBuffer(PageBuffer&& other) noexcept { swap(other); }
    PageBuffer& operator=(PageBuffer&& other) noexcept {
        PageBuffer gone(std::move(other));
        swap(gone);
        return *this;
    }
    ~PageBuffer();

    [[nodiscard]] void* data() const { return data_; }
    [[nodiscard]] std::size_t bytes() const { return bytes_; }

private:
    void swap(PageBuffer& other) noexcept {
        std::swap(data_, other.data_);
        std::swap(bytes_, other.bytes_);
        std::swap(mapped_, other.mapped_);
    }
    void* data_ = nullptr;
    std::size_t bytes_ = 0;
    bool mapped_ = false;
};

/// An array that grows in fixed-size chunks (never moved, so references stay valid and
/// growth copies nothing); the chunks come from geometrically growing PageBuffers.
template <class T, unsigned kChunkBits = 14> class ChunkedArray {
public:
    [[nodiscard]] std::size_t size() const { return size_; }
    [[nodiscard]] T& operator[](std::size_t i) { return chunks_[i >> kChunkBits][i & kMask]; }
    [[nodiscard]] const T& operator[](std::size_t i) const {
        return chunks_[i >> kChunkBits][i & kMask];
    }
    void push_back(const T& value) { append() = value; }
    /// Adds an element (zero-filled memory, T must be trivial) and returns it.
    T& append() {
        if ((size_ >> kChunkBits) == chunks_.size()) addChunk();
        T& slot = chunks_[size_ >> kChunkBits][size_ & kMask];
        ++size_;
        return slot;
    }
    /// Bytes reserved.
    [[nodiscard]] std::size_t bytes() const { return reserved_; }

private:
    static constexpr std::size_t kChunk = std::size_t(1) << kChunkBits;
    static constexpr std::size_t kMask = kChunk - 1;
    void addChunk() {
        const std::size_t bytes = kChunk * sizeof(T);
        if (used_ + bytes > (blocks_.empty() ? 0 : blocks_.back().bytes())) {
            // Blocks double up to 64 MB: small arrays stay small, large ones get huge pages.
            std::size_t next = blocks_.empty()
                                   ? bytes
                                   : std::min<std::size_t>(blocks_.back().bytes() * 2, 64u << 20);
            if (next < bytes) next = bytes;
            blocks_.emplace_back(next);
            reserved_ += blocks_.back().bytes();
            used_ = 0;
        }
        chunks_.push_back(reinterpret_cast<T*>(static_cast<char*>(blocks_.back().data()) + used_));
        used_ += bytes;
    }
    std::vector<PageBuffer> blocks_;
    std::vector<T*> chunks_;
    std::size_t size_ = 0, used_ = 0, reserved_ = 0;
};

class StateRegistry {
public:
    explicit StateRegistry(std::size_t words) : words_(words) { allocateTable(1024); }

    [[nodiscard]] std::size_t words() const { return words_; }
    [[nodiscard]] std::size_t size() const { return size_; }
    /// Stays valid while the registry lives: states are stored in fixed-size chunks, never
    /// moved.
    [[nodiscard]] const std::uint64_t* state(StateId id) const {
        return chunks_[id >> kChunkBits] + std::size_t(id & kChunkMask) * words_;
    }
    /// Bytes held by the registry (states and table).
    [[nodiscard]] std::size_t bytes() const { return stateBytes_ + (mask_ + 1) * 4; }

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
    void prefetch(std::uint32_t h) const { __builtin_prefetch(table_ + (h & mask_)); }
    /// The id stored first in the hash's probe sequence with a matching hash tag, if any (a
    /// cheap guess of the state's id, for prefetching what the caller keeps per state).
    [[nodiscard]] StateId guess(std::uint32_t h) const {
        const std::uint32_t entry = table_[h & mask_];
        if (entry == 0 || (entry & ~idMask_) != (h & ~idMask_)) return kNoState;
        return (entry & idMask_) - 1;
    }
    void prefetchState(StateId id) const { __builtin_prefetch(state(id)); }

    /// insert() with the state's hash already computed.
    std::pair<StateId, bool> insert(const std::uint64_t* s, std::uint32_t h) {
        // An entry is 0 when empty, else id + 1 in the low bits (as many as the table has
        // slots) under the hash's remaining high bits as a tag: most mismatches are decided
        // without the state.
        const std::uint32_t tag = h & ~idMask_;
        std::size_t i = h & mask_;
        while (table_[i] != 0) {
            const std::uint32_t entry = table_[i];
            if ((entry & ~idMask_) == tag) {
                const StateId id = (entry & idMask_) - 1;
                if (equal(state(id), s)) return {id, false};
            }
            i = (i + 1) & mask_;
        }
        const auto id = StateId(size_);
        if (chunks_.size() <= (id >> kChunkBits)) addChunk();
        std::memcpy(chunks_[id >> kChunkBits] + std::size_t(id & kChunkMask) * words_, s,
                    words_ * 8);
        ++size_;
        table_[i] = tag | (id + 1);
        if (size_ * 4 > (mask_ + 1) * 3) grow(); // load at most 3/4
        return {id, true};
    }

    void clear() {
        size_ = 0;
        std::memset(table_, 0, (mask_ + 1) * 4);
    }

private:
    static constexpr unsigned kChunkBits = 12;
    static constexpr StateId kChunkMask = (StateId(1) << kChunkBits) - 1;

    bool equal(const std::uint64_t* a, const std::uint64_t* b) const {
        for (std::size_t w = 0; w < words_; ++w)
            if (a[w] != b[w]) return false;
        return true;
    }
    void allocateTable(std::size_t entries);
    void grow();
    void addChunk();

    std::size_t words_;
    std::size_t size_ = 0;
    std::vector<std::uint64_t*> chunks_;
    std::vector<PageBuffer> blocks_; ///< chunk storage, doubling up to 64 MB
    std::size_t blockUsed_ = 0, stateBytes_ = 0;
    PageBuffer tableBuffer_;
    std::uint32_t* table_ = nullptr;
    std::size_t mask_ = 0;
    std::uint32_t idMask_ = 0; ///< the low bits of an entry that hold id + 1
};

} // namespace ts::pddl
