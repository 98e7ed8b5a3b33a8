// SPDX-License-Identifier: Apache-2.0
#include "pddl/state_registry.h"

#include <algorithm>
#include <bit>
#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace ts::pddl {

namespace {
constexpr std::size_t kHugePage = std::size_t(2) << 20;
} // namespace

PageBuffer::PageBuffer(std::size_t bytes) : bytes_(bytes) {
    if (bytes == 0) return;
#if defined(__linux__)
    if (bytes >= 2 * kHugePage) {
        const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
        void* p =
            mmap(nullptr, rounded, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (p == MAP_FAILED) throw std::bad_alloc();
        madvise(p, rounded, MADV_HUGEPAGE); // a hint: without huge pages it works the same
        data_ = p;
        bytes_ = rounded;
        mapped_ = true;
        return;
    }
#endif
    data_ = std::calloc(bytes, 1);
    if (!data_) throw std::bad_alloc();
}

PageBuffer::~PageBuffer() {
    if (!data_) return;
#if defined(__linux__)
    if (mapped_) {
        munmap(data_, bytes_);
        return;
    }
#endif
    std::free(data_);
}

void StateRegistry::allocateTable(std::size_t entries) {
    tableBuffer_ = PageBuffer(entries * 4);
    table_ = static_cast<std::uint32_t*>(tableBuffer_.data());
    mask_ = entries - 1;
    // At most 3/4 entries states, so id + 1 < entries fits in log2(entries) bits.
    const int bits = std::countr_zero(entries);
    idMask_ = bits >= 32 ? ~std::uint32_t(0) : (std::uint32_t(1) << bits) - 1;
}

// The entries keep only part of the hash: the new table is rebuilt from the states, in id
// order (sequential reads).
void StateRegistry::grow() {
    const std::size_t entries = (mask_ + 1) * 2;
    tableBuffer_ = PageBuffer();
    allocateTable(entries);
    constexpr std::size_t kBatch = 16; // hashes first, then the slots: the misses overlap
    std::uint32_t hashes[kBatch];
    for (std::size_t begin = 0; begin < size_; begin += kBatch) {
        const std::size_t n = std::min(kBatch, size_ - begin);
        for (std::size_t k = 0; k < n; ++k) {
            hashes[k] = hash(state(StateId(begin + k)));
            prefetch(hashes[k]);
        }
        for (std::size_t k = 0; k < n; ++k) {
            const std::uint32_t h = hashes[k];
            std::size_t i = h & mask_;
            while (table_[i] != 0)
                i = (i + 1) & mask_;
            table_[i] = (h & ~idMask_) | std::uint32_t(begin + k + 1);
        }
    }
}

void StateRegistry::addChunk() {
    const std::size_t bytes = (std::size_t(1) << kChunkBits) * words_ * 8;
    if (blocks_.empty() || blockUsed_ + bytes > blocks_.back().bytes()) {
        std::size_t next =
            blocks_.empty() ? bytes : std::min<std::size_t>(blocks_.back().bytes() * 2, 64u << 20);
        next = std::max(next, bytes);
        blocks_.emplace_back(next);
        stateBytes_ += blocks_.back().bytes();
        blockUsed_ = 0;
    }
    chunks_.push_back(
        reinterpret_cast<std::uint64_t*>(static_cast<char*>(blocks_.back().data()) + blockUsed_));
    blockUsed_ += bytes;
}

} // namespace ts::pddl
