#include "manifest/manifest_limits.h"

namespace tamarin {

Status check_manifest_nesting(std::string_view text, const std::string& file) {
    int line = 1, column = 0, depth = 0, key_parts = 1;
    enum class In { code, comment, basic, literal, multi_basic, multi_literal } in = In::code;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        ++column;
        if (c == '\n') {
            ++line;
            column = 0;
            if (in == In::comment || in == In::basic || in == In::literal) in = In::code;
            key_parts = 1;
            continue;
        }
        const auto starts = [&](std::string_view s) { return text.substr(i, s.size()) == s; };
        switch (in) {
        case In::comment: continue;
        case In::basic:
            if (c == '\\') ++i, ++column;
            else if (c == '"') in = In::code;
            continue;
        case In::literal:
            if (c == '\'') in = In::code;
            continue;
        case In::multi_basic:
            if (c == '\\') ++i, ++column;
            else if (starts("\"\"\"")) in = In::code, i += 2, column += 2;
            continue;
        case In::multi_literal:
            if (starts("'''")) in = In::code, i += 2, column += 2;
            continue;
        case In::code: break;
        }
        switch (c) {
        case '#': in = In::comment; break;
        case '"':
            if (starts("\"\"\"")) in = In::multi_basic, i += 2, column += 2;
            else in = In::basic;
            break;
        case '\'':
            if (starts("'''")) in = In::multi_literal, i += 2, column += 2;
            else in = In::literal;
            break;
        case '[':
        case '{':
            key_parts = 1;
            if (++depth > k_max_manifest_nesting)
                return Diagnostic::error(file, line, column,
                                         "arrays and tables nest deeper than " +
                                             std::to_string(k_max_manifest_nesting) + " levels");
            break;
        case ']':
        case '}':
            key_parts = 1;
            if (depth > 0) --depth;
            break;
        case '=':
        case ',': key_parts = 1; break;
        case '.':
            if (++key_parts > k_max_manifest_key_parts)
                return Diagnostic::error(file, line, column,
                                         "a dotted key has more than " + std::to_string(k_max_manifest_key_parts) +
                                             " parts");
            break;
        default: break;
        }
    }
    return ok_status();
}

}  // namespace tamarin
