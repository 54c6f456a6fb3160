#include "import/xml_document.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>

#include "core/file_access.h"

namespace tamarin::import {

namespace {

// Projects are a few hundred KiB; 16 MiB leaves room for embedded shaders and refuses a
// multi-gigabyte file before it is read.
constexpr std::uint64_t max_project_bytes = 16u << 20;

bool equals_ignoring_case(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
           });
}

std::string_view trimmed(std::string_view text) {
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
    return text;
}

}  // namespace

Expected<XmlDocument> XmlDocument::load(const std::filesystem::path& file) {
    auto contents = read_file_contents(file, FileLimits{max_project_bytes, {}});
    if (!contents) return contents.error();
    XmlDocument document;
    document.m_display_name = file.string();
    document.m_line_starts.push_back(0);
    for (std::size_t i = 0; i < contents->size(); ++i)
        if ((*contents)[i] == '\n') document.m_line_starts.push_back(static_cast<std::ptrdiff_t>(i + 1));

    if (trimmed(*contents).empty())
        return Diagnostic::error(document.m_display_name, 1, 1, "the file is empty: expected an XML project");
    if (std::memchr(contents->data(), '\0', contents->size()) != nullptr) {
        auto at = static_cast<std::ptrdiff_t>(static_cast<const char*>(std::memchr(contents->data(), '\0', contents->size())) - contents->data());
        // UTF-16 files have NULs too; pugixml reads those, so only refuse when no BOM says so.
        const auto* bytes = reinterpret_cast<const unsigned char*>(contents->data());
        bool utf16 = contents->size() >= 2 && ((bytes[0] == 0xFF && bytes[1] == 0xFE) || (bytes[0] == 0xFE && bytes[1] == 0xFF));
        if (!utf16)
            return Diagnostic::error(document.m_display_name, document.line_of_offset(at), 0,
                                     "binary data (a NUL byte) in the project: expected XML text");
    }

    document.m_document = std::make_unique<pugi::xml_document>();
    // Entities a DTD declares are never expanded by pugixml, so an internal subset (RenderMonkey
    // writes one) can neither grow the document nor read other files.
    document.m_text = std::move(*contents);
    auto result = document.m_document->load_buffer(document.m_text.data(), document.m_text.size(),
                                                   pugi::parse_default | pugi::parse_ws_pcdata_single);
    if (!result) {
        int line = document.line_of_offset(result.offset);
        int column = static_cast<int>(result.offset - document.m_line_starts[static_cast<std::size_t>(line - 1)]) + 1;
        return Diagnostic::error(document.m_display_name, line, column,
                                 std::string("malformed XML: ") + result.description());
    }
    if (!document.root())
        return Diagnostic::error(document.m_display_name, 1, 1, "no XML element in the file: expected a project");
    return document;
}

int XmlDocument::line_of_offset(std::ptrdiff_t offset) const {
    auto next = std::upper_bound(m_line_starts.begin(), m_line_starts.end(), offset);
    return static_cast<int>(next - m_line_starts.begin());
}

int XmlDocument::content_line_of(pugi::xml_node element) const {
    std::ptrdiff_t offset = element.offset_debug();
    if (offset < 0) return 0;
    auto at = m_text.find('>', static_cast<std::size_t>(offset));
    if (at == std::string::npos) return line_of_offset(offset);
    ++at;
    constexpr std::string_view cdata = "<![CDATA[";
    if (std::string_view(m_text).substr(at, cdata.size()) == cdata) at += cdata.size();
    return line_of_offset(static_cast<std::ptrdiff_t>(at));
}

int XmlDocument::line_of(pugi::xml_node node) const {
    std::ptrdiff_t offset = node.offset_debug();
    return offset < 0 ? 0 : line_of_offset(offset);
}

Diagnostic XmlDocument::warning(pugi::xml_node node, std::string message) const {
    return Diagnostic::warning(m_display_name, line_of(node), 0, std::move(message));
}

Diagnostic XmlDocument::error(pugi::xml_node node, std::string message) const {
    return Diagnostic::error(m_display_name, line_of(node), 0, std::move(message));
}

std::string XmlDocument::text(pugi::xml_node node, const char* attribute) const {
    return node.attribute(attribute).value();
}

std::optional<double> XmlDocument::optional_number(pugi::xml_node node, const char* attribute,
                                                   Diagnostics& notes) const {
    auto value = node.attribute(attribute);
    if (!value) return std::nullopt;
    std::string_view text = trimmed(value.value());
    if (!text.empty() && text.front() == '+') text.remove_prefix(1);
    double number = 0;
    auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), number);
    if (text.empty() || error != std::errc{} || end != text.data() + text.size()) {
        notes.add(warning(node, std::string("<") + node.name() + "> " + attribute + "=\"" + value.value() +
                                    "\" is not a number; it is left out"));
        return std::nullopt;
    }
    // from_chars reads "nan" and "inf"; no project value means them, and the manifest refuses them.
    if (!std::isfinite(number)) {
        notes.add(warning(node, std::string("<") + node.name() + "> " + attribute + "=\"" + value.value() +
                                    "\" is not a finite number; it is left out"));
        return std::nullopt;
    }
    return number;
}

double XmlDocument::number(pugi::xml_node node, const char* attribute, double fallback, Diagnostics& notes) const {
    return optional_number(node, attribute, notes).value_or(fallback);
}

long long XmlDocument::integer(pugi::xml_node node, const char* attribute, long long fallback,
                               Diagnostics& notes) const {
    auto value = node.attribute(attribute);
    if (!value) return fallback;
    std::string_view text = trimmed(value.value());
    long long number = 0;
    auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), number);
    if (text.empty() || error != std::errc{} || end != text.data() + text.size()) {
        notes.add(warning(node, std::string("<") + node.name() + "> " + attribute + "=\"" + value.value() +
                                    "\" is not an integer; " + std::to_string(fallback) + " is used"));
        return fallback;
    }
    return number;
}

bool XmlDocument::boolean(pugi::xml_node node, const char* attribute, bool fallback, Diagnostics& notes) const {
    auto value = node.attribute(attribute);
    if (!value) return fallback;
    std::string_view text = trimmed(value.value());
    if (equals_ignoring_case(text, "true") || text == "1") return true;
    if (equals_ignoring_case(text, "false") || text == "0") return false;
    notes.add(warning(node, std::string("<") + node.name() + "> " + attribute + "=\"" + value.value() +
                                "\" is neither TRUE nor FALSE; " + (fallback ? "TRUE" : "FALSE") + " is used"));
    return fallback;
}

}  // namespace tamarin::import
