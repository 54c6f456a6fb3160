#include "app/toml_file.h"

#include <fstream>
#include <sstream>

namespace tamarin {

Diagnostic toml_error(const std::string& file, const toml::source_region& where, const std::string& message) {
    return Diagnostic::error(file, static_cast<int>(where.begin.line), static_cast<int>(where.begin.column), message);
}

Expected<toml::table> read_toml_file(const std::filesystem::path& path, const std::string& what) {
    const std::string file = path.string();
    std::ifstream in(path, std::ios::binary);
    if (!in) return Diagnostic::error(file, 0, 0, what + ": cannot read the file");
    std::ostringstream text;
    text << in.rdbuf();
    if (text.str().size() > (1u << 20)) return Diagnostic::error(file, 0, 0, what + ": larger than 1 MiB");
#if TOML_EXCEPTIONS
    try {
        return toml::parse(text.str(), file);
    } catch (const toml::parse_error& e) {
        return toml_error(file, e.source(), "malformed TOML: " + std::string(e.description()));
    }
#else
    auto parsed = toml::parse(text.str(), file);
    if (!parsed) return toml_error(file, parsed.error().source(), "malformed TOML: " + std::string(parsed.error().description()));
    return std::move(parsed).table();
#endif
}

}  // namespace tamarin
