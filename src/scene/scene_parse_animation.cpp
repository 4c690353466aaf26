// animation: frames, fps, turntable, keyframed tracks on --set paths, glTF clips. Track values are
// checked by applying each key to the document and validating it like the file itself.
#include <algorithm>

#include "scene/scene_parse_parts.h"

namespace pbr {

namespace {

const std::vector<std::string> kAnimationKeys = {"frames",    "fps",    "time",
                                                 "turntable", "tracks", "gltf"};
const std::vector<std::string> kTurntableKeys = {"rotate", "degrees"};
const std::vector<std::string> kTrackKeys = {"path", "interpolation", "keys"};
const std::vector<std::string> kKeyKeys = {"frame", "time", "value"};
const std::vector<std::string> kGltfKeys = {"model", "animation"};
constexpr size_t kMaxTrackComponents = 16;

std::optional<TurntableDesc> parseTurntable(Diagnostics& d, const json& v, const std::string& ptr) {
    TurntableDesc t;
    if (v.is_string()) {
        if (auto s = readEnum(d, v, ptr, turntableSubjectNames(), "turntable subject"))
            t.subject = *s;
        else
            return std::nullopt;
        return t;
    }
    ObjectReader r(d, v, ptr, kTurntableKeys);
    if (!r.ok) return std::nullopt;
    r.enumeration("rotate", t.subject, turntableSubjectNames(), "turntable subject");
    r.number("degrees", t.degrees, Range{-36000.0, 36000.0});
    return t;
}

// A key's value: a number, or an array of 1..16 numbers.
std::optional<std::vector<float>> readTrackValue(Diagnostics& d, const json& v,
                                                 const std::string& ptr) {
    if (v.is_number()) {
        if (auto x = readNumber(d, v, ptr, kAny)) return std::vector<float>{*x};
        return std::nullopt;
    }
    if (!v.is_array()) {
        d.error(ptr, std::string("a track value must be a number or an array of numbers, got ") +
                         v.type_name());
        return std::nullopt;
    }
    return readNumbers(d, v, ptr, 1, kMaxTrackComponents, kAny);
}

std::optional<TrackKey> parseKey(Diagnostics& d, const json& v, const std::string& ptr, float fps,
                                 bool& isArray) {
    TrackKey key;
    const json* value = nullptr;
    std::string valuePtr;
    if (v.is_array()) {  // [frame, value]
        if (v.size() != 2) {
            d.error(ptr,
                    "a key is [frame, value] or {\"frame\"|\"time\": ..., \"value\": ...}, got an "
                    "array of " +
                        std::to_string(v.size()) + " elements");
            return std::nullopt;
        }
        const auto f = readNumber(d, v[0], childPointer(ptr, 0), kNonNegative);
        if (!f) return std::nullopt;
        key.frame = *f;
        value = &v[1];
        valuePtr = childPointer(ptr, 1);
    } else {
        ObjectReader r(d, v, ptr, kKeyKeys);
        if (!r.ok) return std::nullopt;
        r.require("value");
        if (r.get("frame") && r.get("time")) {
            d.error(ptr, "give 'frame' or 'time', not both");
            return std::nullopt;
        }
        if (!r.get("frame") && !r.get("time")) {
            d.error(ptr, "missing 'frame' (frame number) or 'time' (seconds)");
            return std::nullopt;
        }
        std::optional<float> at;
        if (r.get("frame")) {
            r.number("frame", at, kNonNegative);
        } else {
            r.number("time", at, kNonNegative);
            if (at) at = *at * fps;
        }
        if (!at || !r.get("value")) return std::nullopt;
        key.frame = *at;
        value = r.get("value");
        valuePtr = r.at("value");
    }
    auto x = readTrackValue(d, *value, valuePtr);
    if (!x) return std::nullopt;
    key.value = std::move(*x);
    isArray = value->is_array();
    return key;
}

std::optional<TrackDesc> parseTrack(Diagnostics& d, const json& v, const std::string& ptr,
                                    float fps) {
    ObjectReader r(d, v, ptr, kTrackKeys);
    if (!r.ok) return std::nullopt;
    TrackDesc track;
    track.where = d.where(ptr);
    r.require("path");
    r.require("keys");
    if (const json* p = r.get("path")) {
        if (auto s = readString(d, *p, r.at("path"))) track.path = *s;
        if (track.path.rfind("animation", 0) == 0)
            d.error(r.at("path"), "a track cannot animate the animation block");
    }
    r.enumeration("interpolation", track.interpolation, trackInterpolationNames(), "interpolation");
    const json* keys = r.get("keys");
    if (!keys) return std::nullopt;
    if (!keys->is_array() || keys->empty()) {
        d.error(r.at("keys"), "expected a non-empty array of keys");
        return std::nullopt;
    }
    bool ok = !track.path.empty();
    for (size_t i = 0; i < keys->size(); ++i) {
        bool isArray = false;
        auto key = parseKey(d, (*keys)[i], childPointer(r.at("keys"), i), fps, isArray);
        if (!key) {
            ok = false;
            continue;
        }
        if (!track.keys.empty() &&
            (isArray != track.arrayValue || key->value.size() != track.keys[0].value.size())) {
            d.error(childPointer(r.at("keys"), i),
                    "every key of a track needs a value of the same shape as key 0");
            ok = false;
        }
        if (track.keys.empty()) track.arrayValue = isArray;
        track.keys.push_back(std::move(*key));
    }
    std::stable_sort(track.keys.begin(), track.keys.end(),
                     [](const TrackKey& a, const TrackKey& b) { return a.frame < b.frame; });
    for (size_t i = 1; i < track.keys.size(); ++i)
        if (track.keys[i].frame == track.keys[i - 1].frame) {
            d.error(r.at("keys"), "two keys at frame " + std::to_string(track.keys[i].frame));
            ok = false;
        }
    if (!ok) return std::nullopt;
    return track;
}

std::optional<GltfAnimationRef> parseGltfRef(Diagnostics& d, const json& v, const std::string& ptr,
                                             const std::vector<ModelDesc>& models) {
    ObjectReader r(d, v, ptr, kGltfKeys);
    if (!r.ok) return std::nullopt;
    GltfAnimationRef ref;
    ref.where = d.where(ptr);
    if (models.empty()) {
        d.error(ptr, "glTF animations need a model, but the scene has none");
        return std::nullopt;
    }
    std::optional<int> model = 0;
    r.integer("model", model, 0, (long long)models.size() - 1);
    if (!model) return std::nullopt;
    ref.model = *model;
    if (!models[size_t(ref.model)].builtin.empty()) {
        d.error(r.get("model") ? r.at("model") : ptr,
                "model " + std::to_string(ref.model) + " is builtin '" +
                    models[size_t(ref.model)].builtin + "', which has no animations");
        return std::nullopt;
    }
    if (const json* a = r.get("animation")) {
        if (a->is_string()) {
            if (a->get<std::string>() != "all") ref.name = a->get<std::string>();
        } else if (auto i = readInteger(d, *a, r.at("animation"), 0, 1 << 20)) {
            ref.index = *i;
        } else {
            return std::nullopt;
        }
    }
    return ref;
}

// "--set 'p=v': problem" → "problem": the track's own pointer says where.
std::string withoutSetPrefix(const std::string& what, const std::string& assignment) {
    const std::string prefix = "--set '" + assignment + "': ";
    return what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what;
}

}  // namespace

json trackValueJson(const TrackDesc& track, const std::vector<float>& value) {
    if (!track.arrayValue) return value.front();
    json a = json::array();
    for (float x : value) a.push_back(x);
    return a;
}

AnimationDesc parseAnimation(ParseContext& ctx, const json& v, const std::string& ptr,
                             const std::vector<ModelDesc>& models) {
    Diagnostics& d = ctx.diag;
    AnimationDesc a;
    a.present = true;
    ObjectReader r(d, v, ptr, kAnimationKeys);
    if (!r.ok) return a;
    r.integer("frames", a.frames, 1, 10000000);
    r.number("fps", a.fps, Range{0.0, 1000.0, true, false});
    r.number("time", a.time, Range{0.0, 1e7});
    if (const json* t = r.get("turntable")) a.turntable = parseTurntable(d, *t, r.at("turntable"));
    if (const json* tracks = r.get("tracks")) {
        if (!tracks->is_array())
            d.error(r.at("tracks"), std::string("expected an array, got ") + tracks->type_name());
        else
            for (size_t i = 0; i < tracks->size(); ++i)
                if (auto t = parseTrack(d, (*tracks)[i], childPointer(r.at("tracks"), i), a.fps))
                    a.tracks.push_back(std::move(*t));
    }
    if (const json* g = r.get("gltf")) {
        std::vector<std::pair<const json*, std::string>> items;
        if (g->is_array())
            for (size_t i = 0; i < g->size(); ++i)
                items.emplace_back(&(*g)[i], childPointer(r.at("gltf"), i));
        else
            items.emplace_back(g, r.at("gltf"));
        for (const auto& [item, at] : items)
            if (auto ref = parseGltfRef(d, *item, at, models)) a.gltf.push_back(std::move(*ref));
    }
    if (a.time && a.gltf.empty() && a.tracks.empty() && !a.turntable)
        d.error(r.at("time"),
                "a time poses what the animation plays, and it plays nothing: add 'gltf' (e.g. "
                "{\"model\": 0}) to pose a model's glTF clips, or tracks or a turntable");
    if (!a.frames && a.gltf.empty() && (a.turntable || !a.tracks.empty()))
        d.error(ptr.empty() ? "/" : ptr,
                "missing 'frames' (needed unless a glTF animation sets the length)");
    return a;
}

void validateTracks(ParseContext& ctx, const AnimationDesc& animation,
                    const std::filesystem::path& sourceFile) {
    SceneLoadOptions options;
    options.searchPaths = animation.searchPaths;
    for (const TrackDesc& track : animation.tracks) {
        for (size_t k = 0; k < track.keys.size(); ++k) {
            json doc = *animation.document;
            const std::string assignment =
                track.path + "=" + trackValueJson(track, track.keys[k].value).dump();
            const std::string where = track.where + "/keys/" + std::to_string(k);
            try {
                applySetOverride(doc, assignment);
                parseScene(doc, sourceFile, options);
            } catch (const SceneError& e) {
                for (const SceneProblem& p : e.problems())
                    ctx.diag.problems.push_back({where,
                                                 "setting '" + track.path + "' to this value: " +
                                                     p.where + ": " + p.message,
                                                 false});
                break;
            } catch (const InputError& e) {
                ctx.diag.problems.push_back(
                    {track.where + "/path",
                     "cannot set '" + track.path + "': " + withoutSetPrefix(e.what(), assignment),
                     false});
                break;
            }
        }
    }
}

}  // namespace pbr
