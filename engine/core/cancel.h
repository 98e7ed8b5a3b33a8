// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <atomic>
#include <chrono>
#include <ctime>
#include <limits>
#include <memory>

namespace ts::core {

/// Read side of a cancellation flag. Cheap to copy; thread-safe; a default-constructed
/// token is never cancelled. Long-running engine code polls cancelled() at least every
/// few milliseconds (the GUI promises cancel within 100 ms).
class CancelToken {
public:
    CancelToken() = default;
    [[nodiscard]] bool cancelled() const { return flag_ && flag_->load(std::memory_order_relaxed); }

private:
    friend class CancelSource;
    explicit CancelToken(std::shared_ptr<std::atomic<bool>> flag) : flag_(std::move(flag)) {}
    std::shared_ptr<std::atomic<bool>> flag_;
};

/// Write side: owned by whoever may cancel (the GUI, a CLI signal handler, a test).
class CancelSource {
public:
    CancelSource() : flag_(std::make_shared<std::atomic<bool>>(false)) {}
    void cancel() { flag_->store(true, std::memory_order_relaxed); }
    void reset() { flag_->store(false, std::memory_order_relaxed); }
    [[nodiscard]] bool cancelled() const { return flag_->load(std::memory_order_relaxed); }
    [[nodiscard]] CancelToken token() const { return CancelToken(flag_); }

private:
    std::shared_ptr<std::atomic<bool>> flag_;
};

/// Seconds of CPU time the calling thread has used.
[[nodiscard]] inline double threadCpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// A deadline plus a cancel token: the one stop condition searches poll. Wall-clock by
/// default; threadCpu() makes one that counts the calling thread's CPU time instead, so a
/// seeded search does the same work on a loaded machine (only that thread may poll it).
class Deadline {
public:
    using Clock = std::chrono::steady_clock;

    /// seconds <= 0 (or NaN) means no time limit. A limit beyond what the clock can
    /// represent (inf, 9e18) saturates to "never" instead of overflowing into the past.
    explicit Deadline(double seconds = 0.0, CancelToken token = {})
        : start_(Clock::now()), end_(saturatedEnd(start_, seconds)), token_(std::move(token)) {}
    /// A budget of the calling thread's CPU time (seconds <= 0 or NaN: none).
    [[nodiscard]] static Deadline threadCpu(double seconds, CancelToken token = {}) {
        Deadline d(0.0, std::move(token));
        d.cpu_ = true;
        d.cpuStart_ = threadCpuSeconds();
        d.cpuBudget_ = seconds > 0.0 ? seconds : std::numeric_limits<double>::infinity();
        return d;
    }
    [[nodiscard]] bool cancelled() const { return token_.cancelled(); }
    [[nodiscard]] bool expired() const {
        if (cpu_) return threadCpuSeconds() - cpuStart_ >= cpuBudget_;
        return Clock::now() >= end_;
    }
    [[nodiscard]] bool stop() const { return cancelled() || expired(); }
    [[nodiscard]] double elapsed() const {
        if (cpu_) return threadCpuSeconds() - cpuStart_;
        return std::chrono::duration<double>(Clock::now() - start_).count();
    }
    [[nodiscard]] const CancelToken& token() const { return token_; }

    /// start + seconds, or time_point::max() when seconds is not a positive number or the
    /// sum does not fit the clock.
    [[nodiscard]] static Clock::time_point saturatedEnd(Clock::time_point start, double seconds) {
        if (!(seconds > 0.0)) return Clock::time_point::max();
        const double room = std::chrono::duration<double>(Clock::time_point::max() - start).count();
        // Compare in double with a margin: the conversion back to ticks rounds.
        if (!(seconds < 0.5 * room)) return Clock::time_point::max();
        return start +
               std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    }

private:
    Clock::time_point start_;
    Clock::time_point end_;
    CancelToken token_;
    bool cpu_ = false;
    double cpuStart_ = 0.0;
    double cpuBudget_ = 0.0;
};

} // namespace ts::core
