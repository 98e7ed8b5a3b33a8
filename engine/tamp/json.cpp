// SPDX-License-Identifier: Apache-2.0
#include "tamp/json.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace ts::tamp {
namespace {

const Json& nullJson() {
    static const Json n;
    return n;
}

void appendNumber(std::string& out, double d) {
    if (!std::isfinite(d)) {
        out += "null"; // JSON has no inf/nan
        return;
    }
    if (d == std::floor(d) && std::fabs(d) < 9.007199254740992e15) {
        out += std::to_string(static_cast<std::int64_t>(d));
        return;
    }
    char buf[32];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, d); // shortest round-trip form
    if (ec != std::errc()) {
        std::snprintf(buf, sizeof buf, "%.17g", d);
        out += buf;
        return;
    }
    out.append(buf, end);
}

void newline(std::string& out, int indent, int depth) {
    if (indent < 0) return;
    out += '\n';
    out.append(static_cast<std::size_t>(indent * depth), ' ');
}

class Parser {
public:
    Parser(std::string_view text, const std::string& file) : text_(text), file_(file) {}

    core::Result<Json> document() {
        skipSpace();
        auto v = value(0);
        if (!v) return v;
        skipSpace();
        if (pos_ != text_.size()) return error("unexpected text after the JSON value");
        return v;
    }

private:
    static constexpr int kMaxDepth = 512;
    std::string_view text_;
    const std::string& file_;
    std::size_t pos_ = 0;

    std::unexpected<core::Error> error(const std::string& what) const {
        int line = 1, col = 1;
        for (std::size_t i = 0; i < pos_ && i < text_.size(); ++i) {
            if (text_[i] == '\n') {
                ++line;
                col = 1;
            } else {
                ++col;
            }
        }
        return core::fail(core::badInput(what, core::SourceLocation{file_, line, col}));
    }

    void skipSpace() {
        while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' ||
                                       text_[pos_] == '\n' || text_[pos_] == '\r'))
            ++pos_;
    }

    bool literal(std::string_view word) {
        if (text_.substr(pos_, word.size()) != word) return false;
        pos_ += word.size();
        return true;
    }

    core::Result<Json> value(int depth) {
        if (depth > kMaxDepth) return error("JSON nested too deeply");
        if (pos_ >= text_.size()) return error("expected a JSON value, found the end of input");
        char c = text_[pos_];
        if (c == '{') return object(depth);
        if (c == '[') return array(depth);
        if (c == '"') {
            auto s = string();
            if (!s) return std::unexpected(s.error());
            return Json(std::move(*s));
        }
        if (c == 't' && literal("true")) return Json(true);
        if (c == 'f' && literal("false")) return Json(false);
        if (c == 'n' && literal("null")) return Json();
        if (c == '-' || (c >= '0' && c <= '9')) return number();
        return error(std::string("unexpected character '") + c + "'");
    }

    core::Result<Json> number() {
        std::size_t start = pos_;
        if (text_[pos_] == '-') ++pos_;
        auto digits = [&] {
            std::size_t s = pos_;
            while (pos_ < text_.size() && text_[pos_] >= '0' && text_[pos_] <= '9')
                ++pos_;
            return pos_ - s;
        };
        if (digits() == 0) return error("malformed number");
        if (pos_ < text_.size() && text_[pos_] == '.') {
            ++pos_;
            if (digits() == 0) return error("malformed number: digits expected after '.'");
        }
        if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
            ++pos_;
            if (pos_ < text_.size() && (text_[pos_] == '+' || text_[pos_] == '-')) ++pos_;
            if (digits() == 0) return error("malformed number: exponent digits expected");
        }
        double d = 0;
        auto [ptr, ec] = std::from_chars(text_.data() + start, text_.data() + pos_, d);
        if (ec == std::errc::result_out_of_range) {
            pos_ = start;
            return error("number out of range");
        }
        if (ec != std::errc() || ptr != text_.data() + pos_) {
            pos_ = start;
            return error("malformed number");
        }
        return Json(d);
    }

    static void appendUtf8(std::string& out, std::uint32_t cp) {
        if (cp < 0x80) {
            out += static_cast<char>(cp);
        } else if (cp < 0x800) {
            out += static_cast<char>(0xC0 | (cp >> 6));
            out += static_cast<char>(0x80 | (cp & 0x3F));
        } else if (cp < 0x10000) {
            out += static_cast<char>(0xE0 | (cp >> 12));
            out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (cp & 0x3F));
        } else {
            out += static_cast<char>(0xF0 | (cp >> 18));
            out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
            out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (cp & 0x3F));
        }
    }

    bool hex4(std::uint32_t& v) {
        if (pos_ + 4 > text_.size()) return false;
        v = 0;
        for (int i = 0; i < 4; ++i) {
            char h = text_[pos_++];
            v <<= 4;
            if (h >= '0' && h <= '9')
                v |= static_cast<std::uint32_t>(h - '0');
            else if (h >= 'a' && h <= 'f')
                v |= static_cast<std::uint32_t>(h - 'a' + 10);
            else if (h >= 'A' && h <= 'F')
                v |= static_cast<std::uint32_t>(h - 'A' + 10);
            else
                return false;
        }
        return true;
    }

    core::Result<std::string> string() {
        ++pos_; // opening quote
        std::string out;
        while (true) {
            if (pos_ >= text_.size()) return error("unterminated string");
            char c = text_[pos_++];
            if (c == '"') return out;
            if (static_cast<unsigned char>(c) < 0x20) {
                --pos_;
                return error("control character inside a string");
            }
            if (c != '\\') {
                out += c;
                continue;
            }
            if (pos_ >= text_.size()) return error("unterminated escape");
            char e = text_[pos_++];
            switch (e) {
            case '"': out += '"'; break;
            case '\\': out += '\\'; break;
            case '/': out += '/'; break;
            case 'b': out += '\b'; break;
            case 'f': out += '\f'; break;
            case 'n': out += '\n'; break;
            case 'r': out += '\r'; break;
            case 't': out += '\t'; break;
            case 'u': {
                std::uint32_t cp = 0;
                if (!hex4(cp)) return error("malformed \\u escape");
                if (cp >= 0xD800 && cp < 0xDC00) {
                    std::uint32_t lo = 0;
                    if (!literal("\\u") || !hex4(lo) || lo < 0xDC00 || lo >= 0xE000)
                        return error("unpaired UTF-16 surrogate in \\u escape");
                    cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
                } else if (cp >= 0xDC00 && cp < 0xE000) {
                    return error("unpaired UTF-16 surrogate in \\u escape");
                }
                appendUtf8(out, cp);
                break;
            }
            default: --pos_; return error(std::string("unknown escape '\\") + e + "'");
            }
        }
    }

    core::Result<Json> array(int depth) {
        ++pos_;
        Json::Array items;
        skipSpace();
        if (pos_ < text_.size() && text_[pos_] == ']') {
            ++pos_;
            return Json(std::move(items));
        }
        while (true) {
            skipSpace();
            auto v = value(depth + 1);
            if (!v) return v;
            items.push_back(std::move(*v));
            skipSpace();
            if (pos_ >= text_.size()) return error("unterminated array: expected ',' or ']'");
            char c = text_[pos_++];
            if (c == ']') return Json(std::move(items));
            if (c != ',') {
                --pos_;
                return error("expected ',' or ']' in array");
            }
        }
    }

    core::Result<Json> object(int depth) {
        ++pos_;
        Json::Object members;
        skipSpace();
        if (pos_ < text_.size() && text_[pos_] == '}') {
            ++pos_;
            return Json(std::move(members));
        }
        while (true) {
            skipSpace();
            if (pos_ >= text_.size() || text_[pos_] != '"')
                return error("expected a quoted member name in object");
            auto key = string();
            if (!key) return std::unexpected(key.error());
            skipSpace();
            if (pos_ >= text_.size() || text_[pos_] != ':')
                return error("expected ':' after member name");
            ++pos_;
            skipSpace();
            auto v = value(depth + 1);
            if (!v) return v;
            members.emplace_back(std::move(*key), std::move(*v));
            skipSpace();
            if (pos_ >= text_.size()) return error("unterminated object: expected ',' or '}'");
            char c = text_[pos_++];
            if (c == '}') return Json(std::move(members));
            if (c != ',') {
                --pos_;
                return error("expected ',' or '}' in object");
            }
        }
    }
};

} // namespace

bool Json::asBool(bool fallback) const {
    if (auto* b = std::get_if<bool>(&value_)) return *b;
    return fallback;
}
double Json::asNumber(double fallback) const {
    if (auto* d = std::get_if<double>(&value_)) return *d;
    return fallback;
}
std::int64_t Json::asInt(std::int64_t fallback) const {
    if (auto* d = std::get_if<double>(&value_)) {
        if (std::isfinite(*d) && std::fabs(*d) < 9.2e18) return static_cast<std::int64_t>(*d);
    }
    return fallback;
}
std::string Json::asString(const std::string& fallback) const {
    if (auto* s = std::get_if<std::string>(&value_)) return *s;
    return fallback;
}
const Json::Array& Json::items() const {
    static const Array empty;
    if (auto* a = std::get_if<Array>(&value_)) return *a;
    return empty;
}
const Json::Object& Json::members() const {
    static const Object empty;
    if (auto* o = std::get_if<Object>(&value_)) return *o;
    return empty;
}
const Json& Json::operator[](std::string_view key) const {
    for (const auto& [k, v] : members())
        if (k == key) return v;
    return nullJson();
}
bool Json::contains(std::string_view key) const {
    for (const auto& m : members())
        if (m.first == key) return true;
    return false;
}
Json& Json::push(Json v) {
    if (isNull()) value_ = Array{};
    if (auto* a = std::get_if<Array>(&value_)) a->push_back(std::move(v));
    return *this;
}
Json& Json::set(std::string key, Json v) {
    if (isNull()) value_ = Object{};
    if (auto* o = std::get_if<Object>(&value_)) {
        for (auto& m : *o)
            if (m.first == key) {
                m.second = std::move(v);
                return *this;
            }
        o->emplace_back(std::move(key), std::move(v));
    }
    return *this;
}

void appendJsonString(std::string& out, std::string_view s) {
    out += '"';
    for (char c : s) {
        switch (c) {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\n': out += "\\n"; break;
        case '\r': out += "\\r"; break;
        case '\t': out += "\\t"; break;
        case '\b': out += "\\b"; break;
        case '\f': out += "\\f"; break;
        default:
            if (static_cast<unsigned char>(c) < 0x20) {
                char buf[8];
                std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
                out += buf;
            } else {
                out += c;
            }
        }
    }
    out += '"';
}

void Json::dumpTo(std::string& out, int indent, int depth) const {
    if (isNull()) {
        out += "null";
    } else if (auto* b = std::get_if<bool>(&value_)) {
        out += *b ? "true" : "false";
    } else if (auto* d = std::get_if<double>(&value_)) {
        appendNumber(out, *d);
    } else if (auto* s = std::get_if<std::string>(&value_)) {
        appendJsonString(out, *s);
    } else if (auto* a = std::get_if<Array>(&value_)) {
        if (a->empty()) {
            out += "[]";
            return;
        }
        // Arrays of plain numbers stay on one line: trajectories stay readable.
        bool flat = true;
        for (const auto& v : *a)
            flat = flat && (v.isNumber() || v.isBool() || v.isNull());
        out += '[';
        for (std::size_t i = 0; i < a->size(); ++i) {
            if (i) out += flat && indent >= 0 ? ", " : ",";
            if (!flat) newline(out, indent, depth + 1);
            (*a)[i].dumpTo(out, indent, depth + 1);
        }
        if (!flat) newline(out, indent, depth);
        out += ']';
    } else if (auto* o = std::get_if<Object>(&value_)) {
        if (o->empty()) {
            out += "{}";
            return;
        }
        out += '{';
        for (std::size_t i = 0; i < o->size(); ++i) {
            if (i) out += ',';
            newline(out, indent, depth + 1);
            appendJsonString(out, (*o)[i].first);
            out += indent >= 0 ? ": " : ":";
            (*o)[i].second.dumpTo(out, indent, depth + 1);
        }
        newline(out, indent, depth);
        out += '}';
    }
}

std::string Json::dump(int indent) const {
    std::string out;
    dumpTo(out, indent, 0);
    return out;
}

core::Result<Json> Json::parse(std::string_view text, const std::string& fileName) {
    return Parser(text, fileName).document();
}

} // namespace ts::tamp
