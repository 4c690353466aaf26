// `pbrender compare REFERENCE CANDIDATE [options]`: CLI11 flags onto pbr::compare::CompareArgs.
// REFERENCE and CANDIDATE are two images, two folders or two frame sequences.
#include <iostream>
#include <memory>

#include "cli/command.h"
#include "cli/run_files.h"
#include "compare/compare_run.h"
#include "core/input_file.h"

namespace pbr::cli {
namespace {

// Copies a flag's value into an optional only when the flag was given, so unset flags leave the
// tolerance file's values alone.
template <class T>
void takeIfGiven(const CLI::Option* opt, const T& value, std::optional<T>& dst) {
    if (opt->count() > 0) dst = value;
}

// Before anything is read: the tolerance file is a regular file of bounded size (a FIFO or
// /dev/zero would block or never end), and no output (diff images, reports) is one of the inputs
// or another output.
void checkCompareFiles(const compare::CompareArgs& a) {
    if (a.toleranceFile) readInputFile(*a.toleranceFile, kMaxToleranceFileBytes, "a tolerance file");
    std::vector<RunFile> inputs = {{a.reference, "the reference"}, {a.candidate, "the candidate"}};
    if (a.mask) inputs.push_back({*a.mask, "--mask"});
    if (a.toleranceFile) inputs.push_back({*a.toleranceFile, "--tolerance"});
    std::vector<RunFile> outputs;
    const std::pair<const std::optional<std::filesystem::path>*, const char*> flags[] = {
        {&a.diffPng, "--diff"}, {&a.diffAbsPng, "--diff-abs"}, {&a.reportHtml, "--report"},
        {&a.junitXml, "--junit"}};
    for (const auto& [path, flag] : flags)
        if (*path) outputs.push_back({**path, flag});
    refuseDuplicateOutputs(outputs);
    refuseOverwritingInputs(outputs, inputs);
}

}  // namespace

Command registerCompareCommand(CLI::App& parent) {
    CLI::App* app = parent.add_subcommand("compare",
                                          "Compare candidate images against references: two files, "
                                          "two folders or two frame sequences "
                                          "(exit 0 pass, 1 fail, 2 error, 3 warn)");
    app->footer(
        "Folders are matched by relative path, sequences (frames/####.png or %04d) by frame "
        "number; one report covers "
        "every pair, a missing counterpart is an error case.\n"
        "Exit codes: 0 every comparison passed; 1 one failed; 2 bad input or an image that could "
        "not be compared "
        "(the JUnit/JSON/HTML reports are still written, with an error case); 3 all passed but one "
        "is over a "
        "--warn-* threshold (warn).\n"
        "Order everywhere: reference first, then candidate. See docs/compare.md.");
    struct Values {
        compare::CompareArgs args;
        float threshold = 0, relative = 0, ppd = 67, warnThreshold = 0, diffScale = 1;
        double fraction = 0, flipMean = 0, flipP95 = 0, flipP99 = 0;
        double warnFraction = 0, warnFlipMean = 0, warnFlipP95 = 0, warnFlipP99 = 0;
        int shift = 0;
        bool anyOf = false, allOf = false;
        std::string tolerance, mask, diff, diffAbs, report, junit;
    };
    auto v = std::make_shared<Values>();
    app->add_option("REFERENCE", v->args.reference,
                    "Reference image (EXR, HDR, PNG, JPG), folder of images, or frame sequence "
                    "(ref/####.exr)")
        ->required();
    app->add_option(
           "CANDIDATE", v->args.candidate,
           "Candidate of the same kind: image (same size and channels), folder or sequence")
        ->required();
    auto* threshold =
        app->add_option("--threshold", v->threshold,
                        "Largest absolute per-channel difference (linear light) a pixel may have");
    auto* relative =
        app->add_option("--relative-threshold", v->relative,
                        "Also allowed: difference relative to the mean of the two values");
    auto* fraction = app->add_option("--fail-fraction", v->fraction,
                                     "Fraction of pixels (0-1) allowed to exceed the threshold");
    auto* flipMean =
        app->add_option("--flip-mean", v->flipMean, "Upper bound on the mean FLIP error");
    auto* flipP95 =
        app->add_option("--flip-p95", v->flipP95, "Upper bound on the 95th percentile FLIP error");
    auto* flipP99 =
        app->add_option("--flip-p99", v->flipP99, "Upper bound on the 99th percentile FLIP error");
    auto* ppd = app->add_option("--ppd", v->ppd,
                                "FLIP viewing condition in pixels per degree (default 67)");
    auto* shift =
        app->add_option("--shift-radius", v->shift,
                        "Let a pixel match any pixel within this radius (absorbs raster shifts)");
    auto* tolerance =
        app->add_option("--tolerance", v->tolerance, "Tolerance JSON file (flags override it)");
    auto* anyOf =
        app->add_flag("--any-of", v->anyOf, "Pass when any check passes (default: all must)");
    auto* allOf =
        app->add_flag("--all-of", v->allOf, "Pass only when every check passes (the default)");
    anyOf->excludes(allOf);
    auto* mask = app->add_option("--mask", v->mask, "Mask image: black pixels are ignored");
    auto* maskAlpha = app->add_flag("--mask-alpha", v->args.maskAlpha,
                                    "Ignore pixels whose reference alpha is 0");
    mask->excludes(maskAlpha);
    auto* warnThreshold =
        app->add_option("--warn-threshold", v->warnThreshold,
                        "Warn (exit 3) when more than --warn-fraction of pixels differ by more");
    auto* warnFraction =
        app->add_option("--warn-fraction", v->warnFraction,
                        "Fraction of pixels (0-1) allowed over --warn-threshold before a warning");
    auto* warnFlipMean =
        app->add_option("--warn-flip-mean", v->warnFlipMean, "Warn above this mean FLIP error");
    auto* warnFlipP95 =
        app->add_option("--warn-flip-p95", v->warnFlipP95, "Warn above this 95th percentile FLIP");
    auto* warnFlipP99 =
        app->add_option("--warn-flip-p99", v->warnFlipP99, "Warn above this 99th percentile FLIP");
    auto* diff = app->add_option("--diff", v->diff,
                                 "Write the FLIP heat map as PNG (a folder of them for folders)");
    auto* diffAbs = app->add_option(
        "--diff-abs", v->diffAbs,
        "Write |reference - candidate| x --diff-scale as PNG (a folder for folders)");
    auto* diffScale =
        app->add_option("--diff-scale", v->diffScale,
                        "Scale of --diff-abs (default: the largest difference becomes white)");
    auto* report =
        app->add_option("--report", v->report, "Write a self-contained HTML report of every pair");
    auto* junit =
        app->add_option("--junit", v->junit, "Write a JUnit XML result, one test case per pair");
    app->add_option("--name", v->args.name,
                    "JUnit test case name (default: the candidate's file name; for folders a "
                    "prefix of the relative names)");
    app->add_option(
        "--suite", v->args.suite,
        "JUnit suite and class name (default: 'pbrender compare', class 'pbrender.compare')");
    app->add_flag("--json", v->args.json,
                  "Print metrics and verdict as JSON on stdout (also for errors)");

    auto run = [=]() -> int {
        compare::CompareArgs args = v->args;
        compare::Tolerance& t = args.flags;
        takeIfGiven(threshold, v->threshold, t.threshold);
        takeIfGiven(relative, v->relative, t.relativeThreshold);
        takeIfGiven(fraction, v->fraction, t.failFraction);
        takeIfGiven(flipMean, v->flipMean, t.flipMean);
        takeIfGiven(flipP95, v->flipP95, t.flipP95);
        takeIfGiven(flipP99, v->flipP99, t.flipP99);
        takeIfGiven(ppd, v->ppd, t.pixelsPerDegree);
        takeIfGiven(shift, v->shift, t.shiftRadius);
        compare::Tolerance& w = args.warnFlags;
        takeIfGiven(warnThreshold, v->warnThreshold, w.threshold);
        takeIfGiven(warnFraction, v->warnFraction, w.failFraction);
        takeIfGiven(warnFlipMean, v->warnFlipMean, w.flipMean);
        takeIfGiven(warnFlipP95, v->warnFlipP95, w.flipP95);
        takeIfGiven(warnFlipP99, v->warnFlipP99, w.flipP99);
        takeIfGiven(diffScale, v->diffScale, args.diffScale);
        if (v->anyOf) t.combine = compare::Combine::AnyOf;
        if (v->allOf) t.combine = compare::Combine::AllOf;
        auto path = [](const CLI::Option* opt, const std::string& value,
                       std::optional<std::filesystem::path>& dst) {
            if (opt->count() > 0) dst = value;
        };
        path(tolerance, v->tolerance, args.toleranceFile);
        path(mask, v->mask, args.mask);
        path(diff, v->diff, args.diffPng);
        path(diffAbs, v->diffAbs, args.diffAbsPng);
        path(report, v->report, args.reportHtml);
        path(junit, v->junit, args.junitXml);
        checkCompareFiles(args);
        return compare::runCompare(args, std::cout, std::cerr);
    };
    return {app, run};
}

}  // namespace pbr::cli
