#include "gl/shader_source.h"

#include <fstream>
#include <optional>
#include <regex>
#include <sstream>

namespace tamarin::gl {
namespace {

namespace fs = std::filesystem;

std::optional<std::string> read_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}

// GLSL before 3.30 numbers the line after `#line N` as N + 1; from 3.30 on, as N.
std::string line_directive(int next_line, int source_number, int version) {
    const int n = version < 330 ? next_line - 1 : next_line;
    return "#line " + std::to_string(n) + " " + std::to_string(source_number) + "\n";
}

class Preprocessor {
public:
    Preprocessor(ShaderSource& out, const std::vector<fs::path>& include_dirs)
        : m_out(out), m_include_dirs(include_dirs) {}

    Status expand(const std::string& text, const std::string& display, const fs::path& folder,
                  std::vector<fs::path>& stack) {
        static const std::regex include_re(R"(^(\s*)#\s*include\s*([<"])([^">]*)[">]\s*$)");
        static const std::regex version_re(R"(^\s*#\s*version\s+(\d+)\s*(\w*))");
        const int source_number = static_cast<int>(m_out.files.size());
        m_out.files.push_back(display);
        const bool root = source_number == 0;

        std::istringstream lines(text);
        std::string line;
        int line_number = 0;
        bool seen_version = false;
        while (std::getline(lines, line)) {
            ++line_number;
            std::smatch match;
            if (!line.empty() && line.back() == '\r') line.pop_back();
            if (root && !seen_version && std::regex_search(line, match, version_re)) {
                seen_version = true;
                m_out.version = std::stoi(match[1].str());
                m_out.compatibility = m_out.version < 150 || match[2].str() == "compatibility";
            }
            if (!std::regex_match(line, match, include_re)) {
                m_out.text += line;
                m_out.text += '\n';
                continue;
            }
            const std::string name = match[3].str();
            const int column = static_cast<int>(match[1].length()) + 1;
            auto resolved = find_include(name, folder);
            if (!resolved) {
                std::string searched = folder.string();
                for (const auto& dir : m_include_dirs) searched += ", " + dir.string();
                return Diagnostic::error(display, line_number, column,
                                         "cannot find include '" + name + "' (searched " +
                                             searched + ")");
            }
            const fs::path canonical = fs::weakly_canonical(*resolved);
            for (const auto& open : stack)
                if (open == canonical)
                    return Diagnostic::error(display, line_number, column,
                                             "include cycle: '" + name + "' includes itself");
            auto included = read_file(canonical);
            if (!included)
                return Diagnostic::error(display, line_number, column,
                                         "cannot read include '" + resolved->string() + "'");
            m_out.dependencies.push_back(canonical);
            const int child_number = static_cast<int>(m_out.files.size());
            m_out.text += line_directive(1, child_number, m_out.version);
            stack.push_back(canonical);
            auto status = expand(*included, resolved->string(), canonical.parent_path(), stack);
            stack.pop_back();
            if (!status) return status;
            m_out.text += line_directive(line_number + 1, source_number, m_out.version);
        }
        return ok_status();
    }

private:
    std::optional<fs::path> find_include(const std::string& name, const fs::path& folder) const {
        std::error_code ec;
        if (fs::is_regular_file(folder / name, ec)) return folder / name;
        for (const auto& dir : m_include_dirs)
            if (fs::is_regular_file(dir / name, ec)) return dir / name;
        return std::nullopt;
    }

    ShaderSource& m_out;
    const std::vector<fs::path>& m_include_dirs;
};

}  // namespace

Expected<ShaderSource> preprocess_shader_text(const std::string& text, const std::string& display,
                                              const fs::path& folder,
                                              const std::vector<fs::path>& include_dirs,
                                              int assumed_version) {
    static const std::regex version_re(R"((^|\n)\s*#\s*version\s)");
    ShaderSource out;
    out.compatibility = true;  // no #version means GLSL 1.10
    const bool versionless = !std::regex_search(text, version_re);
    if (versionless && assumed_version > 0) out.version = assumed_version;
    std::vector<fs::path> stack;
    Preprocessor preprocessor(out, include_dirs);
    auto status = preprocessor.expand(text, display, folder, stack);
    if (!status) return status.error();
    if (versionless && assumed_version > 0) {
        out.text = "#version " + std::to_string(assumed_version) + "\n" +
                   line_directive(1, 0, assumed_version) + out.text;
        out.compatibility = assumed_version < 150;
    }
    return out;
}

Expected<ShaderSource> load_shader_source(const fs::path& file, const std::string& display,
                                          const std::vector<fs::path>& include_dirs,
                                          int assumed_version) {
    auto text = read_file(file);
    std::error_code ec;
    if (!text || !fs::is_regular_file(file, ec))
        return Diagnostic::error(display, 0, 0, "cannot read shader file");
    auto source = preprocess_shader_text(*text, display, file.parent_path(), include_dirs, assumed_version);
    if (!source) return source.error();
    source->dependencies.insert(source->dependencies.begin(), fs::weakly_canonical(file));
    return source;
}

}  // namespace tamarin::gl
