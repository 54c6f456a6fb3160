#include "core/diagnostic.h"

#include <charconv>

namespace tamarin {

namespace fs = std::filesystem;

std::string number_text(double value) {
    char text[32];
    const auto [end, ec] = std::to_chars(text, text + sizeof text, value);
    return ec == std::errc() ? std::string(text, end) : std::string("?");
}

std::string display_path(const fs::path& file) {
    std::error_code ec;
    const fs::path relative = fs::relative(file, fs::current_path(ec), ec);
    if (!ec && !relative.empty() && *relative.begin() != "..") return relative.string();
    return file.string();
}

Diagnostic Diagnostic::error(std::string file, int line, int column, std::string message) {
    return Diagnostic{Severity::error, std::move(file), line, column, std::move(message)};
}

Diagnostic Diagnostic::error(std::string message) {
    return Diagnostic{Severity::error, {}, 0, 0, std::move(message)};
}

Diagnostic Diagnostic::warning(std::string file, int line, int column, std::string message) {
    return Diagnostic{Severity::warning, std::move(file), line, column, std::move(message)};
}

Diagnostic Diagnostic::note(std::string file, int line, int column, std::string message) {
    return Diagnostic{Severity::note, std::move(file), line, column, std::move(message)};
}

const char* severity_name(Severity severity) {
    switch (severity) {
        case Severity::note: return "note";
        case Severity::warning: return "warning";
        case Severity::error: return "error";
    }
    return "error";
}

namespace {

// A file name as one line: its control characters escaped, so a newline in a name cannot split
// a `path:line:col` line (an editor or CI log reads one diagnostic a line).
std::string one_line_path(const std::string& file) {
    std::string out;
    for (const char c : file) {
        const auto byte = static_cast<unsigned char>(c);
        if (c == '\n') out += "\\n";
        else if (c == '\r') out += "\\r";
        else if (c == '\t') out += "\\t";
        else if (byte < 0x20 || byte == 0x7F) {
            constexpr char digits[] = "0123456789abcdef";
            out += "\\x";
            out += digits[byte >> 4];
            out += digits[byte & 15];
        } else out += c;
    }
    return out;
}

}  // namespace

std::string format_diagnostic(const Diagnostic& d) {
    std::string out;
    if (!d.file.empty()) {
        out += one_line_path(d.file);
        if (d.line > 0) {
            out += ':' + std::to_string(d.line);
            if (d.column > 0) out += ':' + std::to_string(d.column);
        }
        out += ": ";
    }
    out += severity_name(d.severity);
    out += ": ";
    out += d.message;
    return out;
}

void Diagnostics::append(const Diagnostics& other) {
    m_items.insert(m_items.end(), other.m_items.begin(), other.m_items.end());
}

bool Diagnostics::has_errors() const {
    for (const auto& d : m_items)
        if (d.severity == Severity::error) return true;
    return false;
}

}  // namespace tamarin
