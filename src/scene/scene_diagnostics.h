// Collecting scene problems with their JSON pointers, so one pass reports all of them, and the
// small text helpers messages need (pointer escaping, "did you mean", line:column).
#pragma once

#include <cstddef>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "core/suggest.h"  // editDistance, unknownNameMessage, joinNames
#include "scene/scene_json.h"

namespace pbr {

// A --set or flag applied to the document, and the pointer of the value it wrote.
struct AppliedOverride {
    std::string pointer;  // "/camera/fov"
    std::string origin;   // "--set 2 'camera.fov=abc'", "--tonemap filmic"
};

// True if `pointer` is `ancestor` or lies inside it ("/a/b" is within "/a", "/ab" is not).
bool pointerWithin(const std::string& pointer, const std::string& ancestor);

struct Diagnostics {
    std::string file;  // as shown in messages
    std::vector<SceneProblem> problems;
    std::vector<AppliedOverride> overrides;  // in the order applied: the last one wins

    void error(const std::string& pointer, const std::string& message);
    void missingFile(const std::string& pointer, const std::string& message);
    // "FILE:/pointer", or "ORIGIN: /pointer" when an override wrote the value there.
    std::string where(const std::string& pointer) const;
    void throwIfAny() const;

  private:
    std::string withOverrideNote(const std::string& pointer, const std::string& message) const;
};

// The name a scene file has in messages: its path as given, or "<built-in scene>".
std::string displayName(const std::filesystem::path& sourceFile);

// RFC 6901: "~" → "~0", "/" → "~1".
std::string childPointer(const std::string& parent, std::string_view key);
std::string childPointer(const std::string& parent, size_t index);

}  // namespace pbr
