#include "reload/editor_noise.h"

namespace tamarin {
namespace {

// vim probes with "4913", then adds 123 until the name is free (bufwrite.c).
bool is_vim_probe(std::string_view name) {
    if (name.empty() || name.size() > 9) return false;
    long value = 0;
    for (char c : name) {
        if (c < '0' || c > '9') return false;
        value = value * 10 + (c - '0');
    }
    return value >= 4913 && (value - 4913) % 123 == 0;
}

}  // namespace

bool is_editor_noise(std::string_view name) {
    if (name.empty()) return false;
    if (name.ends_with('~')) return true;
    if (name.starts_with(".#")) return true;
    if (name.size() >= 2 && name.starts_with('#') && name.ends_with('#')) return true;
    static constexpr std::string_view suffixes[] = {
        ".swp", ".swo", ".swn", ".swx", ".swpx", ".kate-swp", ".tmp", "___jb_tmp___", "___jb_old___"};
    for (std::string_view suffix : suffixes)
        if (name.ends_with(suffix)) return true;
    if (name.find(".tmp-") != std::string_view::npos) return true;
    if (name.starts_with(".goutputstream-")) return true;
    return is_vim_probe(name);
}

bool is_skipped_folder(std::string_view name) {
    return name == ".git" || name == ".hg" || name == ".svn";
}

}  // namespace tamarin
