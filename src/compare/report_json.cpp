#include <cmath>
#include <cstdio>

#include "compare/report.h"

namespace pbr::compare {
namespace {

using ordered = nlohmann::ordered_json;

ordered finite(double v) {
    return std::isfinite(v) ? ordered(v) : ordered();
}

template <class T>
ordered optionalJson(const std::optional<T>& v) {
    return v ? ordered(*v) : ordered();
}

ordered checksJson(const Verdict& v) {
    ordered checks = ordered::array();
    for (const CheckOutcome& c : v.checks)
        checks.push_back({{"name", c.name}, {"pass", c.pass}, {"detail", c.detail}});
    return checks;
}

}  // namespace

ordered errorJson(const std::string& name, const std::filesystem::path& reference,
                  const std::filesystem::path& candidate, const std::string& message) {
    return {{"name", name},
            {"reference", reference.string()},
            {"candidate", candidate.string()},
            {"status", "error"},
            {"pass", false},
            {"error", message}};
}

ordered toJson(const CompareInputs& in, const CompareResult& r, const Tolerance& t) {
    const PixelMetrics& p = r.pixels;
    ordered j = {
        {"reference", in.referencePath.string()},
        {"candidate", in.candidatePath.string()},
        {"status", std::string(toString(r.status()))},
        {"width", in.reference.width},
        {"height", in.reference.height},
        {"pass", r.verdict.pass},
        {"reasons", r.verdict.reasons()},
        {"checks", checksJson(r.verdict)},
        {"metrics",
         {{"compared_pixels", p.comparedPixels},
          {"channels", p.channels},
          {"max_abs", p.maxAbs},
          {"max_at", {{"x", p.maxX}, {"y", p.maxY}, {"channel", p.maxChannel}}},
          {"mean_abs", p.meanAbs},
          {"rmse", p.rmse},
          {"psnr", finite(p.psnr)},
          {"threshold", p.options.threshold},
          {"relative_threshold", p.options.relativeThreshold},
          {"shift_radius", p.options.shiftRadius},
          {"over_threshold", p.overThreshold},
          {"over_threshold_fraction", p.overThresholdFraction()},
          {"over_relative", p.overRelative},
          {"over_relative_fraction", p.overRelativeFraction()},
          {"failing", p.failing},
          {"failing_fraction", p.failingFraction()}}},
        {"flip",
         {{"hdr", r.flip.hdr},
          {"mean", r.flipStats.mean},
          {"median", r.flipStats.median},
          {"p95", r.flipStats.p95},
          {"p99", r.flipStats.p99},
          {"max", r.flipStats.max},
          {"start_exposure", r.flip.hdr ? ordered(r.flip.startExposure) : ordered()},
          {"stop_exposure", r.flip.hdr ? ordered(r.flip.stopExposure) : ordered()},
          {"exposures", r.flip.exposures}}},
        {"tolerance",
         {{"threshold", optionalJson(t.threshold)},
          {"relative_threshold", optionalJson(t.relativeThreshold)},
          {"fail_fraction", optionalJson(t.failFraction)},
          {"shift_radius", optionalJson(t.shiftRadius)},
          {"flip",
           {{"mean", optionalJson(t.flipMean)},
            {"p95", optionalJson(t.flipP95)},
            {"p99", optionalJson(t.flipP99)}}},
          {"combine", std::string(toString(t.combine.value_or(Combine::AllOf)))}}},
    };
    if (r.warn) j["warn"] = {{"pass", r.warn->pass}, {"checks", checksJson(*r.warn)}};
    return j;
}

std::string metricsSummary(const CompareResult& r) {
    const PixelMetrics& p = r.pixels;
    char buf[768];
    std::snprintf(
        buf, sizeof buf,
        "compared pixels: %zu\nmax abs difference: %.6g at (%d, %d) channel %d\n"
        "mean abs difference: %.6g\nRMSE: %.6g\nPSNR: %.2f dB\n"
        "pixels over threshold %g: %zu (%.4f%%)\nfailing pixels: %zu (%.4f%%)\n"
        "%s mean: %.6f\n%s median: %.6f\n%s p95: %.6f\n%s p99: %.6f\n",
        p.comparedPixels, p.maxAbs, p.maxX, p.maxY, p.maxChannel, p.meanAbs, p.rmse, p.psnr,
        double(p.options.threshold), p.overThreshold, 100.0 * p.overThresholdFraction(), p.failing,
        100.0 * p.failingFraction(), r.flip.hdr ? "HDR-FLIP" : "FLIP", r.flipStats.mean,
        r.flip.hdr ? "HDR-FLIP" : "FLIP", r.flipStats.median, r.flip.hdr ? "HDR-FLIP" : "FLIP",
        r.flipStats.p95, r.flip.hdr ? "HDR-FLIP" : "FLIP", r.flipStats.p99);
    return buf;
}

}  // namespace pbr::compare
