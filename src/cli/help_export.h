// The command line described for other tools, generated from the CLI11 definitions so it cannot
// drift from --help: a man page (roff) and bash/zsh completion scripts. `pbrender completion
// bash|zsh` prints a script; the hidden `pbrender man` prints the page (the build runs both to
// make the installed files, see CMakeLists.txt).
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace pbr::cli {

std::string manPage(const CLI::App& app);
std::string bashCompletion(const CLI::App& app);
std::string zshCompletion(const CLI::App& app);

}  // namespace pbr::cli
