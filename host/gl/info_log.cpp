#include "gl/info_log.h"

#include <cstdio>
#include <regex>
#include <sstream>

namespace tamarin::gl {
namespace {

Severity severity_from(const std::string& word) {
    std::string lower;
    for (char c : word) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (lower.rfind("warn", 0) == 0) return Severity::warning;
    if (lower.rfind("note", 0) == 0 || lower.rfind("info", 0) == 0) return Severity::note;
    return Severity::error;
}

std::string file_for(const std::string& number, const std::vector<std::string>& files,
                     const std::string& fallback) {
    const std::size_t index = std::stoul(number);
    return index < files.size() ? files[index] : fallback;
}

std::string trim(std::string s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
    std::size_t start = 0;
    while (start < s.size() && std::isspace(static_cast<unsigned char>(s[start]))) ++start;
    return s.substr(start);
}

}  // namespace

Diagnostics parse_info_log(const std::string& log, const std::vector<std::string>& files,
                           const std::string& fallback_file) {
    // Mesa: 0:12(7): error: message
    static const std::regex mesa(R"(^\s*(\d+):(\d+)\((\d+)\):\s*(error|warning|note)[^:]*:\s*(.*)$)");
    // NVIDIA: 0(12) : error C1008: message
    static const std::regex nvidia(R"(^\s*(\d+)\((\d+)\)\s*:\s*(error|warning)\s*(\w*)\s*:\s*(.*)$)");
    // AMD / Intel on Windows, glslang: ERROR: 0:12: message
    static const std::regex amd(R"(^\s*(ERROR|WARNING):\s*(\d+):(\d+):\s*(.*)$)");
    // A line-less severity line, e.g. Mesa link logs: "error: message"
    static const std::regex bare(R"(^\s*(error|warning|ERROR|WARNING)\s*:\s*(.*)$)");

    Diagnostics out;
    std::istringstream lines(log);
    std::string line;
    while (std::getline(lines, line)) {
        line = trim(line);
        if (line.empty()) continue;
        std::smatch m;
        if (std::regex_match(line, m, mesa)) {
            out.add({severity_from(m[4]), file_for(m[1], files, fallback_file), std::stoi(m[2]),
                     std::stoi(m[3]), trim(m[5])});
        } else if (std::regex_match(line, m, nvidia)) {
            std::string message = trim(m[5]);
            if (m[4].length() > 0) message = m[4].str() + ": " + message;
            out.add({severity_from(m[3]), file_for(m[1], files, fallback_file), std::stoi(m[2]),
                     0, message});
        } else if (std::regex_match(line, m, amd)) {
            if (trim(m[4]).rfind("compilation terminated", 0) == 0) continue;
            out.add({severity_from(m[1]), file_for(m[2], files, fallback_file), std::stoi(m[3]),
                     0, trim(m[4])});
        } else if (std::regex_match(line, m, bare)) {
            out.add({severity_from(m[1]), fallback_file, 0, 0, trim(m[2])});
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
