// SPDX-License-Identifier: Apache-2.0
#include "core/xml_syntax.h"

#include <cstddef>
#include <vector>

namespace ts::core {

namespace {

bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

// Name characters as XML allows them, with every non-ASCII byte accepted (UTF-8 names).
bool isNameStart(char c) {
    const auto u = static_cast<unsigned char>(c);
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == ':' || u >= 0x80;
}

bool isNameChar(char c) {
    return isNameStart(c) || (c >= '0' && c <= '9') || c == '-' || c == '.';
}

/// Printable form of one character for a message.
std::string shown(char c) {
    if (c == '\n') return "a line break";
    if (c == '\t') return "a tab";
    return std::string("'") + c + "'";
}

class Scanner {
public:
    explicit Scanner(std::string_view text) : t_(text) {}

    std::optional<XmlSyntaxIssue> run() {
        if (t_.substr(0, 3) == "\xEF\xBB\xBF") i_ = 3;
        bool sawElement = false;
        while (i_ < t_.size()) {
            if (t_[i_] != '<') {
                ++i_;
                continue;
            }
            const std::size_t open = i_;
            if (starts("<!--")) {
                if (!skipPast("-->", 4))
                    return at(open, "a comment opened here is never closed with -->");
            } else if (starts("<![CDATA[")) {
                if (!skipPast("]]>", 9))
                    return at(open, "a CDATA section opened here is never closed with ]]>");
            } else if (starts("<!")) {
                if (!skipDeclaration())
                    return at(open, "a <! declaration opened here is never closed with >");
            } else if (starts("<?")) {
                if (!skipPast("?>", 2))
                    return at(open,
                              "a <? processing instruction opened here is never closed with ?>");
            } else if (starts("</")) {
                if (auto issue = endTag()) return issue;
            } else {
                if (auto issue = startTag()) return issue;
                sawElement = true;
            }
        }
        if (!open_.empty()) {
            const Open& o = open_.back();
            return at(o.pos, "<" + o.name + "> is never closed: </" + o.name +
                                 "> is missing before the end of the file");
        }
        if (!sawElement) return at(i_, "the file holds no XML element");
        return std::nullopt;
    }

private:
    struct Open {
        std::string name;
        std::size_t pos;
    };

    bool starts(std::string_view s) const { return t_.substr(i_, s.size()) == s; }

    bool skipPast(std::string_view end, std::size_t from) {
        const std::size_t e = t_.find(end, i_ + from);
        if (e == std::string_view::npos) return false;
        i_ = e + end.size();
        return true;
    }

    bool skipDeclaration() {
        int depth = 0;
        for (std::size_t j = i_ + 2; j < t_.size(); ++j) {
            if (t_[j] == '[') ++depth;
            if (t_[j] == ']') --depth;
            if (t_[j] == '>' && depth <= 0) {
                i_ = j + 1;
                return true;
            }
        }
        return false;
    }

    std::string name() {
        const std::size_t b = i_;
        while (i_ < t_.size() && isNameChar(t_[i_]))
            ++i_;
        return std::string(t_.substr(b, i_ - b));
    }

    void skipSpace() {
        while (i_ < t_.size() && isSpace(t_[i_]))
            ++i_;
    }

    std::optional<XmlSyntaxIssue> endTag() {
        const std::size_t open = i_;
        i_ += 2;
        if (i_ >= t_.size() || !isNameStart(t_[i_]))
            return at(i_, "'</' must be followed by the name of the element it closes");
        const std::string n = name();
        skipSpace();
        if (i_ >= t_.size()) return at(open, "</" + n + " is never closed with >");
        if (t_[i_] != '>')
            return at(i_, "unexpected " + shown(t_[i_]) + " in </" + n + ">: expected >");
        ++i_;
        if (open_.empty()) return at(open, "</" + n + "> closes an element that was never opened");
        const Open& o = open_.back();
        if (o.name != n) {
            const auto [l, c] = lineColumn(o.pos);
            return at(open, "</" + n + "> does not match <" + o.name + "> opened at line " +
                                std::to_string(l) + ", column " + std::to_string(c));
        }
        open_.pop_back();
        return std::nullopt;
    }

    std::optional<XmlSyntaxIssue> startTag() {
        const std::size_t open = i_;
        ++i_;
        if (i_ >= t_.size() || !isNameStart(t_[i_]))
            return at(i_, i_ < t_.size() ? "'<' must start a tag: " + shown(t_[i_]) +
                                               " cannot follow it (write &lt; for a '<' in text)"
                                         : std::string("the file ends inside a tag"));
        const std::string n = name();
        std::vector<std::string> seen;
        while (true) {
            const bool spaced = i_ < t_.size() && isSpace(t_[i_]);
            skipSpace();
            if (i_ >= t_.size()) return at(open, "<" + n + " is never closed with >");
            const char c = t_[i_];
            if (c == '>') {
                ++i_;
                open_.push_back({n, open});
                return std::nullopt;
            }
            if (c == '/') {
                if (i_ + 1 < t_.size() && t_[i_ + 1] == '>') {
                    i_ += 2;
                    return std::nullopt;
                }
                return at(i_, "'/' in <" + n + "> must be followed by '>'");
            }
            if (!isNameStart(c))
                return at(i_, "unexpected " + shown(c) + " in <" + n +
                                  ">: expected an attribute name, '>' or '/>'");
            if (!spaced) return at(i_, "attributes of <" + n + "> must be separated by a space");
            const std::size_t attrPos = i_;
            const std::string a = name();
            for (const auto& s : seen)
                if (s == a)
                    return at(attrPos, "attribute '" + a + "' appears twice in <" + n + ">");
            seen.push_back(a);
            skipSpace();
            if (i_ >= t_.size() || t_[i_] != '=')
                return at(i_ < t_.size() ? i_ : attrPos,
                          "attribute '" + a + "' of <" + n + "> has no value: expected =\"…\"");
            ++i_;
            skipSpace();
            if (i_ >= t_.size() || (t_[i_] != '"' && t_[i_] != '\''))
                return at(i_ < t_.size() ? i_ : attrPos,
                          "the value of attribute '" + a + "' of <" + n + "> must be in quotes");
            const char quote = t_[i_];
            const std::size_t valuePos = i_;
            ++i_;
            while (i_ < t_.size() && t_[i_] != quote) {
                if (t_[i_] == '<')
                    return at(valuePos, "the value of attribute '" + a + "' of <" + n +
                                            "> contains '<' (or its closing quote is missing)");
                ++i_;
            }
            if (i_ >= t_.size())
                return at(valuePos,
                          "the value of attribute '" + a + "' of <" + n + "> has no closing quote");
            ++i_;
        }
    }

    std::pair<int, int> lineColumn(std::size_t pos) const {
        int line = 1, column = 1;
        for (std::size_t j = 0; j < pos && j < t_.size(); ++j) {
            if (t_[j] == '\n') {
                ++line;
                column = 1;
            } else if ((static_cast<unsigned char>(t_[j]) & 0xC0) != 0x80) {
                ++column; // count code points, not UTF-8 continuation bytes
            }
        }
        return {line, column};
    }

    XmlSyntaxIssue at(std::size_t pos, std::string message) const {
        const auto [l, c] = lineColumn(pos);
        return {l, c, std::move(message)};
    }

    std::string_view t_;
    std::size_t i_ = 0;
    std::vector<Open> open_;
};

} // namespace

std::optional<XmlSyntaxIssue> findXmlSyntaxIssue(std::string_view text) {
    return Scanner(text).run();
}

} // namespace ts::core
