// SPDX-License-Identifier: Apache-2.0
#include "pddl/lexer.h"

#include <cctype>
#include <optional>

namespace ts::pddl {
namespace {

bool isNameChar(unsigned char c) {
    if (std::isalnum(c)) return true;
    switch (c) {
    case '-':
    case '_':
    case '?':
    case ':':
    case '=':
    case '.':
    case '<':
    case '>':
    case '*':
    case '/':
    case '+':
    case '!':
    case '@':
    case '#':
    case '$':
    case '%':
    case '&':
    case '^':
    case '~':
    case '[':
    case ']':
    case '{':
    case '}':
    case '\'':
    case '|':
    case ',': return true;
    default: return false;
    }
}

core::Error errorAt(const std::string& file, Pos pos, std::string message) {
    return core::badInput(std::move(message), core::SourceLocation{file, pos.line, pos.column});
}

} // namespace

core::Result<std::vector<Token>> tokenize(std::string_view text, const std::string& fileName) {
    std::vector<Token> tokens;
    int line = 1;
    int column = 1;
    std::size_t i = 0;
    while (i < text.size()) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c == '\n') {
            ++line;
            column = 1;
            ++i;
            continue;
        }
        if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
            ++column;
            ++i;
            continue;
        }
        if (c == ';') {
            while (i < text.size() && text[i] != '\n')
                ++i;
            continue;
        }
        const Pos pos{line, column};
        if (c == '(' || c == ')') {
            tokens.push_back({c == '(' ? Token::Kind::LParen : Token::Kind::RParen, {}, pos});
            ++i;
            ++column;
            continue;
        }
        if (!isNameChar(c)) {
            std::string shown = (c >= 32 && c < 127) ? std::string("'") + char(c) + "'"
                                                     : "byte " + std::to_string(int(c));
            return core::fail(errorAt(fileName, pos, "unexpected character " + shown));
        }
        Token token{Token::Kind::Name, {}, pos};
        // '?' starts a variable even without a space before it: "(aircraft?a)".
        while (i < text.size() && isNameChar(static_cast<unsigned char>(text[i])) &&
               !(text[i] == '?' && !token.text.empty())) {
            token.text += char(std::tolower(static_cast<unsigned char>(text[i])));
            ++i;
            ++column;
        }
        tokens.push_back(std::move(token));
    }
    tokens.push_back({Token::Kind::End, {}, Pos{line, column}});
    return tokens;
}

core::Result<SExpr> readSExpr(std::string_view text, const std::string& fileName) {
    auto tokens = tokenize(text, fileName);
    if (!tokens) return core::fail(tokens.error());
    const auto& toks = *tokens;
    if (toks.front().kind == Token::Kind::End)
        return core::fail(errorAt(fileName, toks.front().pos, "empty file: expected '(define'"));
    if (toks.front().kind != Token::Kind::LParen)
        return core::fail(errorAt(fileName, toks.front().pos, "expected '(' at start of file"));

    // Iterative reader: a stack of open lists. For the message on a missing ')', each open
    // list remembers the indentation of the line it opened on; the first list that goes on
    // with an item starting a line no deeper than that (":effect" under "(and" opened in the
    // middle of a line) is where a ')' was probably forgotten, even though a later ')' closed
    // it and only the outermost list is left open at the end.
    std::vector<SExpr> stack;
    std::vector<int> openIndent;
    SExpr result;
    bool done = false;
    int line = 0, indent = 0;
    struct Suspect {
        Pos list, item;
        std::string head, itemText;
    };
    std::optional<Suspect> suspect;
    auto head = [](const SExpr& list) {
        return !list.items.empty() && list.items[0].isName() ? "'(" + list.items[0].name + "'"
                                                              : std::string("'('");
    };
    std::size_t i = 0;
    for (; i < toks.size(); ++i) {
        const Token& t = toks[i];
        if (t.kind == Token::Kind::End) break;
        if (done)
            return core::fail(
                errorAt(fileName, t.pos, "unexpected text after the end of the definition"));
        const bool startsLine = t.pos.line != line;
        if (startsLine) {
            line = t.pos.line;
            indent = t.pos.column;
        }
        if (!suspect && startsLine && t.kind != Token::Kind::RParen && stack.size() >= 2) {
            const SExpr& list = stack.back();
            const bool listStartsLine = list.pos.column == openIndent.back();
            if (t.pos.column <= openIndent.back() &&
                (!listStartsLine || t.pos.column < list.pos.column))
                suspect = Suspect{list.pos, t.pos, head(list),
                                  t.kind == Token::Kind::Name ? "'" + t.text + "'" : "a list"};
        }
        if (t.kind == Token::Kind::LParen) {
            if (int(stack.size()) >= kMaxNesting)
                return core::fail(errorAt(fileName, t.pos, "lists nested too deeply"));
            SExpr list;
            list.isList = true;
            list.pos = t.pos;
            stack.push_back(std::move(list));
            openIndent.push_back(indent);
        } else if (t.kind == Token::Kind::RParen) {
            if (stack.empty()) return core::fail(errorAt(fileName, t.pos, "unbalanced ')'"));
            SExpr list = std::move(stack.back());
            stack.pop_back();
            openIndent.pop_back();
            list.end = t.pos;
            if (stack.empty()) {
                result = std::move(list);
                done = true;
            } else {
                stack.back().items.push_back(std::move(list));
            }
        } else {
            if (stack.empty()) return core::fail(errorAt(fileName, t.pos, "expected '('"));
            SExpr atom;
            atom.name = t.text;
            atom.pos = t.pos;
            stack.back().items.push_back(std::move(atom));
        }
    }
    if (!done) {
        const Pos end = toks.back().pos;
        const std::string endText =
            "unexpected end of file at " + std::to_string(end.line) + ":" +
            std::to_string(end.column) + ": missing ')' for the list ";
        auto where = [](Pos p) { return std::to_string(p.line) + ":" + std::to_string(p.column); };
        if (suspect)
            return core::fail(errorAt(
                fileName, suspect->list,
                endText + suspect->head + " opened at " + where(suspect->list) +
                    " (it goes on at " + where(suspect->item) + " with " + suspect->itemText +
                    ", indented no deeper than the line that opened it)"));
        if (stack.empty()) return core::fail(errorAt(fileName, end, "unexpected end of file"));
        return core::fail(errorAt(fileName, stack.back().pos,
                                  endText + head(stack.back()) + " opened at " +
                                      where(stack.back().pos)));
    }
    return result;
}

} // namespace ts::pddl
