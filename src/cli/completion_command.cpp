// `pbrender completion bash|zsh` and the hidden `pbrender man`: the command line described for
// shells and man(1), generated from the same definitions --help uses (help_export.h).
#include <cstdio>
#include <memory>

#include "cli/command.h"
#include "cli/help_export.h"
#include "core/error.h"

namespace pbr::cli {

Command registerCompletionCommand(CLI::App& parent) {
    auto shell = std::make_shared<std::string>();
    CLI::App* sub = parent.add_subcommand(
        "completion", "Print a shell completion script: source <(pbrender completion bash), or save the zsh one as _pbrender");
    sub->add_option("SHELL", *shell, "bash or zsh")->required()->check(CLI::IsMember({"bash", "zsh"}));
    return {sub, [shell, &parent] {
                const std::string script = *shell == "bash" ? bashCompletion(parent) : zshCompletion(parent);
                std::fputs(script.c_str(), stdout);
                return int(kExitOk);
            }};
}

Command registerManCommand(CLI::App& parent) {
    CLI::App* sub = parent.add_subcommand("man", "Print the man page (roff)");
    sub->group("");  // hidden: the build installs the page; `man pbrender` reads it
    return {sub, [&parent] {
                std::fputs(manPage(parent).c_str(), stdout);
                return int(kExitOk);
            }};
}

}  // namespace pbr::cli
