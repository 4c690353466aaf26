#include "scene/scene_enums.h"

namespace pbr {

const EnumTable<LightType>& lightTypeNames() {
    static const EnumTable<LightType> t = {
        {LightType::Point, "point"}, {LightType::Directional, "directional"}, {LightType::Spot, "spot"}};
    return t;
}

const EnumTable<EnvironmentKind>& environmentKindNames() {
    static const EnumTable<EnvironmentKind> t = {{EnvironmentKind::Studio, "studio"},
                                                 {EnvironmentKind::Sky, "sky"},
                                                 {EnvironmentKind::Uniform, "uniform"},
                                                 {EnvironmentKind::Panorama, "panorama"},
                                                 {EnvironmentKind::CubeFaces, "cubemap"}};
    return t;
}

const EnumTable<IblMode>& iblModeNames() {
    static const EnumTable<IblMode> t = {
        {IblMode::Importance, "importance"}, {IblMode::SplitSum, "split-sum"}, {IblMode::Off, "off"}};
    return t;
}

const EnumTable<TrackInterpolation>& trackInterpolationNames() {
    static const EnumTable<TrackInterpolation> t = {{TrackInterpolation::Step, "step"},
                                                    {TrackInterpolation::Linear, "linear"},
                                                    {TrackInterpolation::Smooth, "smooth"},
                                                    {TrackInterpolation::Ease, "ease"}};
    return t;
}

const EnumTable<TurntableSubject>& turntableSubjectNames() {
    static const EnumTable<TurntableSubject> t = {{TurntableSubject::Camera, "camera"},
                                                  {TurntableSubject::Models, "models"},
                                                  {TurntableSubject::Environment, "environment"}};
    return t;
}

const EnumTable<DebugView>& debugViewNames() {
    static const EnumTable<DebugView> t = {
        {DebugView::Final, "final"},         {DebugView::BaseColor, "basecolor"},
        {DebugView::Normal, "normal"},       {DebugView::Tangent, "tangent"},
        {DebugView::Uv0, "uv0"},             {DebugView::Metallic, "metallic"},
        {DebugView::Roughness, "roughness"}, {DebugView::Occlusion, "occlusion"},
        {DebugView::Emissive, "emissive"},   {DebugView::Fresnel, "fresnel"},
        {DebugView::Distribution, "distribution"}, {DebugView::Geometry, "geometry"},
        {DebugView::Diffuse, "diffuse"},     {DebugView::Specular, "specular"},
        {DebugView::Direct, "direct"},       {DebugView::Ibl, "ibl"},
        {DebugView::Ambient, "ambient"},     {DebugView::Depth, "depth"},
        {DebugView::SpecularOcclusion, "specular-occlusion"},
        {DebugView::EnergyCompensation, "energy-compensation"},
        {DebugView::AaRoughness, "aa-roughness"},
        {DebugView::Shadow, "shadow"},
        {DebugView::Clearcoat, "clearcoat"},
        {DebugView::Sheen, "sheen"},
        {DebugView::Anisotropy, "anisotropy"},
        {DebugView::Transmission, "transmission"},
        {DebugView::AmbientOcclusion, "ambient-occlusion"},
        {DebugView::Iridescence, "iridescence"},
        {DebugView::Parallax, "parallax"}};
    return t;
}

const EnumTable<Quality>& qualityNames() {
    static const EnumTable<Quality> t = {{Quality::Draft, "draft"},
                                         {Quality::Default, "default"},
                                         {Quality::Final, "final"},
                                         {Quality::Thesis, "thesis"}};
    return t;
}

const EnumTable<PixelFilter>& pixelFilterNames() {
    static const EnumTable<PixelFilter> t = {{PixelFilter::BlackmanHarris, "blackman-harris"},
                                             {PixelFilter::Mitchell, "mitchell"},
                                             {PixelFilter::Box, "box"}};
    return t;
}

// Built from tonemap.h's own names so a new operator needs no edit here.
const EnumTable<ToneMapper>& toneMapperTable() {
    static const EnumTable<ToneMapper> t = [] {
        EnumTable<ToneMapper> table;
        for (const std::string& name : toneMapperNames())
            if (auto op = parseToneMapper(name)) table.emplace_back(*op, name);
        return table;
    }();
    return t;
}

const EnumTable<AlphaMode>& alphaModeNames() {
    static const EnumTable<AlphaMode> t = {
        {AlphaMode::Opaque, "opaque"}, {AlphaMode::Mask, "mask"}, {AlphaMode::Blend, "blend"}};
    return t;
}

}  // namespace pbr
