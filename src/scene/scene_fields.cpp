#include "scene/scene_fields.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/json_text.h"

namespace pbr {

namespace {

std::string formatBound(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

// ", got string \"abc\"": the type, and the value itself when it is short enough to quote.
std::string got(const json& v) {
    std::string text = std::string(", got ") + v.type_name();
    if (v.is_structured() || v.is_null()) return text;
    const std::string value = dumpJson(v);
    return value.size() <= 60 ? text + " " + value : text;
}

}  // namespace

bool Range::contains(double v) const {
    if (!std::isfinite(v)) return false;
    if (loOpen ? v <= lo : v < lo) return false;
    if (hiOpen ? v >= hi : v > hi) return false;
    return true;
}

std::string Range::describe() const {
    const bool hasLo = lo > -1e29, hasHi = hi < 1e29;
    if (hasLo && hasHi)
        return std::string("in ") + (loOpen ? "(" : "[") + formatBound(lo) + ", " + formatBound(hi) +
               (hiOpen ? ")" : "]");
    if (hasLo) return std::string(loOpen ? "> " : ">= ") + formatBound(lo);
    if (hasHi) return std::string(hiOpen ? "< " : "<= ") + formatBound(hi);
    return "finite";
}

std::optional<float> readNumber(Diagnostics& d, const json& v, const std::string& ptr, Range r) {
    if (!v.is_number()) {
        d.error(ptr, "expected a number" + got(v));
        return std::nullopt;
    }
    const double x = v.get<double>();
    if (!r.contains(x)) {
        d.error(ptr, "value " + formatBound(x) + " out of range: must be " + r.describe());
        return std::nullopt;
    }
    return float(x);
}

std::optional<int> readInteger(Diagnostics& d, const json& v, const std::string& ptr, long long lo,
                               long long hi) {
    const bool integral = v.is_number_integer() ||
                          (v.is_number_float() && std::nearbyint(v.get<double>()) == v.get<double>());
    if (!integral) {
        d.error(ptr, "expected an integer" + (v.is_number() ? ", got " + v.dump() : got(v)));
        return std::nullopt;
    }
    const double x = v.get<double>();
    if (x < double(lo) || x > double(hi)) {
        d.error(ptr, "value " + v.dump() + " out of range: must be in [" + std::to_string(lo) + ", " +
                         std::to_string(hi) + "]");
        return std::nullopt;
    }
    return int(x);
}

std::optional<bool> readBool(Diagnostics& d, const json& v, const std::string& ptr) {
    if (!v.is_boolean()) {
        d.error(ptr, "expected true or false" + got(v));
        return std::nullopt;
    }
    return v.get<bool>();
}

std::optional<std::string> readString(Diagnostics& d, const json& v, const std::string& ptr) {
    if (!v.is_string()) {
        d.error(ptr, "expected a string" + got(v));
        return std::nullopt;
    }
    std::string text = v.get<std::string>();
    // A NUL would cut a path short where the OS reads it: "victim.txt\u0000.png" names victim.txt.
    if (text.find('\0') != std::string::npos) {
        d.error(ptr, "the string contains a NUL character (\\u0000), which no path or name may hold");
        return std::nullopt;
    }
    return text;
}

std::optional<std::vector<float>> readNumbers(Diagnostics& d, const json& v, const std::string& ptr,
                                              size_t minCount, size_t maxCount, Range r) {
    const std::string count = minCount == maxCount
                                  ? std::to_string(minCount)
                                  : std::to_string(minCount) + " or " + std::to_string(maxCount);
    if (!v.is_array() || v.size() < minCount || v.size() > maxCount) {
        d.error(ptr, "expected an array of " + count + " numbers, got " +
                         (v.is_array() ? std::to_string(v.size()) + " elements" : v.type_name()));
        return std::nullopt;
    }
    std::vector<float> out;
    bool ok = true;
    for (size_t i = 0; i < v.size(); ++i) {
        const auto x = readNumber(d, v[i], childPointer(ptr, i), r);
        ok = ok && x.has_value();
        out.push_back(x.value_or(0.0f));
    }
    if (!ok) return std::nullopt;
    return out;
}

std::optional<glm::vec3> readVec3(Diagnostics& d, const json& v, const std::string& ptr, Range r) {
    const auto xs = readNumbers(d, v, ptr, 3, 3, r);
    if (!xs) return std::nullopt;
    return glm::vec3((*xs)[0], (*xs)[1], (*xs)[2]);
}

std::optional<glm::vec4> readColor(Diagnostics& d, const json& v, const std::string& ptr,
                                   bool allowAlpha, Range r) {
    const auto xs = readNumbers(d, v, ptr, 3, allowAlpha ? 4 : 3, r);
    if (!xs) return std::nullopt;
    return glm::vec4((*xs)[0], (*xs)[1], (*xs)[2], xs->size() == 4 ? (*xs)[3] : 1.0f);
}

ObjectReader::ObjectReader(Diagnostics& d, const json& v, std::string pointer,
                           const std::vector<std::string>& allowed)
    : diag(d), obj(v), ptr(std::move(pointer)) {
    if (!v.is_object()) {
        d.error(ptr.empty() ? "/" : ptr, "expected an object" + got(v));
        return;
    }
    ok = true;
    for (const auto& [key, value] : v.items()) {
        if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
            d.error(childPointer(ptr, key), unknownNameMessage("key", key, allowed));
    }
}

const json* ObjectReader::get(const char* key) const {
    if (!ok) return nullptr;
    const auto it = obj.find(key);
    return it == obj.end() ? nullptr : &*it;
}

void ObjectReader::require(const char* key, const std::string& why) const {
    if (ok && !get(key))
        diag.error(ptr.empty() ? "/" : ptr,
                   "missing required key '" + std::string(key) + "'" + (why.empty() ? "" : " " + why));
}

std::optional<std::filesystem::path> readPath(Diagnostics& d, const std::vector<SearchRoot>& roots,
                                              const json& v, const std::string& ptr, PathKind kind) {
    const auto text = readString(d, v, ptr);
    if (!text) return std::nullopt;
    if (text->empty()) {
        d.error(ptr, "empty path");
        return std::nullopt;
    }
    const ResolvedPath r = resolvePath(roots, *text, kind);
    if (!r.path && !r.wrongKind.empty()) d.error(ptr, notFoundMessage(*text, kind, r));
    else if (!r.path) d.missingFile(ptr, notFoundMessage(*text, kind, r));
    return r.path;
}

}  // namespace pbr
