// Shared by the libFuzzer targets (tests/fuzz/fuzz_*.cpp, docs/fuzzing.md): a private scratch
// folder for inputs the code under test reads by path, and the rule that bad input may only end in
// an InputError — any other exception is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace pbr::fuzz {

// A folder only this process uses (mode 0700 under $TMPDIR), created on first use and removed at
// exit. Targets write their input there, so every read the code under test makes stays inside it.
const std::filesystem::path& privateDir();

// Removes everything in privateDir().
void clearPrivateDir();
// Writes bytes to privateDir()/name (replacing it) and returns the path.
std::filesystem::path writeFile(std::string_view name, const uint8_t* data, size_t size);
// clearPrivateDir(), then writeFile(): the input is the only file there.
std::filesystem::path writeInput(std::string_view name, const uint8_t* data, size_t size);

// Runs `body`; an InputError (bad input, exit code 2 in pbrender) is the expected outcome of most
// inputs. Any other exception is a bug: it is printed and the process aborts, so libFuzzer keeps
// the input as a crash.
void expectOnlyInputErrors(const std::function<void()>& body);

}  // namespace pbr::fuzz
