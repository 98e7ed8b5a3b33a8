// SPDX-License-Identifier: Apache-2.0
#include "core/log.h"

#include <cstdio>
#include <mutex>

namespace ts::core {

const char* toString(LogLevel level) {
    switch (level) {
    case LogLevel::Debug: return "debug";
    case LogLevel::Info: return "info";
    case LogLevel::Warning: return "warning";
    case LogLevel::Error: return "error";
    }
    return "log";
}

LogSink LogSink::stderrSink(LogLevel minLevel) {
    return LogSink(
        [](LogLevel level, std::string_view message) {
            static std::mutex mutex;
            std::lock_guard lock(mutex);
            std::fprintf(stderr, "%s: %.*s\n", toString(level), static_cast<int>(message.size()),
                         message.data());
        },
        minLevel);
}

} // namespace ts::core
