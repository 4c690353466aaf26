// The spelling of every enum in scene files, shared by the parser and the dump so they agree.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "scene/scene.h"

namespace pbr {

template <typename E>
using EnumTable = std::vector<std::pair<E, std::string>>;

const EnumTable<LightType>& lightTypeNames();
const EnumTable<EnvironmentKind>& environmentKindNames();
const EnumTable<IblMode>& iblModeNames();
const EnumTable<DebugView>& debugViewNames();
const EnumTable<ToneMapper>& toneMapperTable();
const EnumTable<AlphaMode>& alphaModeNames();
const EnumTable<TrackInterpolation>& trackInterpolationNames();
const EnumTable<TurntableSubject>& turntableSubjectNames();

template <typename E>
std::optional<E> enumFromName(const EnumTable<E>& table, std::string_view name) {
    for (const auto& [value, text] : table)
        if (text == name) return value;
    return std::nullopt;
}

template <typename E>
std::string enumName(const EnumTable<E>& table, E value) {
    for (const auto& [v, text] : table)
        if (v == value) return text;
    return "?";
}

template <typename E>
std::vector<std::string> enumNames(const EnumTable<E>& table) {
    std::vector<std::string> names;
    for (const auto& entry : table) names.push_back(entry.second);
    return names;
}

}  // namespace pbr
