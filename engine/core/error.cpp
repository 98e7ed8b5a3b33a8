// SPDX-License-Identifier: Apache-2.0
#include "core/error.h"

namespace ts::core {

const char* toString(ErrorCode code) {
    switch (code) {
    case ErrorCode::BadInput: return "bad input";
    case ErrorCode::NotFound: return "not found";
    case ErrorCode::Unsolvable: return "unsolvable";
    case ErrorCode::Limit: return "limit reached";
    case ErrorCode::Cancelled: return "cancelled";
    case ErrorCode::Io: return "i/o error";
    case ErrorCode::Internal: return "internal error";
    }
    return "unknown";
}

std::string SourceLocation::toString() const {
    std::string out = file.empty() ? std::string("<input>") : file;
    if (line > 0) {
        out += ':' + std::to_string(line);
        if (column > 0) out += ':' + std::to_string(column);
    }
    return out;
}

Error& Error::within(std::string frame) {
    context.insert(context.begin(), std::move(frame));
    return *this;
}

std::string Error::format() const {
    std::string out;
    if (location) out += location->toString() + ": ";
    out += "error: " + message;
    if (!context.empty()) {
        out += " (";
        for (std::size_t i = 0; i < context.size(); ++i) {
            if (i) out += ", ";
            out += context[i];
        }
        out += ')';
    }
    return out;
}

Error badInput(std::string message) {
    return {ErrorCode::BadInput, std::move(message)};
}
Error badInput(std::string message, SourceLocation location) {
    return {ErrorCode::BadInput, std::move(message), std::move(location)};
}
Error notFound(std::string message) {
    return {ErrorCode::NotFound, std::move(message)};
}
Error ioError(std::string message) {
    return {ErrorCode::Io, std::move(message)};
}
Error internalError(std::string message) {
    return {ErrorCode::Internal, std::move(message)};
}

} // namespace ts::core
