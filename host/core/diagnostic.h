// Diagnostics are values: every failure the host can meet (manifest, shader, plugin, image)
// becomes one of these and is printed in gcc's `path:line:col: error: message` form so that
// vim's quickfix and VS Code's problem matchers can jump to it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace tamarin {

enum class Severity { note, warning, error };

struct Diagnostic {
    Severity severity = Severity::error;
    std::string file;     // empty when the problem has no file
    int line = 0;         // 1-based; 0 = unknown
    int column = 0;       // 1-based; 0 = unknown
    std::string message;

    static Diagnostic error(std::string file, int line, int column, std::string message);
    static Diagnostic error(std::string message);
    static Diagnostic warning(std::string file, int line, int column, std::string message);
    static Diagnostic note(std::string file, int line, int column, std::string message);
};

// "file:line:col: error: message"; parts that are unknown are left out ("file: error: …").
std::string format_diagnostic(const Diagnostic& diagnostic);
const char* severity_name(Severity severity);

// How diagnostics name a file: relative to the working folder when inside it, else absolute.
std::string display_path(const std::filesystem::path& file);
// How messages write a number: the shortest text that reads back as the same double ("0.1",
// "4294967295", "1e+300", "inf"), so a message never rounds a value into one that fits.
std::string number_text(double value);

// An ordered list of diagnostics, e.g. the warnings gathered while binding a program.
class Diagnostics {
public:
    void add(Diagnostic diagnostic) { m_items.push_back(std::move(diagnostic)); }
    void append(const Diagnostics& other);
    bool has_errors() const;
    bool empty() const { return m_items.empty(); }
    const std::vector<Diagnostic>& items() const { return m_items; }
    auto begin() const { return m_items.begin(); }
    auto end() const { return m_items.end(); }

private:
    std::vector<Diagnostic> m_items;
};

}  // namespace tamarin
