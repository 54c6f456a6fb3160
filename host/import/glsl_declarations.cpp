#include "import/glsl_declarations.h"

#include <cctype>
#include <charconv>

namespace tamarin::import {

namespace {

struct Token {
    std::string text;
    int line = 0;
};

bool is_identifier_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Identifiers, numbers and single punctuation characters; comments dropped; a preprocessor
// line becomes one token "#..." so declarations inside #if branches are still seen.
std::vector<Token> tokenize(const std::string& source) {
    std::vector<Token> tokens;
    int line = 1;
    bool line_start = true;
    for (std::size_t i = 0; i < source.size();) {
        char c = source[i];
        if (c == '\n') {
            ++line;
            line_start = true;
            ++i;
        } else if (std::isspace(static_cast<unsigned char>(c))) {
            ++i;
        } else if (c == '/' && i + 1 < source.size() && source[i + 1] == '/') {
            while (i < source.size() && source[i] != '\n') ++i;
        } else if (c == '/' && i + 1 < source.size() && source[i + 1] == '*') {
            i += 2;
            while (i + 1 < source.size() && !(source[i] == '*' && source[i + 1] == '/')) {
                if (source[i] == '\n') ++line;
                ++i;
            }
            i += 2;
        } else if (c == '#' && line_start) {
            std::size_t end = i;
            while (end < source.size() && source[end] != '\n') ++end;
            tokens.push_back({source.substr(i, end - i), line});
            i = end;
        } else if (is_identifier_char(c)) {
            std::size_t end = i;
            while (end < source.size() && is_identifier_char(source[end])) ++end;
            tokens.push_back({source.substr(i, end - i), line});
            i = end;
            line_start = false;
        } else {
            tokens.push_back({std::string(1, c), line});
            ++i;
            line_start = false;
        }
    }
    return tokens;
}

bool is_qualifier(const std::string& word) {
    for (const char* q : {"lowp", "mediump", "highp", "flat", "smooth", "noperspective", "centroid", "invariant",
                          "const", "layout"})
        if (word == q) return true;
    return false;
}

bool is_digits(const std::string& text) {
    for (char c : text)
        if (!std::isdigit(static_cast<unsigned char>(c))) return false;
    return !text.empty();
}

}  // namespace

int first_int_literal_in_arithmetic(const std::string& source) {
    auto tokens = tokenize(source);
    auto text = [&](std::size_t k) -> const std::string& {
        static const std::string none;
        return k < tokens.size() ? tokens[k].text : none;
    };
    auto is_binary = [](const std::string& t) { return t == "*" || t == "/" || t == "<" || t == ">"; };
    auto is_comparison_start = [](const std::string& t) { return t == "<" || t == ">" || t == "=" || t == "!"; };
    auto ends_operand = [](const std::string& t) {
        return !t.empty() && (is_identifier_char(t.back()) || t == ")" || t == "]");
    };
    for (std::size_t i = 0; i < tokens.size(); ++i) {
        // "5" alone: not "5.0" or ".5" (the tokenizer splits at the dot), not "5u" or "1e3".
        if (!is_digits(tokens[i].text) || text(i + 1) == "." || (i > 0 && text(i - 1) == ".")) continue;
        bool operand = false;
        if (i > 0) {
            const std::string& op = text(i - 1);
            const std::string& prior = i > 1 ? text(i - 2) : text(tokens.size());
            operand = is_binary(op) || (op == "=" && is_comparison_start(prior)) ||
                      ((op == "+" || op == "-") && prior != op && ends_operand(prior));  // not a sign, "++" or "--"
        }
        const std::string& next = text(i + 1);
        operand = operand || is_binary(next) || ((next == "+" || next == "-") && text(i + 2) != next) ||
                  ((next == "=" || next == "!") && text(i + 2) == "=");
        if (operand) return tokens[i].line;
    }
    return 0;
}

GlslDeclarations scan_glsl_declarations(const std::string& source, bool vertex_stage) {
    GlslDeclarations out;
    auto tokens = tokenize(source);
    int depth = 0;   // braces: declarations at file scope only
    int parens = 0;  // and not in a parameter list ("in vec3 n")
    for (std::size_t i = 0; i < tokens.size(); ++i) {
        const auto& word = tokens[i].text;
        if (word[0] == '#') {
            if (word.rfind("#version", 0) == 0 || word.rfind("# version", 0) == 0) {
                auto digits = word.find_first_of("0123456789");
                if (digits != std::string::npos)
                    std::from_chars(word.data() + digits, word.data() + word.size(), out.version);
            }
            continue;
        }
        if (word == "{") ++depth;
        if (word == "}") --depth;
        if (word == "(") ++parens;
        if (word == ")") --parens;
        if (depth != 0 || parens != 0) continue;
        bool uniform = word == "uniform";
        bool input = vertex_stage && (word == "attribute" || word == "in");
        if (!uniform && !input) continue;
        std::size_t at = i + 1;
        while (at < tokens.size() && is_qualifier(tokens[at].text)) {
            if (tokens[at].text == "layout" && at + 1 < tokens.size() && tokens[at + 1].text == "(") {
                while (at < tokens.size() && tokens[at].text != ")") ++at;
            }
            ++at;
        }
        if (at >= tokens.size()) break;
        std::string type = tokens[at].text;
        if (at + 1 < tokens.size() && tokens[at + 1].text == "{") continue;  // a uniform block: not a value
        ++at;
        // name [ '[' n ']' ] { ',' name … } ';'
        while (at < tokens.size() && tokens[at].text != ";") {
            if (tokens[at].text == "," ) {
                ++at;
                continue;
            }
            GlslDeclaration declaration{type, tokens[at].text, 0, tokens[at].line};
            ++at;
            if (at < tokens.size() && tokens[at].text == "[") {
                declaration.array_length = -1;
                if (at + 2 < tokens.size() && tokens[at + 2].text == "]") {
                    int length = 0;
                    const auto& n = tokens[at + 1].text;
                    auto [end, error] = std::from_chars(n.data(), n.data() + n.size(), length);
                    if (error == std::errc{} && end == n.data() + n.size()) declaration.array_length = length;
                }
                while (at < tokens.size() && tokens[at].text != "]") ++at;
                ++at;
            }
            // An initializer: skip to the next ',' or ';' at this nesting.
            if (at < tokens.size() && tokens[at].text == "=") {
                int nesting = 0;
                while (at < tokens.size() && !(nesting == 0 && (tokens[at].text == "," || tokens[at].text == ";"))) {
                    if (tokens[at].text == "(") ++nesting;
                    if (tokens[at].text == ")") --nesting;
                    ++at;
                }
            }
            (uniform ? out.uniforms : out.inputs).push_back(std::move(declaration));
        }
        i = at;
    }
    return out;
}

int glsl_component_count(const std::string& type) {
    struct Size {
        const char* type;
        int components;
    };
    static constexpr Size sizes[] = {
        {"float", 1}, {"vec2", 2},   {"vec3", 3},   {"vec4", 4},   {"int", 1},    {"ivec2", 2},  {"ivec3", 3},
        {"ivec4", 4}, {"uint", 1},   {"uvec2", 2},  {"uvec3", 3},  {"uvec4", 4},  {"bool", 1},   {"bvec2", 2},
        {"bvec3", 3}, {"bvec4", 4},  {"mat2", 4},   {"mat3", 9},   {"mat4", 16},  {"mat2x3", 6}, {"mat2x4", 8},
        {"mat3x2", 6}, {"mat3x4", 12}, {"mat4x2", 8}, {"mat4x3", 12}, {"double", 1}, {"dvec2", 2}, {"dvec3", 3},
        {"dvec4", 4},
    };
    for (const auto& size : sizes)
        if (type == size.type) return size.components;
    return 0;
}

bool is_glsl_sampler(const std::string& type) {
    return type.find("sampler") != std::string::npos || type.find("image") == 0;
}

}  // namespace tamarin::import
