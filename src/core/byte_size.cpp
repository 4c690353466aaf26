#include "core/byte_size.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace pbr {

std::optional<std::uintmax_t> parseByteSize(std::string_view text) {
    double value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || !(value >= 0) || !std::isfinite(value)) return std::nullopt;
    std::string unit(end, text.data() + text.size());
    for (char& c : unit) c = char(std::toupper(static_cast<unsigned char>(c)));
    if (unit.size() > 1 && unit.back() == 'B') unit.pop_back();  // "MB", "MiB" → "M", "MI"
    if (unit.size() == 2 && unit[1] == 'I') unit.pop_back();
    const std::string_view units = "KMGT";
    double scale = 1;
    if (!unit.empty() && unit != "B") {
        const size_t power = units.find(unit);
        if (unit.size() != 1 || power == std::string_view::npos) return std::nullopt;
        scale = std::pow(1024.0, double(power + 1));
    }
    const double bytes = value * scale;
    if (bytes > 9e18) return std::nullopt;
    return std::uintmax_t(std::llround(bytes));
}

std::string formatBytes(std::uintmax_t bytes) {
    if (bytes < 1024) return std::to_string(bytes) + " B";
    const char* units[] = {"KiB", "MiB", "GiB", "TiB"};
    double v = double(bytes) / 1024;
    int u = 0;
    while (v >= 1024 && u < 3) v /= 1024, ++u;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f %s", v, units[u]);
    return buf;
}

}  // namespace pbr
