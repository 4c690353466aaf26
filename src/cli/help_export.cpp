#include "cli/help_export.h"

#include <cstdio>
#include <map>
#include <sstream>
#include <vector>

#include "core/version.h"
#include "scene/scene_enums.h"

namespace pbr::cli {
namespace {

// Subcommands shown in --help (hidden ones have an empty group).
std::vector<const CLI::App*> visibleSubcommands(const CLI::App& app) {
    return app.get_subcommands([](const CLI::App* s) { return !s->get_group().empty(); });
}

std::vector<const CLI::Option*> options(const CLI::App& app) {
    std::vector<const CLI::Option*> out;
    for (const CLI::Option* o : app.get_options())
        if (!o->get_group().empty()) out.push_back(o);
    return out;
}

// A subcommand's options and those of its own subcommands (cache list --json, cache trim ...).
std::vector<const CLI::Option*> optionsWithNested(const CLI::App& sub) {
    std::vector<const CLI::Option*> out = options(sub);
    for (const CLI::App* nested : visibleSubcommands(sub))
        for (const CLI::Option* o : options(*nested)) out.push_back(o);
    return out;
}

bool takesValue(const CLI::Option* o) { return o->get_expected_max() > 0; }  // flags expect 0

std::vector<std::string> names(const CLI::Option* o) {
    std::vector<std::string> out;
    for (const std::string& s : o->get_snames()) out.push_back("-" + s);
    for (const std::string& l : o->get_lnames()) out.push_back("--" + l);
    return out;
}

// Values worth completing for an option, by long name.
std::vector<std::string> valuesOf(const CLI::Option* o) {
    static const std::map<std::string, std::vector<std::string>> kValues = [] {
        std::vector<std::string> aovs;
        for (const std::string& v : enumNames(debugViewNames()))
            if (v != "final") aovs.push_back(v);
        return std::map<std::string, std::vector<std::string>>{{"tonemap", enumNames(toneMapperTable())},
                                                               {"ibl", enumNames(iblModeNames())},
                                                               {"view", enumNames(debugViewNames())},
                                                               {"aov", aovs}};
    }();
    for (const std::string& l : o->get_lnames())
        if (auto it = kValues.find(l); it != kValues.end()) return it->second;
    return {};
}

std::string join(const std::vector<std::string>& words, const char* sep = " ") {
    std::string out;
    for (const std::string& w : words) out += (out.empty() ? "" : sep) + w;
    return out;
}

// roff: a backslash and leading dots/quotes must not be read as requests; '-' is \- in options;
// non-ASCII characters (UTF-8) become groff's \[uXXXX] so the page needs no input encoding.
std::string roff(const std::string& text) {
    std::string out;
    bool lineStart = true;
    for (size_t i = 0; i < text.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if (lineStart && (c == '.' || c == '\'')) out += "\\&";
        lineStart = c == '\n';
        if (c == '\\') out += "\\e";
        else if (c == '-') out += "\\-";
        else if (c < 0x80) out += char(c);
        else {
            const int length = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : 2;
            unsigned codePoint = c & (0xFF >> (length + 1));
            for (int k = 1; k < length && i + 1 < text.size(); ++k) codePoint = (codePoint << 6) | (text[++i] & 0x3F);
            char buf[16];
            std::snprintf(buf, sizeof buf, "\\[u%04X]", codePoint);
            out += buf;
        }
    }
    return out;
}

void manOptions(std::ostringstream& out, const CLI::App& app) {
    for (const CLI::Option* o : options(app)) {
        if (o->get_positional()) continue;
        std::string heading;
        for (const std::string& n : names(o)) heading += (heading.empty() ? "" : ", ") + ("\\fB" + roff(n) + "\\fR");
        if (takesValue(o)) heading += " \\fI" + roff(o->get_type_name()) + "\\fR";
        out << ".TP\n" << heading << "\n" << roff(o->get_description()) << "\n";
    }
}

std::string usageWords(const CLI::App& sub) {
    std::string words;
    for (const CLI::Option* o : options(sub))
        if (o->get_positional()) words += " " + std::string(o->get_required() ? "" : "[") + o->get_name() + (o->get_required() ? "" : "]");
    return words;
}

// Escapes a description for a zsh _arguments spec or _describe entry.
std::string zshText(const std::string& text) {
    std::string out;
    for (char c : text) {
        if (c == '\'') out += "'\\''";
        else if (c == '[' || c == ']' || c == ':' || c == '\\') out += std::string("\\") + c;
        else if (c == '\n') out += ' ';
        else out += c;
    }
    return out.size() > 100 ? out.substr(0, 97) + "..." : out;
}

// "a headless, physically based renderer ..." from "pbrender — a headless, ...".
std::string summaryOf(const CLI::App& app) {
    const std::string& d = app.get_description();
    const size_t dash = d.find(" — ");
    return dash == std::string::npos ? d : d.substr(dash + std::string(" — ").size());
}

}  // namespace

std::string manPage(const CLI::App& app) {
    std::ostringstream out;
    out << ".TH PBRENDER 1 \"\" \"pbrender " << version() << "\" \"User Commands\"\n"
        << ".\\\" Generated from the command-line definitions by `pbrender man`; do not edit.\n"
        << ".SH NAME\npbrender \\- " << roff(summaryOf(app)) << "\n"
        << ".SH SYNOPSIS\n.B pbrender\n[\\fIOPTIONS\\fR] \\fICOMMAND\\fR [\\fIARGS\\fR]\n"
        << ".SH DESCRIPTION\n" << roff(app.get_description()) << "\n.SH GLOBAL OPTIONS\n";
    manOptions(out, app);
    out << ".SH COMMANDS\n";
    for (const CLI::App* sub : visibleSubcommands(app)) {
        out << ".SS \"pbrender " << sub->get_name() << roff(usageWords(*sub)) << " [OPTIONS]\"\n"
            << roff(sub->get_description()) << "\n";
        for (const CLI::Option* o : options(*sub))
            if (o->get_positional()) out << ".TP\n\\fI" << o->get_name() << "\\fR\n" << roff(o->get_description()) << "\n";
        manOptions(out, *sub);
        for (const CLI::App* nested : visibleSubcommands(*sub)) {
            out << ".TP\n\\fB" << nested->get_name() << "\\fR\n" << roff(nested->get_description()) << "\n";
            for (const CLI::Option* o : options(*nested))
                if (!o->get_positional())
                    out << ".br\n" << roff(join(names(o), ", ")) << (takesValue(o) ? " " + roff(o->get_type_name()) : "")
                        << ": " << roff(o->get_description()) << "\n";
        }
        if (!sub->get_footer().empty()) out << ".PP\n" << roff(sub->get_footer()) << "\n";
    }
    out << ".SH NOTES\n.nf\n" << roff(app.get_footer()) << "\n.fi\n"
        << ".SH ENVIRONMENT\n"
        << ".TP\n.B PBRENDER_ASSET_ROOT\nRoot of the shared assets relative scene paths fall back to (models/, environments/).\n"
        << ".TP\n.B PBRENDER_SEARCH_PATH\nColon-separated folders where relative scene paths are looked up.\n"
        << ".TP\n.B PBRENDER_CACHE_MAX_SIZE\nSize cap of the IBL cache, e.g. 500M or 2G (default 2G; 0: no limit).\n"
        << ".TP\n.B XDG_CACHE_HOME\nThe IBL cache is $XDG_CACHE_HOME/pbrender (default ~/.cache/pbrender).\n"
        << ".SH SEE ALSO\n.BR idiff (1),\n.BR oiiotool (1)\n";
    return out.str();
}

std::string bashCompletion(const CLI::App& app) {
    std::ostringstream out;
    std::vector<std::string> subs, top;
    for (const CLI::App* s : visibleSubcommands(app)) subs.push_back(s->get_name());
    for (const CLI::Option* o : options(app))
        for (const std::string& n : names(o)) top.push_back(n);
    out << "# bash completion for pbrender, generated by `pbrender completion bash`.\n"
        << "_pbrender() {\n"
        << "    local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD-1]} sub= nested= i\n"
        << "    for ((i = 1; i < COMP_CWORD; i++)); do\n"
        << "        case ${COMP_WORDS[i]} in\n"
        << "            " << join(subs, "|") << ") [[ -z $sub ]] && sub=${COMP_WORDS[i]} || nested=${COMP_WORDS[i]} ;;\n"
        << "        esac\n    done\n"
        << "    local words= values= takes=\n    case $sub in\n"
        << "        '') words='" << join(subs) << " " << join(top) << "' ;;\n";
    for (const CLI::App* s : visibleSubcommands(app)) {
        std::vector<std::string> words, valued;
        for (const CLI::App* n : visibleSubcommands(*s)) words.push_back(n->get_name());
        const std::vector<const CLI::Option*> opts = optionsWithNested(*s);
        for (const CLI::Option* o : opts) {
            if (o->get_positional()) continue;
            for (const std::string& n : names(o)) {
                words.push_back(n);
                if (takesValue(o)) valued.push_back(n);
            }
        }
        out << "        " << s->get_name() << ") words='" << join(words) << "' takes='" << join(valued) << "'\n"
            << "            case $prev in\n";
        for (const CLI::Option* o : opts)
            if (takesValue(o) && !valuesOf(o).empty())
                out << "                " << join(names(o), "|") << ") values='" << join(valuesOf(o)) << "' ;;\n";
        out << "            esac ;;\n";
    }
    out << "    esac\n"
        << "    if [[ -n $values ]]; then COMPREPLY=($(compgen -W \"$values\" -- \"$cur\")); return; fi\n"
        << "    if [[ \" $takes \" == *\" $prev \"* ]]; then COMPREPLY=($(compgen -f -- \"$cur\")); return; fi\n"
        << "    if [[ $cur == -* || -z $sub ]]; then COMPREPLY=($(compgen -W \"$words\" -- \"$cur\")); return; fi\n"
        << "    COMPREPLY=($(compgen -W \"$words\" -- \"$cur\") $(compgen -f -- \"$cur\"))\n"
        << "}\ncomplete -o filenames -o bashdefault -F _pbrender pbrender\n";
    return out.str();
}

std::string zshCompletion(const CLI::App& app) {
    std::ostringstream out;
    out << "#compdef pbrender\n# zsh completion for pbrender, generated by `pbrender completion zsh`.\n"
        << "_pbrender() {\n    local -a commands\n    commands=(\n";
    for (const CLI::App* s : visibleSubcommands(app))
        out << "        '" << s->get_name() << ":" << zshText(s->get_description()) << "'\n";
    out << "    )\n    if (( CURRENT == 2 )); then\n        _describe 'command' commands\n"
        << "        _arguments '(-q --quiet)'{-q,--quiet}'[only warnings and errors]' '(-v --verbose)'{-v,--verbose}'[more detail]' '--help' '--version'\n"
        << "        return\n    fi\n    local command=$words[2]\n    shift words\n    (( CURRENT-- ))\n    case $command in\n";
    for (const CLI::App* s : visibleSubcommands(app)) {
        out << "        " << s->get_name() << ")\n            _arguments -s";
        const std::vector<const CLI::Option*> opts = optionsWithNested(*s);
        for (const CLI::Option* o : opts) {
            if (o->get_positional()) continue;
            for (const std::string& n : names(o)) {
                out << " \\\n                '" << (o->get_expected_max() > 1 ? "*" : "") << n << "[" << zshText(o->get_description())
                    << "]";
                if (takesValue(o)) {
                    const std::vector<std::string> v = valuesOf(o);
                    out << ":" << zshText(o->get_type_name()) << ":" << (v.empty() ? "_files" : "(" + join(v) + ")");
                }
                out << "'";
            }
        }
        std::vector<std::string> nested;
        for (const CLI::App* n : visibleSubcommands(*s)) nested.push_back(n->get_name());
        out << " \\\n                '*:" << (nested.empty() ? "file:_files" : "action:(" + join(nested) + ")") << "'\n            ;;\n";
    }
    out << "    esac\n}\n_pbrender \"$@\"\n";
    return out.str();
}

}  // namespace pbr::cli
