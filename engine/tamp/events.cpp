// SPDX-License-Identifier: Apache-2.0
#include "tamp/events.h"

#include <cstdio>

namespace ts::tamp {

const char* toString(EventKind kind) {
    switch (kind) {
    case EventKind::IterationStarted: return "iteration started";
    case EventKind::PlanFound: return "plan found";
    case EventKind::NoPlan: return "no plan";
    case EventKind::ActionStarted: return "action started";
    case EventKind::ActionSucceeded: return "action succeeded";
    case EventKind::ActionFailed: return "action failed";
    case EventKind::FactLearned: return "fact learned";
    case EventKind::PosesSampled: return "poses sampled";
    case EventKind::Finished: return "finished";
    }
    return "?";
}

std::string describe(const Event& e) {
    char head[64];
    std::snprintf(head, sizeof head, "[%7.2fs] iter %d: ", e.wallTime, e.iteration);
    std::string s = head;
    switch (e.kind) {
    case EventKind::IterationStarted: s += "planning"; break;
    case EventKind::PlanFound: {
        char buf[128];
        std::snprintf(buf, sizeof buf, "%s found a plan of %zu steps in %.2f s (%llu evaluated)",
                      e.text.c_str(), e.plan.size(), e.seconds,
                      static_cast<unsigned long long>(e.evaluated));
        s += buf;
        break;
    }
    case EventKind::NoPlan: {
        char buf[128];
        std::snprintf(buf, sizeof buf, "%s found no plan in %.2f s", e.text.c_str(), e.seconds);
        s += buf;
        break;
    }
    case EventKind::ActionStarted: s += "executing " + e.text; break;
    case EventKind::ActionSucceeded: s += "done " + e.text; break;
    case EventKind::ActionFailed:
        s += "FAILED " + e.text + ": " + e.reason;
        if (!e.names.empty()) {
            s += " [";
            for (std::size_t i = 0; i < e.names.size(); ++i)
                s += (i ? " " : "") + e.names[i];
            s += "]";
        }
        break;
    case EventKind::FactLearned: s += "learned " + e.text; break;
    case EventKind::PosesSampled:
        s += "sampled " + e.text;
        for (const auto& n : e.names)
            s += " " + n;
        if (!e.reason.empty()) s += " (" + e.reason + ")";
        break;
    case EventKind::Finished: s += "finished: " + e.text + " — " + e.reason; break;
    }
    return s;
}

} // namespace ts::tamp
