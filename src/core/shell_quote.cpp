#include "core/shell_quote.h"

namespace pbr {

std::string shellQuote(std::string_view text) {
    constexpr std::string_view kSafe =
        "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._/:=+,-@%";
    if (!text.empty() && text.find_first_not_of(kSafe) == std::string_view::npos)
        return std::string(text);
    std::string quoted = "'";
    for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

std::string shellJoin(const std::vector<std::string>& words) {
    std::string line;
    for (const std::string& w : words) line += (line.empty() ? "" : " ") + shellQuote(w);
    return line;
}

}  // namespace pbr
