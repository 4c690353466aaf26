// Sizes people type and read: "500M", "2G", "1.5GiB" ↔ bytes; "12.3 MiB".
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace pbr {

// A non-negative number with an optional binary unit: K/M/G/T, KB/KiB, ... (all powers of 1024;
// no unit = bytes). nullopt when it is not one.
std::optional<std::uintmax_t> parseByteSize(std::string_view text);

// "0 B", "512 B", "12.3 KiB", "1.5 GiB".
std::string formatBytes(std::uintmax_t bytes);

}  // namespace pbr
