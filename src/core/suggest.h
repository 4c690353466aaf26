// "Did you mean ...?" for misspelt names: keys of scene and tolerance files, enum values.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace pbr {

// Case-insensitive Levenshtein distance.
size_t editDistance(std::string_view a, std::string_view b);

// "unknown key 'x' (did you mean 'y'?)" or "unknown key 'x'; allowed: 'a', 'b', 'c'".
std::string unknownNameMessage(std::string_view what, std::string_view name,
                               const std::vector<std::string>& allowed);

// "'a', 'b', 'c'" ("(none)" when empty).
std::string joinNames(const std::vector<std::string>& names);

}  // namespace pbr
