// How subcommands plug into the `pbrender` CLI: each *_command.cpp registers one subcommand and
// returns the function that runs it once CLI11 has parsed the command line.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace pbr::cli {

struct Command {
    CLI::App* app = nullptr;        // the registered subcommand
    std::function<int()> run;       // returns an exit code (see core/error.h)
};

Command registerRenderCommand(CLI::App& parent);
Command registerInfoCommand(CLI::App& parent);
Command registerCompareCommand(CLI::App& parent);
Command registerValidateCommand(CLI::App& parent);
Command registerCacheCommand(CLI::App& parent);
Command registerCompletionCommand(CLI::App& parent);
Command registerManCommand(CLI::App& parent);

}  // namespace pbr::cli
