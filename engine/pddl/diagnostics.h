// SPDX-License-Identifier: Apache-2.0
#pragma once

// Collects every error of one input file, each with its file:line:col and the context trail
// in force when it was reported ("in domain tiago", "in action pick", "in precondition").

#include <string>
#include <vector>

#include "core/error.h"
#include "pddl/ast.h"

namespace ts::pddl {

class Diagnostics {
public:
    /// At most this many errors are kept; later ones are counted only.
    static constexpr std::size_t kMaxErrors = 200;

    explicit Diagnostics(std::string fileName) : fileName_(std::move(fileName)) {}

    void error(Pos pos, std::string message);
    void add(core::Error error); ///< an error from elsewhere (the lexer); gets the trail

    /// Pushes a context frame for the lifetime of the returned guard.
    class Frame {
    public:
        Frame(Diagnostics& d, std::string frame) : d_(d) {
            d_.context_.push_back(std::move(frame));
        }
        ~Frame() { d_.context_.pop_back(); }
        Frame(const Frame&) = delete;
        Frame& operator=(const Frame&) = delete;

    private:
        Diagnostics& d_;
    };
    [[nodiscard]] Frame frame(std::string text) { return Frame(*this, std::move(text)); }

    [[nodiscard]] bool empty() const { return total_ == 0; }
    [[nodiscard]] std::size_t total() const { return total_; }
    [[nodiscard]] const std::vector<core::Error>& errors() const { return errors_; }
    [[nodiscard]] std::vector<core::Error> take() { return std::move(errors_); }
    [[nodiscard]] const std::string& fileName() const { return fileName_; }
    [[nodiscard]] core::SourceLocation location(Pos pos) const {
        return {fileName_, pos.line, pos.column};
    }

private:
    std::string fileName_;
    std::vector<std::string> context_;
    std::vector<core::Error> errors_;
    std::size_t total_ = 0;
};

/// The first error, its message extended by how many more there are ("... (and 3 more
/// errors)"). Requires a non-empty list.
[[nodiscard]] core::Error summarise(const std::vector<core::Error>& errors);

/// Every error formatted on its own line.
[[nodiscard]] std::string formatAll(const std::vector<core::Error>& errors);

} // namespace ts::pddl
