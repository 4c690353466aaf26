// The one place where JSON text becomes a document: nlohmann's exceptions never reach people raw,
// every failure is an InputError located in the text (FILE:LINE:COL, and the JSON pointer where
// one is known).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "core/error.h"

namespace pbr {

// What parseJsonText throws: the location and the problem, also separately.
class JsonTextError : public InputError {
  public:
    JsonTextError(std::string where, std::string problem)
        : InputError(where, problem), where_(std::move(where)), problem_(std::move(problem)) {}
    const std::string& where() const { return where_; }
    const std::string& problem() const { return problem_; }

  private:
    std::string where_, problem_;
};

struct JsonTextOptions {
    bool allowComments = false;  // `//` and `/* */`, as scene files allow
    // An object naming a key twice is an error (nlohmann keeps the last one silently, so a
    // typo-free but duplicated "width" would be ignored without a word).
    bool rejectDuplicateKeys = true;
};

// Parses `text`; `source` names it in messages (a file name, or "--set 2 'a=b'"). Throws
// JsonTextError: "SOURCE:LINE:COL: <what is wrong>" for a syntax error, and
// "SOURCE:/json/pointer: number 1e999 does not fit a double (line L, column C)" for a number
// that overflows, and "SOURCE:/a/key: duplicate key 'key' in one object" unless allowed.
nlohmann::json parseJsonText(std::string_view text, const std::string& source,
                             JsonTextOptions options = {});

// nlohmann's exception text without its "[json.exception.parse_error.101] " prefix, for
// messages quoting an error a library reported (tinygltf passes nlohmann's text on).
std::string withoutJsonExceptionPrefix(std::string_view message);

// `value.dump()` that never throws: invalid UTF-8 in strings is replaced, not an exception.
std::string dumpJson(const nlohmann::json& value, int indent = -1);
std::string dumpJson(const nlohmann::ordered_json& value, int indent = -1);  // keys as inserted

}  // namespace pbr
