// One row of `tamarin`'s command table (main.cpp's k_commands): a subcommand's name and help, the
// function that declares its flags and the one that runs it, both written in the command's own
// *_command.cpp. The flags several commands share are declared once, here.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "live/session.h"

namespace tamarin {

struct Command {
    const char* name;
    const char* help;
    // Declares the command's arguments and flags on its subcommand, bound to the options its
    // run() reads (one command runs per process: the options live in the command's file).
    void (*add_options)(CLI::App& command);
    // Runs the parsed command and returns the exit code. `stages` is the watchdog's reporter
    // for a supervised command, one that reports nothing otherwise.
    int (*run)(const StageReporter& stages);
    // It compiles and draws: it runs under the watchdog, whose flags it gets too.
    bool supervised;
};

// --plugin-path DIR (repeatable): a folder searched for plugins before the default path.
void add_plugin_path_option(CLI::App& command, std::vector<std::filesystem::path>& plugin_dirs);
// --size WxH, kept as text until parse_size() (one rule for every command).
void add_size_option(CLI::App& command, std::string& size, const std::string& help);
// WORKSPACE, --technique, --size and --plugin-path: what replay, run and watch share (replay
// declares its own positional: several workspaces).
void add_session_options(CLI::App& command, SessionOptions& session, std::string& size,
                         bool workspace_positional = true);
// What replay, run and watch do with the session flags once parsed: --size into the session
// (false after printing why it is wrong), and the watchdog's reporter.
bool complete_session(SessionOptions& session, const std::string& size, const StageReporter& stages);
// "" leaves width and height alone; otherwise WxH with each side 1..8192, or false after printing
// the error.
bool parse_size(const std::string& text, int& width, int& height);

}  // namespace tamarin
