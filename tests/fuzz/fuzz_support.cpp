#include "fuzz_support.h"

#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <exception>
#include <fstream>
#include <string>

#include "core/error.h"

namespace pbr::fuzz {

namespace fs = std::filesystem;

namespace {

fs::path makePrivateDir() {
    std::string pattern = (fs::temp_directory_path() / "pbrender-fuzz-XXXXXX").string();
    if (!mkdtemp(pattern.data())) {  // mkdtemp creates it with mode 0700
        std::perror("pbrender fuzz: mkdtemp");
        std::abort();
    }
    return pattern;
}

}  // namespace

const fs::path& privateDir() {
    static const fs::path dir = [] {
        fs::path d = makePrivateDir();
        std::atexit([] {
            std::error_code ec;
            fs::remove_all(privateDir(), ec);
        });
        return d;
    }();
    return dir;
}

void clearPrivateDir() {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(privateDir())) fs::remove_all(entry.path(), ec);
}

fs::path writeFile(std::string_view name, const uint8_t* data, size_t size) {
    const fs::path path = privateDir() / name;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    if (!out.flush()) {
        std::fprintf(stderr, "pbrender fuzz: cannot write %s\n", path.c_str());
        std::abort();
    }
    return path;
}

fs::path writeInput(std::string_view name, const uint8_t* data, size_t size) {
    clearPrivateDir();  // only this input is there: nothing an earlier one left can be read
    return writeFile(name, data, size);
}

void expectOnlyInputErrors(const std::function<void()>& body) {
    try {
        body();
    } catch (const InputError&) {
        // Bad input, reported as such: what pbrender must do.
    } catch (const std::exception& e) {
        std::fprintf(stderr, "pbrender fuzz: not an InputError: %s\n", e.what());
        std::abort();
    }
}

}  // namespace pbr::fuzz
