// Quoting for command lines people copy back into a shell (reproduce commands, messages).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace pbr {

// `text` as one POSIX shell word: unchanged when it holds only safe characters, else in single
// quotes ("a b" → 'a b', "it's" → 'it'\''s').
std::string shellQuote(std::string_view text);

// The words quoted and joined by spaces.
std::string shellJoin(const std::vector<std::string>& words);

}  // namespace pbr
