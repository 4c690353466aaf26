// Runs the built pbrender executable in a subprocess and captures its exit code and output.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

struct RunResult {
    int exitCode = -1;
    std::string out;  // stdout
    std::string err;  // stderr
};

inline std::string readFile(const std::filesystem::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// The executable under test: the build's, or $PBRENDER_TEST_EXE (an installed binary, or an older
// build to check that a test fails without a fix).
inline std::string pbrenderExe() {
    const char* exe = std::getenv("PBRENDER_TEST_EXE");
    return exe && *exe ? exe : PBRENDER_EXE;
}

// `args` is appended to the executable path as shell words; `env` is prefixed (e.g. "A=1 ").
// The IBL cache goes to the build folder, so tests never read entries left by older builds.
// A path as one single-quoted shell word (test paths contain no quotes).
inline std::string shellQuoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

inline RunResult runPbrender(const std::string& args, const std::string& env = "") {
    static int counter = 0;
    const auto base = std::filesystem::temp_directory_path() /
                      ("pbr_cli_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    const std::string cmd = "XDG_CACHE_HOME='" PBR_BINARY_DIR "/test-cache' " + env + " '" +
                            pbrenderExe() + "' " + args + " >'" + base.string() + ".out' 2>'" +
                            base.string() + ".err'";
    const int status = std::system(cmd.c_str());
    RunResult r;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = readFile(base.string() + ".out");
    r.err = readFile(base.string() + ".err");
    std::filesystem::remove(base.string() + ".out");
    std::filesystem::remove(base.string() + ".err");
    return r;
}

inline std::filesystem::path freshTempDir(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / ("pbr_cli_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

inline bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

// Writes `text` to `file` (binary, replacing it) and returns the path.
inline std::filesystem::path writeText(const std::filesystem::path& file, const std::string& text) {
    std::ofstream(file, std::ios::binary) << text;
    return file;
}
