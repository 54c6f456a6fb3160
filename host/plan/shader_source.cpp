#include "plan/shader_source.h"

#include <cctype>
#include <climits>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>

#include "core/file_access.h"

namespace tamarin::gl {
namespace {

namespace fs = std::filesystem;

// GLSL before 3.30 numbers the line after `#line N` as N + 1; from 3.30 on, as N.
std::string line_directive(int next_line, int source_number, int version) {
    const bool encoded = source_number > 0 && source_number < INT_MAX / k_source_line_stride;
    const int numbered = encoded ? source_number * k_source_line_stride + next_line : next_line;
    // Before GLSL 3.30 `#line L` numbers the next line L + 1; from 3.30, and in GLSL ES 3.00
    // and later (300, 310, 320: numbers desktop GLSL never had), it numbers it L.
    const bool sets_next_line = version >= 330 || version == 300 || version == 310 || version == 320;
    const int n = sets_next_line ? numbered : numbered - 1;
    return "#line " + std::to_string(n) + " " + std::to_string(source_number) + "\n";
}

// A hand-written scanner, not std::regex: libstdc++'s regex recurses per character, and a long
// whitespace run in a shader overflowed the stack.
struct Cursor {
    std::string_view line;
    std::size_t at = 0;

    void skip_blanks() {
        while (at < line.size() && (line[at] == ' ' || line[at] == '\t' || line[at] == '\f' || line[at] == '\v')) ++at;
    }
    bool take(char c) {
        if (at < line.size() && line[at] == c) return ++at, true;
        return false;
    }
    bool take_word(std::string_view word) {
        if (line.substr(at, word.size()) != word) return false;
        const std::size_t end = at + word.size();
        if (end < line.size() && (std::isalnum(static_cast<unsigned char>(line[end])) || line[end] == '_')) return false;
        at = end;
        return true;
    }
    bool at_end() const { return at >= line.size(); }
};

// "#  directive" at the start of a line: the cursor after the keyword, or nullopt.
std::optional<Cursor> directive(std::string_view line, std::string_view keyword) {
    Cursor c{line};
    c.skip_blanks();
    if (!c.take('#')) return std::nullopt;
    c.skip_blanks();
    if (!c.take_word(keyword)) return std::nullopt;
    return c;
}

struct VersionLine {
    int number = 0;
    bool digits_overflow = false;
    std::size_t column = 0;
    std::string profile;
};

std::optional<VersionLine> version_line(std::string_view line) {
    auto c = directive(line, "version");
    if (!c) return std::nullopt;
    c->skip_blanks();
    VersionLine v;
    v.column = c->at + 1;
    std::size_t digits = 0;
    while (!c->at_end() && std::isdigit(static_cast<unsigned char>(c->line[c->at]))) {
        if (++digits > 6) v.digits_overflow = true;
        else v.number = v.number * 10 + (c->line[c->at] - '0');
        ++c->at;
    }
    c->skip_blanks();
    while (!c->at_end() && (std::isalnum(static_cast<unsigned char>(c->line[c->at])) || c->line[c->at] == '_'))
        v.profile += c->line[c->at++];
    return v;
}

struct IncludeLine {
    std::string name;
    int column = 0;  // of the '#'
};

// `#include "name"` or `#include <name>`, nothing else on the line.
std::optional<IncludeLine> include_line(std::string_view line) {
    Cursor start{line};
    start.skip_blanks();
    const int column = static_cast<int>(start.at) + 1;
    auto c = directive(line, "include");
    if (!c) return std::nullopt;
    c->skip_blanks();
    if (c->at_end() || (c->line[c->at] != '"' && c->line[c->at] != '<')) return std::nullopt;
    const char close = c->line[c->at] == '"' ? '"' : '>';
    const std::size_t begin = ++c->at;
    const std::size_t end = line.find(close, begin);
    if (end == std::string_view::npos) return std::nullopt;
    c->at = end + 1;
    c->skip_blanks();
    if (!c->at_end()) return std::nullopt;
    return IncludeLine{std::string(line.substr(begin, end - begin)), column};
}

std::string limit_text(std::size_t bytes) { return std::to_string(bytes >> 10) + " KiB"; }

bool identifier_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool identifier_part(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// How long each object-like or function-like macro's expansion is, bounded without expanding:
// the driver's preprocessor expands them, and a chain of 41 definitions that each use the last
// twice asks it for 2^41 bytes (it grew to 6 GB and crashed inside Mesa). Each definition's
// length is its body's, with every macro defined before it counted at its own expanded length
// (saturating), in one pass in definition order: no recursion for input to drive. Forward
// references and arguments count as written, so this bounds the chains, not every expansion.
class MacroLengths {
public:
    // `c` is a #define line's cursor just after the keyword; false (with `name` and `column`
    // set) when its expansion exceeds `limit`.
    bool define(Cursor c, std::size_t limit, std::string& name, std::size_t& column) {
        const std::string_view line = c.line;
        c.skip_blanks();
        const std::size_t name_start = c.at;
        while (!c.at_end() && identifier_part(line[c.at])) ++c.at;
        if (c.at == name_start) return true;  // malformed: the driver says so
        name.assign(line.substr(name_start, c.at - name_start));
        column = name_start + 1;
        if (!c.at_end() && line[c.at] == '(') {  // function-like: the body follows the parameters
            const std::size_t close = line.find(')', c.at);
            c.at = close == std::string_view::npos ? line.size() : close + 1;
        }
        std::size_t length = 0;
        for (std::size_t i = c.at; i < line.size();) {
            if (identifier_start(line[i])) {
                std::size_t end = i;
                while (end < line.size() && identifier_part(line[end])) ++end;
                const auto known = m_lengths.find(std::string(line.substr(i, end - i)));
                length = saturating_add(length, known != m_lengths.end() ? known->second : end - i);
                i = end;
            } else {
                length = saturating_add(length, 1);
                ++i;
            }
        }
        m_lengths[name] = length;
        return length <= limit;
    }

private:
    static std::size_t saturating_add(std::size_t a, std::size_t b) {
        return a > std::numeric_limits<std::size_t>::max() - b ? std::numeric_limits<std::size_t>::max() : a + b;
    }
    std::unordered_map<std::string, std::size_t> m_lengths;
};

// One file being expanded; the stack of these replaces recursion, so include depth is bounded by
// k_max_include_depth and never by the thread's stack.
struct Frame {
    std::string text;
    std::string display;
    fs::path folder;
    fs::path canonical;  // empty for text given in memory
    int source_number = 0;
    std::size_t at = 0;  // next unread byte
    int line_number = 0;
};

class Preprocessor {
public:
    Preprocessor(ShaderSource& out, const std::vector<fs::path>& include_dirs, const std::vector<fs::path>& roots)
        : m_out(out), m_include_dirs(include_dirs), m_roots(roots) {}

    Status expand(Frame root) {
        std::vector<Frame> stack;
        m_out.files.push_back(root.display);
        stack.push_back(std::move(root));
        while (!stack.empty()) {
            Frame& frame = stack.back();
            if (frame.at >= frame.text.size()) {
                stack.pop_back();
                if (!stack.empty())
                    m_out.text += line_directive(stack.back().line_number + 1, stack.back().source_number, m_out.version);
                continue;
            }
            std::size_t end = frame.text.find('\n', frame.at);
            if (end == std::string::npos) end = frame.text.size();
            std::string_view line(frame.text.data() + frame.at, end - frame.at);
            frame.at = end + 1;
            ++frame.line_number;
            if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
            if (line.size() > k_max_shader_line_bytes)
                return Diagnostic::error(frame.display, frame.line_number, 1,
                                         "line is " + limit_text(line.size()) + " long, over the limit of " +
                                             limit_text(k_max_shader_line_bytes));
            if (frame.source_number == 0 && !m_seen_version) {
                if (auto v = version_line(line)) {
                    m_seen_version = true;
                    if (v->digits_overflow || v->number == 0)
                        return Diagnostic::error(frame.display, frame.line_number, static_cast<int>(v->column),
                                                 "#version: expected a GLSL version number such as 110, 330 or 450");
                    m_out.version = v->number;
                    m_out.compatibility = m_out.version < 150 || v->profile == "compatibility";
                }
            }
            if (const auto define = directive(line, "define")) {
                std::string name;
                std::size_t column = 1;
                if (!m_macros.define(*define, k_max_shader_text_bytes, name, column))
                    return Diagnostic::error(frame.display, frame.line_number, static_cast<int>(column),
                                             "macro '" + name + "' expands to more than " +
                                                 limit_text(k_max_shader_text_bytes) +
                                                 " (its definition repeats macros that repeat others); the "
                                                 "driver's preprocessor would run out of memory expanding it");
            }
            auto include = include_line(line);
            if (!include) {
                m_out.text += line;
                m_out.text += '\n';
                if (m_out.text.size() > k_max_shader_text_bytes)
                    return Diagnostic::error(frame.display, frame.line_number, 1,
                                             "the shader with its includes exceeds " +
                                                 limit_text(k_max_shader_text_bytes));
                continue;
            }
            auto child = open_include(frame, *include, stack);
            if (!child) return child.error();
            m_out.dependencies.push_back(child->canonical);
            child->source_number = static_cast<int>(m_out.files.size());
            m_out.files.push_back(child->display);
            m_out.text += line_directive(1, child->source_number, m_out.version);
            stack.push_back(std::move(*child));  // `frame` is not used past this point
        }
        return ok_status();
    }

private:
    Expected<Frame> open_include(const Frame& frame, const IncludeLine& include, const std::vector<Frame>& stack) {
        auto error = [&](const std::string& message) {
            return Diagnostic::error(frame.display, frame.line_number, include.column, message);
        };
        if (stack.size() >= k_max_include_depth)
            return error("includes nest deeper than " + std::to_string(k_max_include_depth) + " levels");
        auto resolved = find_include(include.name, frame.folder);
        if (!resolved) {
            std::string searched = frame.folder.string();
            for (const auto& dir : m_include_dirs) searched += ", " + dir.string();
            return error("cannot find include '" + include.name + "' (searched " + searched + ")");
        }
        const fs::path canonical = fs::weakly_canonical(*resolved);
        for (const auto& open : stack)
            if (open.canonical == canonical) return error("include cycle: '" + include.name + "' includes itself");
        // The included file's text never reaches a message: an include outside the roots is
        // refused before it is read.
        auto text = read_file_contents(*resolved, FileLimits{k_max_shader_file_bytes, m_roots});
        if (!text) return error("cannot include '" + include.name + "': " + text.error().message);
        Frame child;
        child.text = std::move(*text);
        child.display = resolved->string();
        child.folder = canonical.parent_path();
        child.canonical = canonical;
        return child;
    }

    std::optional<fs::path> find_include(const std::string& name, const fs::path& folder) const {
        std::error_code ec;
        if (fs::exists(folder / name, ec)) return folder / name;
        for (const auto& dir : m_include_dirs)
            if (fs::exists(dir / name, ec)) return dir / name;
        return std::nullopt;
    }

    ShaderSource& m_out;
    const std::vector<fs::path>& m_include_dirs;
    const std::vector<fs::path>& m_roots;
    bool m_seen_version = false;
    MacroLengths m_macros;
};

bool has_version_directive(const std::string& text) {
    for (std::size_t at = 0; at < text.size();) {
        std::size_t end = text.find('\n', at);
        if (end == std::string::npos) end = text.size();
        if (directive(std::string_view(text.data() + at, end - at), "version")) return true;
        at = end + 1;
    }
    return false;
}

}  // namespace

Expected<ShaderSource> preprocess_shader_text(const std::string& text, const std::string& display,
                                              const fs::path& folder,
                                              const std::vector<fs::path>& include_dirs,
                                              int assumed_version, const std::vector<fs::path>& roots,
                                              bool assumed_compatibility) {
    ShaderSource out;
    out.compatibility = true;  // no #version means GLSL 1.10
    const bool versionless = !has_version_directive(text);
    if (versionless && assumed_version > 0) out.version = assumed_version;
    Preprocessor preprocessor(out, include_dirs, roots);
    Frame root;
    root.text = text;
    root.display = display;
    root.folder = folder;
    auto status = preprocessor.expand(std::move(root));
    if (!status) return status.error();
    if (versionless && assumed_version > 0) {
        const bool profile = assumed_compatibility && assumed_version >= 150;
        out.text = "#version " + std::to_string(assumed_version) + (profile ? " compatibility" : "") + "\n" +
                   line_directive(1, 0, assumed_version) + out.text;
        out.compatibility = assumed_version < 150 || profile;
    }
    return out;
}

Expected<ShaderSource> load_shader_source(const fs::path& file, const std::string& display,
                                          const std::vector<fs::path>& include_dirs,
                                          int assumed_version, const std::vector<fs::path>& roots,
                                          bool assumed_compatibility) {
    auto text = read_file_contents(file, FileLimits{k_max_shader_file_bytes, roots});
    if (!text) {
        Diagnostic d = text.error();
        d.file = display;
        return d;
    }
    auto source = preprocess_shader_text(*text, display, file.parent_path(), include_dirs, assumed_version, roots,
                                         assumed_compatibility);
    if (!source) return source.error();
    source->dependencies.insert(source->dependencies.begin(), fs::weakly_canonical(file));
    return source;
}

void locate_source_line(const ShaderSource& source, std::string& file, int& line) {
    if (line < k_source_line_stride) return;
    const std::size_t index = static_cast<std::size_t>(line / k_source_line_stride);
    if (index >= source.files.size()) return;
    file = source.files[index];
    line %= k_source_line_stride;
}

}  // namespace tamarin::gl
