#include "manifest/expectations_file.h"

#include "manifest/toml_reader.h"

namespace tamarin {

namespace {

Diagnostic error_at(const std::string& file, const toml::source_region& where, const std::string& message) {
    const Pos at = pos_of(where);
    return Diagnostic::error(file, at.line, at.column, message);
}

}  // namespace

const Expectation* Expectations::find(const std::string& workspace, const std::string& technique, int frame,
                                      const std::string& device) const {
    for (const auto& e : entries) {
        if (e.technique != technique) continue;
        if (!e.workspace.empty() && e.workspace != workspace) continue;
        if (e.frame && *e.frame != frame) continue;
        if (!e.device.empty() && e.device != device) continue;
        return &e;
    }
    return nullptr;
}

Expected<Expectations> load_expectations(const std::filesystem::path& path) {
    const std::string file = path.string();
    auto parsed = read_small_toml_file(path, "--expectations");
    if (!parsed) return parsed.error();
    const toml::table& document = *parsed;
    Expectations result;
    for (const auto& [key, value] : document) {
        if (key.str() != "expectation" || !value.is_array_of_tables())
            return error_at(file, key.source(), "unknown key '" + std::string(key.str()) +
                                                    "': expected [[expectation]] tables");
    }
    const toml::array* list = document["expectation"].as_array();
    if (!list) return result;
    for (const toml::node& node : *list) {
        const toml::table& table = *node.as_table();
        Expectation e;
        e.file = file;
        e.line = static_cast<int>(node.source().begin.line);
        for (const auto& [key, entry] : table) {
            const toml::node& value = entry;  // a lambda may not capture a structured binding (clang 14)
            const std::string name(key.str());
            auto text_value = [&](std::string& out) -> Status {
                if (const auto* s = value.as_string()) {
                    out = s->get();
                    return ok_status();
                }
                return error_at(file, value.source(), "'" + name + "': expected a string");
            };
            Status status = ok_status();
            if (name == "technique") status = text_value(e.technique);
            else if (name == "workspace") status = text_value(e.workspace);
            else if (name == "device") status = text_value(e.device);
            else if (name == "reason") status = text_value(e.reason);
            else if (name == "frame") {
                const auto* n = value.as_integer();
                if (!n || n->get() < 0 || n->get() > 100000)
                    return error_at(file, value.source(), "'frame': expected a frame number 0..100000");
                e.frame = static_cast<int>(n->get());
            } else if (name == "status") {
                std::string s;
                status = text_value(s);
                if (status && s == "failure") e.status = ExpectedStatus::failure;
                else if (status && s == "flake") e.status = ExpectedStatus::flake;
                else if (status)
                    return error_at(file, value.source(), "'status': expected \"failure\" or \"flake\", got \"" + s + "\"");
            } else {
                return error_at(file, key.source(),
                                "unknown key '" + name +
                                    "' in [[expectation]]: expected technique, frame, workspace, device, status, reason");
            }
            if (!status) return status.error();
        }
        if (e.technique.empty()) return error_at(file, node.source(), "[[expectation]] needs a technique");
        if (e.reason.empty())
            return error_at(file, node.source(), "[[expectation]] needs a reason (why it fails or flakes)");
        result.entries.push_back(std::move(e));
    }
    return result;
}

}  // namespace tamarin
