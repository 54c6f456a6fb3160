#include "app/command_line_hints.h"

#include <algorithm>
#include <vector>

#include "manifest/nearest_word.h"

namespace tamarin {

namespace {

std::vector<CLI::App*> subcommands_of(CLI::App& app) {
    return app.get_subcommands([](CLI::App*) { return true; });
}

// Long option names ("--frames") of `command` and of the top-level app, whose flags
// (--help, --verbose) are accepted after a subcommand too.
std::vector<std::string> long_options(CLI::App& app, CLI::App& command) {
    std::vector<std::string> names;
    for (CLI::App* owner : {&command, &app})
        for (const CLI::Option* option : owner->get_options())
            for (const auto& name : option->get_lnames()) names.push_back("--" + name);
    return names;
}

std::string suggestion(const std::string& word, const std::vector<std::string>& candidates) {
    const std::string nearest = nearest_word(word, candidates);
    return nearest.empty() ? "" : "; did you mean '" + nearest + "'?";
}

}  // namespace

std::optional<std::string> unknown_word_hint(CLI::App& app, int argc, const char* const* argv) {
    CLI::App* command = nullptr;
    std::vector<std::string> subcommand_names;
    for (CLI::App* sub : subcommands_of(app)) subcommand_names.push_back(sub->get_name());
    for (int i = 1; i < argc; ++i) {
        const std::string word = argv[i];
        if (word == "--") break;  // what follows is positional
        if (word.rfind("--", 0) == 0) {
            const std::string name = word.substr(0, word.find('='));
            const auto known = long_options(app, command ? *command : app);
            if (std::find(known.begin(), known.end(), name) == known.end())
                return "unknown option '" + name + "'" + (command ? " for " + command->get_name() : "") +
                       suggestion(name, known) + " (see tamarin " + (command ? command->get_name() + " " : "") +
                       "--help)";
            continue;
        }
        if (command && !word.empty() && word[0] != '-' && !subcommands_of(*command).empty()) {
            // A command of commands (tamarin report merge): its own command's options count.
            std::vector<std::string> nested_names;
            for (CLI::App* nested : subcommands_of(*command)) nested_names.push_back(nested->get_name());
            if (std::find(nested_names.begin(), nested_names.end(), word) == nested_names.end())
                return "unknown command '" + command->get_name() + " " + word + "'" + suggestion(word, nested_names);
            command = command->get_subcommand(word);
            continue;
        }
        if (command || word.empty() || word[0] == '-') continue;  // values and short options: CLI11's
        const auto found = std::find(subcommand_names.begin(), subcommand_names.end(), word);
        if (found == subcommand_names.end()) {
            std::string list;
            for (const auto& n : subcommand_names) list += (list.empty() ? "" : ", ") + n;
            return "unknown command '" + word + "'" + suggestion(word, subcommand_names) + " (commands: " + list + ")";
        }
        command = app.get_subcommand(word);
    }
    return std::nullopt;
}

}  // namespace tamarin
