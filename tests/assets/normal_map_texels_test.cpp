// renormalizedNormalTexels: every texel decodes to a unit vector within 8-bit precision, keeps its
// direction and alpha; a zero vector becomes the flat normal.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/glm.hpp>

#include "assets/normal_map_texels.h"

namespace {

glm::vec3 decode(const std::vector<uint8_t>& t, size_t i) {
    return glm::vec3(t[i], t[i + 1], t[i + 2]) / 255.0f * 2.0f - 1.0f;
}

TEST(NormalMapTexels, ShortVectorsBecomeUnitAndKeepTheirDirection) {
    // 0.9 × (0.6, 0.0, 0.8), 0.95 × (−0.28, 0.96, 0), a long one and a JPEG-ish near-flat one.
    const std::vector<glm::vec3> normals = {0.9f * glm::vec3(0.6f, 0.0f, 0.8f), 0.95f * glm::vec3(-0.28f, 0.96f, 0.0f),
                                            glm::vec3(0.7f, 0.7f, 0.7f), glm::vec3(0.02f, -0.03f, 0.96f)};
    std::vector<uint8_t> texels;
    for (glm::vec3 n : normals) {
        const glm::vec3 c = glm::round((n * 0.5f + 0.5f) * 255.0f);
        texels.insert(texels.end(), {uint8_t(c.x), uint8_t(c.y), uint8_t(c.z), 77});
    }
    const std::vector<uint8_t> out = pbr::renormalizedNormalTexels(texels);
    ASSERT_EQ(out.size(), texels.size());
    for (size_t k = 0; k < normals.size(); ++k) {
        const glm::vec3 before = decode(texels, 4 * k), after = decode(out, 4 * k);
        EXPECT_NEAR(glm::length(after), 1.0f, 0.008f) << "texel " << k;
        EXPECT_GT(glm::dot(glm::normalize(before), glm::normalize(after)), 0.9998f) << "texel " << k;
        EXPECT_EQ(out[4 * k + 3], 77) << "alpha kept";
    }
    EXPECT_LT(glm::length(decode(texels, 0)), 0.91f) << "the input really was short";
}

TEST(NormalMapTexels, ZeroBecomesFlat) {
    const std::vector<uint8_t> out = pbr::renormalizedNormalTexels({128, 128, 128, 255});
    const glm::vec3 n = decode(out, 0);
    EXPECT_NEAR(n.z, 1.0f, 0.01f);
    EXPECT_NEAR(n.x, 0.0f, 0.01f);
}

}  // namespace
