// SPDX-License-Identifier: Apache-2.0
#pragma once

// The loop's event stream: one Event per step, delivered to a sink on the loop's own
// thread (a GUI worker thread, the CLI main thread). A sink must be cheap and thread-safe
// with respect to whatever it touches (e.g. post to the GUI thread, print a line).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace ts::tamp {

enum class EventKind {
    IterationStarted,
    PlanFound,
    NoPlan,
    ActionStarted,
    ActionSucceeded,
    ActionFailed,
    FactLearned,
    PosesSampled,
    Finished,
};
[[nodiscard]] const char* toString(EventKind kind);

struct Event {
    EventKind kind = EventKind::IterationStarted;
    int iteration = 0;
    double wallTime = 0.0; ///< seconds since the loop started
    /// IterationStarted: ""; PlanFound/NoPlan: the solver; Action*: the plan step;
    /// FactLearned: the fact; PosesSampled: what was sampled; Finished: the status.
    std::string text;
    std::string reason; ///< ActionFailed, NoPlan, Finished: one sentence
    // PlanFound / NoPlan
    double seconds = 0.0;
    std::uint64_t evaluated = 0;
    std::uint64_t generated = 0;
    std::vector<std::string> plan;
    // ActionFailed: colliding ids; PosesSampled: the new position objects
    std::vector<std::string> names;
    int actionIndex = -1; ///< Action*: position in the plan
};

using EventSink = std::function<void(const Event&)>;

/// One line for a log or a progress display.
[[nodiscard]] std::string describe(const Event& event);

} // namespace ts::tamp
