// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <functional>
#include <string>
#include <string_view>

namespace ts::core {

enum class LogLevel { Debug, Info, Warning, Error };

[[nodiscard]] const char* toString(LogLevel level);

/// Where engine messages go. The engine never prints; it calls the sink it was given.
/// A default-constructed sink drops everything. Thread safety is the receiver's duty.
class LogSink {
public:
    using Fn = std::function<void(LogLevel, std::string_view)>;
    LogSink() = default;
    explicit LogSink(Fn fn, LogLevel minLevel = LogLevel::Info)
        : fn_(std::move(fn)), min_(minLevel) {}

    void log(LogLevel level, std::string_view message) const {
        if (fn_ && level >= min_) fn_(level, message);
    }
    void debug(std::string_view m) const { log(LogLevel::Debug, m); }
    void info(std::string_view m) const { log(LogLevel::Info, m); }
    void warning(std::string_view m) const { log(LogLevel::Warning, m); }
    void error(std::string_view m) const { log(LogLevel::Error, m); }
    [[nodiscard]] explicit operator bool() const { return static_cast<bool>(fn_); }

    /// A sink that writes "level: message" lines to stderr.
    [[nodiscard]] static LogSink stderrSink(LogLevel minLevel = LogLevel::Info);

private:
    Fn fn_;
    LogLevel min_ = LogLevel::Info;
};

} // namespace ts::core
