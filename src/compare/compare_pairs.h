// What `pbrender compare REFERENCE CANDIDATE` compares: two files, two folders (every image
// matched by its path relative to the folder), or two frame sequences (patterns with a run of
// '#' such as frames/####.png, or printf's %04d, matched by frame number).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace pbr::compare {

struct ImagePair {
    std::string name;  // relative path or frame file name (folders, sequences); "" for two files
    std::filesystem::path reference, candidate;
    bool referenceMissing = false, candidateMissing = false;  // no counterpart in a folder/sequence
};

struct PairSet {
    bool many = false;  // folders or sequences: outputs such as --diff name folders
    std::vector<ImagePair> pairs;
};

// True for a path with a frame-number pattern: a run of '#' or %0Nd in its file name.
bool isSequencePattern(const std::filesystem::path& p);

// The pairs to compare, in name order. Throws InputError when one side is a folder or sequence
// and the other is not, or a folder/sequence holds no images at all.
PairSet matchInputs(const std::filesystem::path& reference, const std::filesystem::path& candidate);

}  // namespace pbr::compare
