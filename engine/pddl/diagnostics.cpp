// SPDX-License-Identifier: Apache-2.0
#include "pddl/diagnostics.h"

namespace ts::pddl {

void Diagnostics::error(Pos pos, std::string message) {
    core::Error e = core::badInput(std::move(message), location(pos));
    add(std::move(e));
}

void Diagnostics::add(core::Error e) {
    ++total_;
    if (errors_.size() >= kMaxErrors) return;
    for (auto it = context_.rbegin(); it != context_.rend(); ++it)
        e.within(*it);
    errors_.push_back(std::move(e));
}

core::Error summarise(const std::vector<core::Error>& errors) {
    core::Error first = errors.front();
    if (errors.size() > 1) {
        const std::size_t more = errors.size() - 1;
        first.message +=
            " (and " + std::to_string(more) + " more error" + (more == 1 ? "" : "s") + ")";
    }
    return first;
}

std::string formatAll(const std::vector<core::Error>& errors) {
    std::string out;
    for (const auto& e : errors)
        out += e.format() + '\n';
    return out;
}

} // namespace ts::pddl
