// Replays fuzz inputs without libFuzzer (the normal GCC build's ctest): calls the target's
// LLVMFuzzerTestOneInput once per file of every file or folder argument (folders recursively,
// in sorted order). A finding aborts the process, so the test fails and names the input.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "fuzz_support.h"

namespace fs = std::filesystem;

static void replay(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), {});
    std::fprintf(stderr, "replay: %s (%zu bytes)\n", file.c_str(), bytes.size());
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
}

int main(int argc, char** argv) {
    size_t count = 0;
    for (int i = 1; i < argc; ++i) {
        std::vector<fs::path> files;
        if (fs::is_directory(argv[i])) {
            for (const auto& e : fs::recursive_directory_iterator(argv[i]))
                if (e.is_regular_file()) files.push_back(e.path());
            std::sort(files.begin(), files.end());
        } else {
            files.emplace_back(argv[i]);
        }
        for (const fs::path& f : files) replay(f);
        count += files.size();
    }
    if (count == 0) {
        std::fprintf(stderr, "replay: no input files given\n");
        return 1;
    }
    std::fprintf(stderr, "replay: %zu input(s), no finding\n", count);
    return 0;
}
