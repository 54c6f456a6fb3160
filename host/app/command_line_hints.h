// What CLI11 does not say: a mistyped subcommand ("replya") or long option ("--frame") gets a
// "did you mean" before parsing, instead of CLI11's "A subcommand is required" or a bare
// "arguments were not expected".
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

namespace tamarin {

// The error to print for the first unknown subcommand or long option in argv, naming the nearest
// known one; nullopt when every word is known (CLI11 then parses and checks the values).
std::optional<std::string> unknown_word_hint(CLI::App& app, int argc, const char* const* argv);

}  // namespace tamarin
