#include "core/suggest.h"

#include <algorithm>
#include <cctype>

namespace pbr {

size_t editDistance(std::string_view a, std::string_view b) {
    std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        cur[0] = i;
        for (size_t j = 1; j <= b.size(); ++j) {
            const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                              std::tolower(static_cast<unsigned char>(b[j - 1]));
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (same ? 0 : 1)});
        }
        std::swap(prev, cur);
    }
    return prev[b.size()];
}

std::string joinNames(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + ("'" + n + "'");
    return out.empty() ? "(none)" : out;
}

std::string unknownNameMessage(std::string_view what, std::string_view name,
                               const std::vector<std::string>& allowed) {
    const std::string head = "unknown " + std::string(what) + " '" + std::string(name) + "'";
    const std::string* best = nullptr;
    size_t bestDistance = 0;
    for (const std::string& candidate : allowed) {
        const size_t d = editDistance(name, candidate);
        if (!best || d < bestDistance) best = &candidate, bestDistance = d;
    }
    // A suggestion only when it is plausibly a typo, not merely the least different name.
    const size_t limit = std::max<size_t>(2, name.size() / 3);
    if (best && bestDistance <= limit) return head + " (did you mean '" + *best + "'?)";
    return head + "; allowed: " + joinNames(allowed);
}

}  // namespace pbr
