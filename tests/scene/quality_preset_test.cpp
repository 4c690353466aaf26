// render.quality: what each preset sets (docs/shading.md, "Quality presets"), that keys given beside
// it win, and that a dumped scene keeps both (the dump writes only what differs from the preset).
#include <gtest/gtest.h>

#include "scene/scene_json.h"

namespace pbr {
namespace {

using nlohmann::json;

RenderSettings renderOf(const char* renderJson) {
    return parseScene(json::parse(std::string(R"({"version": 1, "render": )") + renderJson + "}"), {}, {}).render;
}

TEST(QualityPreset, DefaultIsWhatAnUnconfiguredSceneGets) {
    const RenderSettings plain = renderOf("{}"), named = renderOf(R"({"quality": "default"})");
    EXPECT_EQ(plain.quality, Quality::Default);
    EXPECT_EQ(named.msaa, plain.msaa);
    EXPECT_EQ(named.iblSamples, plain.iblSamples);
    EXPECT_EQ(named.prefilterSamples, plain.prefilterSamples);
    EXPECT_EQ(named.supersample, 1);
    EXPECT_TRUE(named.multipleScattering && named.horizonOcclusion && named.iblDiffuse && named.shadows);
    EXPECT_EQ(named.shadowMapSize, plain.shadowMapSize);
    EXPECT_FALSE(named.specularAntiAliasing || named.specularOcclusion) << "opt-in: measured worse (docs/shading.md)";
}

TEST(QualityPreset, DraftAndFinalTradeTimeForFidelity) {
    const RenderSettings draft = renderOf(R"({"quality": "draft"})"), final = renderOf(R"({"quality": "final"})");
    EXPECT_EQ(draft.msaa, 1);
    EXPECT_EQ(draft.supersample, 1);
    EXPECT_LT(draft.iblSamples, 16);
    EXPECT_EQ(final.supersample, 4);
    EXPECT_GT(final.iblSamples, 16);
    EXPECT_GT(final.prefilterSamples, 64);
    EXPECT_TRUE(final.multipleScattering);
    EXPECT_TRUE(final.ambientOcclusion) << "baked AO: measured better, cost small beside final's render";
    EXPECT_FALSE(draft.ambientOcclusion);
    EXPECT_LT(draft.shadowMapSize, renderOf("{}").shadowMapSize);
    EXPECT_GT(final.shadowMapSize, renderOf("{}").shadowMapSize);
}

TEST(QualityPreset, ThesisTurnsEveryAddedTermOff) {
    const RenderSettings t = renderOf(R"({"quality": "thesis"})");
    EXPECT_FALSE(t.multipleScattering || t.specularAntiAliasing || t.specularOcclusion || t.horizonOcclusion ||
                 t.iblDiffuse || t.shadows || t.ambientOcclusion);
    EXPECT_TRUE(renderOf(R"({"ambientOcclusion": true, "quality": "thesis"})").ambientOcclusion)
        << "a key given beside the preset still wins";
    EXPECT_EQ(t.supersample, 1);
}

TEST(QualityPreset, KeysBesideItWinWhateverTheirOrder) {
    const RenderSettings a = renderOf(R"({"msaa": 2, "quality": "final", "multipleScattering": false})");
    EXPECT_EQ(a.msaa, 2);
    EXPECT_FALSE(a.multipleScattering);
    EXPECT_EQ(a.supersample, 4) << "the rest of the preset still applies";
}

TEST(QualityPreset, DumpKeepsThePresetAndItsChanges) {
    const RenderSettings original =
        renderOf(R"({"quality": "final", "samples": 8, "horizonOcclusion": false, "specularOcclusion": true,
                     "shadowSoftness": 3})");
    Scene scene;
    scene.render = original;
    const json dumped = sceneToJson(scene);
    EXPECT_FALSE(dumped["render"].contains("supersample")) << "set by the preset, not written";
    EXPECT_EQ(dumped["render"]["samples"], 8);
    const RenderSettings back = parseScene(dumped, {}, {}).render;
    EXPECT_EQ(back.quality, Quality::Final);
    EXPECT_EQ(back.supersample, 4);
    EXPECT_EQ(back.iblSamples, 8);
    EXPECT_FALSE(back.horizonOcclusion);
    EXPECT_TRUE(back.specularOcclusion);
    EXPECT_EQ(back.shadowSoftness, 3.0f);
    EXPECT_EQ(back.shadowMapSize, 2048) << "final's, from the preset";
}

TEST(QualityPreset, AmbientOcclusionSettingsParseDumpAndRejectOutOfRange) {
    const RenderSettings r =
        renderOf(R"({"ambientOcclusion": true, "ambientOcclusionSamples": 32, "ambientOcclusionDistance": 0.25})");
    EXPECT_TRUE(r.ambientOcclusion);
    EXPECT_EQ(r.ambientOcclusionSamples, 32);
    EXPECT_EQ(r.ambientOcclusionDistance, 0.25f);
    EXPECT_FALSE(renderOf("{}").ambientOcclusion) << "opt-in (docs/shading.md, Baked ambient occlusion)";
    Scene scene;
    scene.render = r;
    const RenderSettings back = parseScene(sceneToJson(scene), {}, {}).render;
    EXPECT_TRUE(back.ambientOcclusion);
    EXPECT_EQ(back.ambientOcclusionSamples, 32);
    EXPECT_EQ(back.ambientOcclusionDistance, 0.25f);
    for (const char* bad : {R"({"ambientOcclusionSamples": 0})", R"({"ambientOcclusionDistance": 0})",
                            R"({"ambientOcclusion": "yes"})"}) {
        try {
            renderOf(bad);
            ADD_FAILURE() << "accepted " << bad;
        } catch (const std::exception& e) {
            EXPECT_NE(std::string(e.what()).find("/render/ambientOcclusion"), std::string::npos) << e.what();
        }
    }
}

TEST(QualityPreset, MisspelledPresetSuggestsTheRightOne) {
    try {
        renderOf(R"({"quality": "fnal"})");
        FAIL() << "expected a scene error";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("/render/quality"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("did you mean 'final'"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace pbr
