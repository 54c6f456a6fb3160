#include "gl/info_log.h"

#include <cctype>
#include <charconv>
#include <cstdio>
#include <optional>
#include <sstream>
#include <string_view>

namespace tamarin::gl {
namespace {

Severity severity_from(std::string_view word) {
    std::string lower;
    for (char c : word) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (lower.rfind("warn", 0) == 0) return Severity::warning;
    if (lower.rfind("note", 0) == 0 || lower.rfind("info", 0) == 0) return Severity::note;
    return Severity::error;
}

std::string trim(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    return std::string(s);
}

// A hand-written scanner, not std::regex: libstdc++'s regex recurses per character, and a
// driver echoing a 100,000-character identifier back in its log overflowed the stack.
struct Cursor {
    std::string_view line;
    std::size_t at = 0;

    void skip_space() {
        while (at < line.size() && std::isspace(static_cast<unsigned char>(line[at]))) ++at;
    }
    bool eat(char c) {
        if (at < line.size() && line[at] == c) return ++at, true;
        return false;
    }
    // One of `words`, as a prefix of what follows; the word found, or an empty view.
    std::string_view eat_word(std::initializer_list<std::string_view> words) {
        for (std::string_view word : words)
            if (line.substr(at, word.size()) == word) return at += word.size(), word;
        return {};
    }
    // Digits as a number of type T; nothing when there are none or they do not fit T (a line
    // number past INT_MAX names no line, and the line is then kept whole as a message).
    template <typename T>
    std::optional<T> eat_number() {
        const std::size_t begin = at;
        while (at < line.size() && std::isdigit(static_cast<unsigned char>(line[at]))) ++at;
        T value{};
        const auto [end, error] = std::from_chars(line.data() + begin, line.data() + at, value);
        if (begin == at || error != std::errc() || end != line.data() + at) return std::nullopt;
        return value;
    }
    std::string rest() const { return trim(line.substr(at)); }
};

std::string file_for(std::size_t index, const std::vector<std::string>& files, const std::string& fallback) {
    return index < files.size() ? files[index] : fallback;
}

// Mesa: 0:12(7): error: message
std::optional<Diagnostic> mesa_line(std::string_view line, const std::vector<std::string>& files,
                                    const std::string& fallback) {
    Cursor c{line};
    const auto string_number = c.eat_number<std::size_t>();
    if (!string_number || !c.eat(':')) return std::nullopt;
    const auto line_number = c.eat_number<int>();
    if (!line_number || !c.eat('(')) return std::nullopt;
    const auto column = c.eat_number<int>();
    if (!column || !c.eat(')') || !c.eat(':')) return std::nullopt;
    c.skip_space();
    const std::string_view severity = c.eat_word({"error", "warning", "note"});
    if (severity.empty()) return std::nullopt;
    const std::size_t colon = line.find(':', c.at);  // "error[^:]*:" as Mesa words it
    if (colon == std::string_view::npos) return std::nullopt;
    c.at = colon + 1;
    return Diagnostic{severity_from(severity), file_for(*string_number, files, fallback), *line_number, *column,
                      c.rest()};
}

// NVIDIA: 0(12) : error C1008: message
std::optional<Diagnostic> nvidia_line(std::string_view line, const std::vector<std::string>& files,
                                      const std::string& fallback) {
    Cursor c{line};
    const auto string_number = c.eat_number<std::size_t>();
    if (!string_number || !c.eat('(')) return std::nullopt;
    const auto line_number = c.eat_number<int>();
    if (!line_number || !c.eat(')')) return std::nullopt;
    c.skip_space();
    if (!c.eat(':')) return std::nullopt;
    c.skip_space();
    const std::string_view severity = c.eat_word({"error", "warning"});
    if (severity.empty()) return std::nullopt;
    c.skip_space();
    const std::size_t code_begin = c.at;
    while (c.at < line.size() && (std::isalnum(static_cast<unsigned char>(line[c.at])) || line[c.at] == '_')) ++c.at;
    const std::string_view code = line.substr(code_begin, c.at - code_begin);
    c.skip_space();
    if (!c.eat(':')) return std::nullopt;
    std::string message = c.rest();
    if (!code.empty()) message = std::string(code) + ": " + message;
    return Diagnostic{severity_from(severity), file_for(*string_number, files, fallback), *line_number, 0,
                      std::move(message)};
}

// AMD / Intel on Windows, glslang: ERROR: 0:12: message
std::optional<Diagnostic> amd_line(std::string_view line, const std::vector<std::string>& files,
                                   const std::string& fallback) {
    Cursor c{line};
    const std::string_view severity = c.eat_word({"ERROR", "WARNING"});
    if (severity.empty() || !c.eat(':')) return std::nullopt;
    c.skip_space();
    const auto string_number = c.eat_number<std::size_t>();
    if (!string_number || !c.eat(':')) return std::nullopt;
    const auto line_number = c.eat_number<int>();
    if (!line_number || !c.eat(':')) return std::nullopt;
    return Diagnostic{severity_from(severity), file_for(*string_number, files, fallback), *line_number, 0, c.rest()};
}

// A line-less severity line, e.g. Mesa link logs: "error: message"
std::optional<Diagnostic> bare_line(std::string_view line, const std::string& fallback) {
    Cursor c{line};
    const std::string_view severity = c.eat_word({"error", "warning", "ERROR", "WARNING"});
    if (severity.empty()) return std::nullopt;
    c.skip_space();
    if (!c.eat(':')) return std::nullopt;
    return Diagnostic{severity_from(severity), fallback, 0, 0, c.rest()};
}

}  // namespace

Diagnostics parse_info_log(const std::string& log, const std::vector<std::string>& files,
                           const std::string& fallback_file) {
    Diagnostics out;
    std::istringstream lines(log);
    std::string line;
    while (std::getline(lines, line)) {
        line = trim(line);
        if (line.empty()) continue;
        if (auto d = mesa_line(line, files, fallback_file)) {
            out.add(std::move(*d));
        } else if (auto nv = nvidia_line(line, files, fallback_file)) {
            out.add(std::move(*nv));
        } else if (auto amd = amd_line(line, files, fallback_file)) {
            if (amd->message.rfind("compilation terminated", 0) == 0) continue;
            out.add(std::move(*amd));
        } else if (auto bare = bare_line(line, fallback_file)) {
            out.add(std::move(*bare));
        } else {
            out.add({Severity::error, fallback_file, 0, 0, line});
        }
    }
    return out;
}

std::string error_name(unsigned error) {
    const char* name = "an unknown error";
    switch (error) {
        case 0x0500: name = "GL_INVALID_ENUM"; break;
        case 0x0501: name = "GL_INVALID_VALUE"; break;
        case 0x0502: name = "GL_INVALID_OPERATION"; break;
        case 0x0503: name = "GL_STACK_OVERFLOW"; break;
        case 0x0504: name = "GL_STACK_UNDERFLOW"; break;
        case 0x0505: name = "GL_OUT_OF_MEMORY"; break;
        case 0x0506: name = "GL_INVALID_FRAMEBUFFER_OPERATION"; break;
        case 0x0507: name = "GL_CONTEXT_LOST"; break;
        default: break;
    }
    char code[16];
    std::snprintf(code, sizeof code, "0x%04X", error);
    return std::string(name) + " (" + code + ")";
}

}  // namespace tamarin::gl
