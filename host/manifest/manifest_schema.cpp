// `tamarin help manifest`: the schema printed from the same rows the reader checks keys with.
#include <algorithm>
#include <cstddef>
#include <ostream>
#include <string>
#include <string_view>

#include "manifest/manifest_fields.h"

namespace tamarin {

void print_manifest_schema(std::ostream& out) {
    out << "workspace.toml: every key the reader accepts, by section (type; default; what it does).\n"
           "Tables keyed by name ([technique.textures], [technique.uniforms], [technique.semantics],\n"
           "[technique.widgets], [technique.attributes], [technique.texture_matrices]) take any name;\n"
           "the tables they hold are listed with their keys below.\n";
    for (const ManifestSection* section : k_manifest_sections) {
        std::size_t width = 0;
        for (const auto& f : section->fields) width = std::max(width, f.key.size());
        out << "\n" << section->title << "\n";
        for (const auto& f : section->fields) {
            out << "  " << f.key << std::string(width - f.key.size(), ' ') << "  " << f.type << "; default "
                << f.fallback << "\n"
                << "  " << std::string(width, ' ') << "  " << f.help << "\n";
        }
    }
}

namespace {
// A table cell: '|' would end it.
std::string cell(std::string_view text) {
    std::string out;
    for (const char c : text) {
        if (c == '|') out += '\\';
        out += c;
    }
    return out;
}
}  // namespace

void print_manifest_markdown(std::ostream& out) {
    out << "# workspace.toml reference\n\n"
           "Every key the manifest reader accepts, by section, with its type, its default and what it does.\n"
           "This file is generated from the reader's own field rows (`host/manifest/manifest_fields.h`) and\n"
           "checked by a test (`tests/replay/readme_test.cpp`), so it cannot drift; after adding a key:\n\n"
           "    build/tamarin help manifest --markdown > docs/manifest.md\n\n"
           "Tables keyed by name (`[technique.textures]`, `[technique.uniforms]`, `[technique.semantics]`,\n"
           "`[technique.widgets]`, `[technique.attributes]`, `[technique.texture_matrices]`) take any name;\n"
           "the tables they hold are listed with their keys below. The README's \"Workspaces\" section\n"
           "shows them in use.\n";
    for (const ManifestSection* section : k_manifest_sections) {
        out << "\n## " << section->title << "\n\n| key | type | default | what it does |\n|---|---|---|---|\n";
        for (const auto& f : section->fields)
            out << "| `" << f.key << "` | " << cell(f.type) << " | " << cell(f.fallback) << " | " << cell(f.help) << " |\n";
    }
}

}  // namespace tamarin
