// `tamarin help manifest`: the schema printed from the same rows the reader checks keys with.
#include <algorithm>
#include <cstddef>
#include <ostream>
#include <string>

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

}  // namespace tamarin
