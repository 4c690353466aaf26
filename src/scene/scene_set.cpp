// --set PATH=VALUE: edits the JSON document before validation, so overrides are checked exactly
// like the file itself.
#include <cctype>

#include "core/json_text.h"
#include "core/shell_quote.h"
#include "scene/scene_diagnostics.h"
#include "scene/scene_json.h"
#include "scene/scene_parse_parts.h"

namespace pbr {

namespace {

using nlohmann::json;

struct Segment {
    enum Kind { Key, Index, Append } kind = Key;
    std::string key;
    size_t index = 0;
};

// "a.b[2]["x.y"][+]" → segments. Throws std::string describing a syntax error.
std::vector<Segment> parsePath(std::string_view path) {
    std::vector<Segment> segments;
    size_t i = 0;
    bool expectKey = true;  // at the start or after '.'
    while (i < path.size()) {
        if (path[i] == '[') {
            const size_t close = path.find(']', i);
            if (close == std::string_view::npos) throw std::string("missing ']'");
            std::string_view inner = path.substr(i + 1, close - i - 1);
            Segment s;
            if (inner.size() >= 2 && inner.front() == '"' && inner.back() == '"') {
                s.key = std::string(inner.substr(1, inner.size() - 2));
            } else if (inner == "+") {
                s.kind = Segment::Append;
            } else {
                if (inner.empty()) throw std::string("empty [] (use [N], [+] or [\"key\"])");
                for (char c : inner)
                    if (!std::isdigit(static_cast<unsigned char>(c)))
                        throw "'[" + std::string(inner) + "]' is not an index (use [N], [+] or [\"key\"])";
                // Arrays in a scene are far shorter; more digits would overflow std::stoul.
                if (inner.size() > 9)
                    throw "index [" + std::string(inner) + "] is too large (at most 999999999)";
                s.kind = Segment::Index;
                s.index = std::stoul(std::string(inner));
            }
            segments.push_back(s);
            i = close + 1;
            expectKey = false;
        } else if (path[i] == '.') {
            if (expectKey) throw std::string("empty key before '.'");
            expectKey = true;
            ++i;
        } else {
            if (!expectKey) throw std::string("expected '.' or '[' after ']'");
            const size_t end = path.find_first_of(".[", i);
            const size_t stop = end == std::string_view::npos ? path.size() : end;
            segments.push_back({Segment::Key, std::string(path.substr(i, stop - i)), 0});
            i = stop;
            expectKey = false;
        }
    }
    if (segments.empty() || expectKey) throw std::string("empty key");
    return segments;
}

// The '=' that ends the path, skipping any inside ["..."].
size_t findAssignment(std::string_view text) {
    bool quoted = false;
    for (size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '"') quoted = !quoted;
        else if (text[i] == '=' && !quoted) return i;
    }
    return std::string_view::npos;
}

std::string describe(const std::string& soFar) { return soFar.empty() ? "the document" : "'" + soFar + "'"; }

std::string step(const std::string& soFar, const Segment& s) {
    if (s.kind == Segment::Index) return soFar + "[" + std::to_string(s.index) + "]";
    if (s.kind == Segment::Append) return soFar + "[+]";
    return soFar.empty() ? s.key : soFar + "." + s.key;
}

// Descends one segment, creating objects (and arrays for [+]) where nothing exists yet.
json& descend(json& cur, const Segment& s, const std::string& soFar) {
    if (s.kind == Segment::Key) {
        if (cur.is_null()) cur = json::object();
        if (!cur.is_object())
            throw describe(soFar) + " is " + cur.type_name() + ", not an object; cannot set '" + s.key + "'";
        return cur[s.key];
    }
    if (s.kind == Segment::Append && cur.is_null()) cur = json::array();
    if (!cur.is_array()) throw describe(soFar) + " is " + cur.type_name() + ", not an array";
    if (s.kind == Segment::Append) {
        cur.push_back(nullptr);
        return cur.back();
    }
    if (s.index >= cur.size())
        throw "index " + std::to_string(s.index) + " out of range: " + describe(soFar) + " has " +
            std::to_string(cur.size()) + " element(s)";
    return cur[s.index];
}

// Sets (or with null, removes) the last segment's value; returns its pointer, nullopt if removed.
std::optional<std::string> assign(json& parent, const Segment& last, const std::string& soFar,
                                  const std::string& parentPointer, json value) {
    if (value.is_null() && last.kind == Segment::Key) {  // null removes the key (back to default)
        if (parent.is_object()) parent.erase(last.key);
        else if (!parent.is_null())
            throw describe(soFar) + " is " + parent.type_name() + ", not an object";
        return std::nullopt;
    }
    if (value.is_null() && last.kind == Segment::Index) {
        descend(parent, last, soFar);  // range and type check
        parent.erase(last.index);
        return std::nullopt;
    }
    json& slot = descend(parent, last, soFar);
    slot = std::move(value);
    if (last.kind == Segment::Key) return childPointer(parentPointer, last.key);
    return childPointer(parentPointer,
                        last.kind == Segment::Append ? parent.size() - 1 : last.index);
}

std::string pointerStep(const std::string& pointer, const Segment& s, const json& parent) {
    if (s.kind == Segment::Key) return childPointer(pointer, s.key);
    return childPointer(pointer, s.kind == Segment::Append ? parent.size() - 1 : s.index);
}

// Text that starts like a JSON array, object or string must be JSON: "[1,2" is a typo, not a
// string. Anything else that is not JSON is a string (names, paths).
json parseSetValue(std::string_view text) {
    const size_t first = text.find_first_not_of(" \t");
    const bool mustBeJson = first != std::string_view::npos &&
                            std::string_view("[{\"").find(text[first]) != std::string_view::npos;
    try {
        return parseJsonText(text, "value");
    } catch (const JsonTextError& e) {
        const bool overflow = e.problem().find("does not fit") != std::string::npos;
        if (!mustBeJson && !overflow) return std::string(text);
        const std::string& where = e.where();
        const std::string column = where.substr(where.find_last_of(':') + 1);
        if (overflow) throw e.problem().substr(0, e.problem().find(" (line"));
        throw "value '" + std::string(text) + "' is not valid JSON: " + e.problem() +
            " at column " + column +
            " (to set a string that starts with [, { or \", write it as a JSON string, e.g. "
            "'\"[text\"')";
    }
}

// Earlier overrides' pointers after the array element at `removed` was erased: those inside it
// are gone, later siblings move down by one.
void shiftAfterRemoval(std::vector<AppliedOverride>& applied, const std::string& removed) {
    const size_t slash = removed.find_last_of('/');
    const std::string array = removed.substr(0, slash + 1);
    const size_t index = std::stoul(removed.substr(slash + 1));
    std::vector<AppliedOverride> kept;
    for (AppliedOverride& a : applied) {
        if (pointerWithin(a.pointer, removed)) continue;
        if (a.pointer.compare(0, array.size(), array) == 0) {
            const size_t end = a.pointer.find('/', array.size());
            const std::string element = a.pointer.substr(array.size(), end - array.size());
            if (!element.empty() && element.find_first_not_of("0123456789") == std::string::npos &&
                std::stoul(element) > index)
                a.pointer = array + std::to_string(std::stoul(element) - 1) +
                            (end == std::string::npos ? "" : a.pointer.substr(end));
        }
        kept.push_back(std::move(a));
    }
    applied = std::move(kept);
}

void applyOne(json& doc, std::string_view assignment, const std::string& origin,
              std::vector<AppliedOverride>& applied, std::vector<SceneProblem>& problems) {
    try {
        const size_t eq = findAssignment(assignment);
        if (eq == std::string_view::npos) throw std::string("expected PATH=VALUE");
        json value = parseSetValue(assignment.substr(eq + 1));
        const std::vector<Segment> segments = parsePath(assignment.substr(0, eq));
        json* cur = &doc;
        std::string soFar, pointer;
        std::optional<std::string> created;  // the outermost object this override created
        for (size_t i = 0; i + 1 < segments.size(); ++i) {
            json& parent = *cur;
            const bool exists = segments[i].kind == Segment::Index ||
                                (segments[i].kind == Segment::Key && parent.is_object() &&
                                 parent.contains(segments[i].key));
            cur = &descend(parent, segments[i], soFar);
            pointer = pointerStep(pointer, segments[i], parent);
            if (!exists && !created) created = pointer;
            soFar = step(soFar, segments[i]);
        }
        const Segment& last = segments.back();
        const std::optional<std::string> target =
            assign(*cur, last, soFar, pointer, std::move(value));
        if (target)
            applied.push_back({created.value_or(*target), origin});
        else if (last.kind == Segment::Index)
            shiftAfterRemoval(applied, childPointer(pointer, last.index));
    } catch (const std::string& problem) {
        problems.push_back({origin, problem, false});
    }
}

}  // namespace

std::string setOrigin(size_t index, std::string_view assignment) {
    return "--set " + std::to_string(index + 1) + " '" + std::string(assignment) + "'";
}

std::string flagOrigin(const FlagOverride& flag) {
    return flag.flag + " " + shellQuote(flag.value);
}

std::optional<std::string> applySetOverride(json& doc, std::string_view assignment,
                                            const std::string& origin) {
    std::vector<AppliedOverride> applied;
    std::vector<SceneProblem> problems;
    const std::string name = origin.empty() ? "--set '" + std::string(assignment) + "'" : origin;
    applyOne(doc, assignment, name, applied, problems);
    if (!problems.empty()) throw InputError(problems.front().where, problems.front().message);
    if (applied.empty()) return std::nullopt;
    return applied.front().pointer;
}

std::vector<AppliedOverride> applyOverrides(json& doc, const SceneLoadOptions& options) {
    std::vector<AppliedOverride> applied;
    std::vector<SceneProblem> problems;
    for (size_t i = 0; i < options.sets.size(); ++i)
        applyOne(doc, options.sets[i], setOrigin(i, options.sets[i]), applied, problems);
    for (const FlagOverride& flag : options.flags)
        applyOne(doc, flag.assignment, flagOrigin(flag), applied, problems);
    if (!problems.empty()) throw SceneError(problems);
    return applied;
}

Scene applySetsToScene(const Scene& scene, const SceneLoadOptions& options) {
    json doc = sceneToJson(scene);
    const std::vector<AppliedOverride> applied = applyOverrides(doc, options);
    return parseSceneDocument(doc, scene.sourceFile, options, applied);
}

}  // namespace pbr
