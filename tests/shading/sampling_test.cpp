// The sampling helpers of shaders/shared/brdf.h: the Fibonacci point set, GGX half-vector sampling
// against its pdf D(h)(n·h), and the orthonormal basis.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "shading/shading_test_util.h"
#include "shared/brdf.h"
#include "shared/ggx_sampling.h"

namespace pbr::shader {
namespace {

TEST(Fibonacci, PointsAreInUnitSquareAndStratifiedInY) {
    for (uint n : {1u, 16u, 64u, 1000u, 65536u}) {
        std::vector<int> perStratum(n, 0);
        for (uint i = 0; i < n; ++i) {
            const vec2 p = fibonacciPoint(i, n);
            ASSERT_GE(p.x, 0.0f);
            ASSERT_LT(p.x, 1.0f);
            ASSERT_GE(p.y, 0.0f);
            ASSERT_LT(p.y, 1.0f);
            const int stratum = int(p.y * float(n));
            ASSERT_EQ(stratum, int(i)) << "point " << i << " of " << n << " y " << p.y;
            ++perStratum[stratum];
        }
        for (uint s = 0; s < n; ++s) ASSERT_EQ(perStratum[s], 1) << "stratum " << s << " of " << n;
    }
}

TEST(Fibonacci, XIsEquidistributed) {
    const uint n = 4096;
    int bins[16] = {};
    for (uint i = 0; i < n; ++i) ++bins[int(fibonacciPoint(i, n).x * 16.0f)];
    for (int b : bins) EXPECT_NEAR(b, n / 16, 3) << "golden-ratio sequence has tiny discrepancy";
}

// render.samples allows 65536: the azimuths must stay distinct and evenly spread at that count.
// For {(i + 1)φ} the three-distance theorem bounds the gaps between sorted points to within a small
// factor of 1/n (measured in double precision: 0.38/n … 1.62/n at these n); float rounding of
// (i + 1)·φ above ~32k quantises x to multiples of 2^-9 and collapses gaps to 0.
TEST(Fibonacci, AzimuthsStayDistinctUpToTheSampleLimit) {
    for (uint n : {1024u, 65536u}) {
        std::vector<double> x;
        for (uint i = 0; i < n; ++i) x.push_back(fibonacciPoint(i, n).x);
        std::sort(x.begin(), x.end());
        double minGap = 1.0 + x.front() - x.back(), maxGap = minGap;
        for (size_t i = 1; i < x.size(); ++i) {
            minGap = std::min(minGap, x[i] - x[i - 1]);
            maxGap = std::max(maxGap, x[i] - x[i - 1]);
        }
        EXPECT_GT(minGap * n, 0.3) << n << " points";
        EXPECT_LT(maxGap * n, 2.0) << n << " points";
        // And each point is (i + 1)φ mod 1 to well within a gap.
        for (uint i = 0; i < n; i += 997) {
            const double exact = std::fmod((i + 1.0) * 0.6180339887498948482, 1.0);
            EXPECT_NEAR(fibonacciPoint(i, n).x, exact, 1e-5) << "point " << i << " of " << n;
        }
    }
}

// Probability that cos θ_h falls in [c0, c1) under pdf D(h)(n·h): 2π ∫ D(μ) μ dμ, midpoint rule.
double binMass(float alpha, double c0, double c1) {
    const int steps = 2000;
    double sum = 0.0;
    for (int i = 0; i < steps; ++i) {
        const double mu = c0 + (i + 0.5) * (c1 - c0) / steps;
        sum += D_GGX(float(mu), alpha) * mu;
    }
    return 2.0 * kPi * sum * (c1 - c0) / steps;
}

// Pearson χ² of samples drawn with `sampleAlpha` against the pdf of `pdfAlpha`, over cos θ bins
// spread where the lobe lives (uniform in θ up to θmax = atan(4α), plus one tail bin).
double chiSquare(float sampleAlpha, float pdfAlpha, int& dof) {
    const int bins = 30, samples = 200000;
    const double thetaMax = std::min(std::atan(4.0 * pdfAlpha), kPi / 2.0);
    std::vector<double> edges;  // cos θ, descending from 1
    for (int b = 0; b <= bins; ++b) edges.push_back(std::cos(thetaMax * b / bins));
    edges.push_back(0.0);
    std::vector<int> counts(edges.size() - 1, 0);
    std::mt19937 rng(99);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (int i = 0; i < samples; ++i) {
        const vec3 h = sampleGgxHalfVector(vec2(u(rng), u(rng)), sampleAlpha);
        for (size_t b = 0; b + 1 < edges.size(); ++b) {
            if (h.z <= edges[b] && h.z > edges[b + 1]) {
                ++counts[b];
                break;
            }
        }
    }
    double chi2 = 0.0;
    dof = -1;
    for (size_t b = 0; b < counts.size(); ++b) {
        const double expected = samples * binMass(pdfAlpha, edges[b + 1], edges[b]);
        if (expected < 5.0) continue;  // the usual χ² validity rule
        chi2 += (counts[b] - expected) * (counts[b] - expected) / expected;
        ++dof;
    }
    return chi2;
}

// Upper χ² quantile at p = 1e-4 (Wilson–Hilferty), so a correct sampler fails 1 time in 10⁴.
double chiSquareCritical(int dof) {
    const double z = 3.719, k = dof;
    const double t = 1.0 - 2.0 / (9.0 * k) + z * std::sqrt(2.0 / (9.0 * k));
    return k * t * t * t;
}

TEST(GgxSampling, DistributionMatchesPdf) {
    for (float alpha : {0.05f, 0.2f, 0.5f, 0.8f, 1.0f}) {
        int dof = 0;
        const double chi2 = chiSquare(alpha, alpha, dof);
        EXPECT_LT(chi2, chiSquareCritical(dof)) << "alpha " << alpha << " dof " << dof;
    }
}

// The test has power: a sampler for a 20% wider lobe, or one fed roughness instead of α, fails.
TEST(GgxSampling, ChiSquareDetectsAWrongLobe) {
    int dof = 0;
    const double wider = chiSquare(0.6f, 0.5f, dof);
    EXPECT_GT(wider, chiSquareCritical(dof));
    const double roughnessForAlpha = chiSquare(std::sqrt(0.25f), 0.25f, dof);
    EXPECT_GT(roughnessForAlpha, chiSquareCritical(dof));
}

TEST(GgxSampling, HalfVectorsAreUnitWithUniformAzimuth) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    int quadrants[4] = {};
    const int samples = 40000;
    for (int i = 0; i < samples; ++i) {
        const vec3 h = sampleGgxHalfVector(vec2(u(rng), u(rng)), 0.5f);
        ASSERT_NEAR(glm::length(h), 1.0f, 1e-5f);
        ASSERT_GE(h.z, 0.0f);
        ++quadrants[(h.x >= 0.0f ? 0 : 1) + (h.y >= 0.0f ? 0 : 2)];
    }
    for (int q : quadrants) EXPECT_NEAR(q, samples / 4, 500);  // ~5σ of a binomial
}

void expectOrthonormal(vec3 n) {
    const mat3 m = basisAround(n);
    const vec3 t = m[0], b = m[1], z = m[2];
    EXPECT_NEAR(glm::length(t), 1.0f, 1e-5f) << "n " << n.x << "," << n.y << "," << n.z;
    EXPECT_NEAR(glm::length(b), 1.0f, 1e-5f);
    EXPECT_NEAR(dot(t, b), 0.0f, 1e-5f);
    EXPECT_NEAR(dot(t, n), 0.0f, 1e-5f);
    EXPECT_NEAR(dot(b, n), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::length(z - n), 0.0f, 1e-6f) << "third column is n";
    EXPECT_NEAR(dot(cross(t, b), n), 1.0f, 1e-5f) << "right-handed";
}

TEST(Basis, OrthonormalIncludingPoles) {
    for (vec3 n : {vec3(0, 0, 1), vec3(0, 0, -1), vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, -1, 0),
                   normalize(vec3(1e-4f, 0.0f, -1.0f)), normalize(vec3(0.0f, 1e-7f, -1.0f))}) {
        expectOrthonormal(n);
    }
    std::mt19937 rng(3);
    for (int i = 0; i < 10000; ++i) expectOrthonormal(test::randomUnit(rng));
}

}  // namespace
}  // namespace pbr::shader
