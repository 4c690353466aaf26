#include "cli/app.h"

#include <algorithm>
#include <cstdio>
#include <new>
#include <vector>

#include "cli/command.h"
#include "core/error.h"
#include "core/json_text.h"
#include "core/log.h"
#include "core/suggest.h"
#include "core/version.h"

namespace pbr::cli {
namespace {

constexpr const char* kFooter = R"(Examples:
  pbrender render -o out/spheres.png -o out/spheres.exr     # the built-in sphere grid
  pbrender render scenes/damaged-helmet.json -o helmet.png --width 1024 --height 1024
  pbrender render scene.json --set camera.fov=30 --set 'lights[0].color=[1,0.8,0.6]' -o a.exr
  pbrender render scene.json --dump-scene                   # resolved scene, camera included
  pbrender render scenes/helmet-turntable.json -o frames/helmet_####.png --video helmet.mp4
  pbrender render scenes/helmet-turntable.json --shard 2/8 --skip-existing -o frames/helmet_####.png
  pbrender compare golden.exr candidate.exr --flip-mean 0.01 --diff diff.png
  pbrender compare goldens/ renders/ --junit junit.xml --report report.html
  pbrender validate scenes/*.json
  pbrender info                                             # devices, asset root, cache
  pbrender cache list

Exit codes: 0 success, 1 a render or comparison failed, 2 bad usage or bad input,
3 compare passed but over a --warn-* threshold, 130/143/129 interrupted by SIGINT/SIGTERM/SIGHUP
(finished outputs stay; unfinished ones leave no file).
Messages go to stderr; stdout carries only machine-readable output (--json, --dump-scene, info,
cache list). Errors name where a value came from: FILE:/json/pointer, --set N, or the flag.
Environment: PBRENDER_ASSET_ROOT, PBRENDER_SEARCH_PATH, PBRENDER_CACHE_MAX_SIZE, XDG_CACHE_HOME.
Documentation: man pbrender, README.md and docs/ in the source tree.)";

// "pbrender render" when the parse failed inside `render`: the help that explains the error.
std::string commandPath(const CLI::App& app) {
    std::string path = app.get_name();
    for (const CLI::App* cur = &app;;) {
        const CLI::App* next = nullptr;
        for (const CLI::App* sub : cur->get_subcommands([](const CLI::App*) { return true; }))
            if (sub->parsed()) next = sub;
        if (!next) return path;
        path += " " + next->get_name();
        cur = next;
    }
}

}  // namespace

int runApp(int argc, const char* const* argv) {
    CLI::App app{"pbrender — a headless, physically based renderer for glTF 2.0 (and OBJ, FBX, PLY, STL, DAE) scenes", "pbrender"};
    app.footer(kFooter);
    app.set_version_flag("--version", versionLine(),
                         "Print the version, git commit and build type, and exit");
    app.require_subcommand(1);
    app.fallthrough();  // -q/-v may also follow the subcommand
    bool quiet = false, verbose = false;
    app.add_flag("-q,--quiet", quiet, "Only print warnings and errors");
    app.add_flag("-v,--verbose", verbose,
                 "Print more detail: resolved paths (scene, search path, models, environment, "
                 "cache, outputs) and per-stage timings");

    std::vector<Command> commands = {registerRenderCommand(app), registerInfoCommand(app),
                                     registerCompareCommand(app), registerValidateCommand(app),
                                     registerCacheCommand(app), registerCompletionCommand(app),
                                     registerManCommand(app)};
    if (argc <= 1) {  // bare `pbrender`: the overview, not an error
        std::printf("%s", app.help().c_str());
        return kExitOk;
    }
    std::vector<std::string> names;  // of the visible subcommands
    for (const CLI::App* sub :
         app.get_subcommands([](const CLI::App* s) { return !s->get_group().empty(); }))
        names.push_back(sub->get_name());
    if (const std::string first = argv[1];
        first[0] != '-' && std::find(names.begin(), names.end(), first) == names.end() &&
        !app.get_subcommands([&](const CLI::App* s) { return s->get_name() == first; }).size()) {
        std::fprintf(stderr, "error: %s\nRun 'pbrender --help' for usage.\n",
                     unknownNameMessage("subcommand", first, names).c_str());
        return kExitBadInput;
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);  // --help: printed to stdout, exit 0
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "error: %s\nRun '%s --help' for usage.\n", e.what(),
                     commandPath(app).c_str());
        return kExitBadInput;
    }
    log::setLevel(quiet ? log::Level::Quiet : verbose ? log::Level::Verbose : log::Level::Normal);
    try {
        for (const Command& command : commands)
            if (command.app->parsed()) return command.run();
        return kExitBadInput;
    } catch (const InputError& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return kExitBadInput;
    } catch (const RenderError& e) {
        std::fprintf(stderr, "error: render failed: %s\n", e.what());
        return kExitFailed;
    } catch (const nlohmann::json::exception& e) {  // a bug: input JSON is read by core/json_text
        std::fprintf(stderr, "error: internal error: %s\n",
                     withoutJsonExceptionPrefix(e.what()).c_str());
        return kExitFailed;
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "error: out of memory: free memory, or render a smaller frame or scene "
                             "(docs/scene-format.md, Resource limits)\n");
        return kExitFailed;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return kExitFailed;
    }
}

}  // namespace pbr::cli
