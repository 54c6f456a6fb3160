// The importers' one door to pugixml: a parsed file that can say on which line a node starts,
// and attribute readers that turn a missing or malformed number into a diagnostic naming the
// file, line and attribute instead of pugixml's silent zero.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <pugixml.hpp>

#include "core/diagnostic.h"
#include "core/expected.h"

namespace tamarin::import {

class XmlDocument {
public:
    // Reads and parses `file` (a regular file of at most 16 MiB). Malformed XML, binary junk or an
    // empty file: an error at the line pugixml stopped on.
    static Expected<XmlDocument> load(const std::filesystem::path& file);

    pugi::xml_node root() const { return m_document->document_element(); }
    const std::string& display_name() const { return m_display_name; }
    int line_of(pugi::xml_node node) const;
    int line_of_offset(std::ptrdiff_t offset) const;
    // The line of an element's first character of content (after its start tag and an opening
    // <![CDATA[), where embedded code such as an <RmShaderCode> block starts.
    int content_line_of(pugi::xml_node element) const;

    Diagnostic warning(pugi::xml_node node, std::string message) const;
    Diagnostic error(pugi::xml_node node, std::string message) const;

    // Attribute readers. A missing optional attribute gives `fallback`; a present one that is not
    // a number adds a warning to `notes` and gives `fallback` too.
    std::string text(pugi::xml_node node, const char* attribute) const;
    double number(pugi::xml_node node, const char* attribute, double fallback, Diagnostics& notes) const;
    std::optional<double> optional_number(pugi::xml_node node, const char* attribute, Diagnostics& notes) const;
    long long integer(pugi::xml_node node, const char* attribute, long long fallback, Diagnostics& notes) const;
    // "TRUE"/"FALSE" (RenderMonkey) and "True"/"False" (Shader Designer), any case.
    bool boolean(pugi::xml_node node, const char* attribute, bool fallback, Diagnostics& notes) const;

private:
    XmlDocument() = default;

    std::unique_ptr<pugi::xml_document> m_document;  // pugixml's nodes point into it: kept put
    std::string m_display_name;
    std::vector<std::ptrdiff_t> m_line_starts;        // offset of each line's first byte
    std::string m_text;                               // the file as read, for content_line_of
};

}  // namespace tamarin::import
