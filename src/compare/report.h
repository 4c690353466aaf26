// What a comparison tells people and CI: JSON (stdout of `compare --json`), a self-contained HTML
// page (reference | candidate | heat map | difference, a flip-on-hover view, metrics, verdict),
// JUnit XML; for one comparison or many (folders, sequences), and for comparisons that failed to
// run.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "compare/compare.h"

namespace pbr::compare {

// Metrics, FLIP statistics, the tolerance applied, the verdict and its reasons, and the status
// (pass, warn, fail) with the warn checks when there are any. Keys in a fixed order, reference
// before candidate. Non-finite numbers (PSNR of identical images) are written as null.
nlohmann::ordered_json toJson(const CompareInputs& inputs, const CompareResult& result,
                              const Tolerance& tolerance);

// The object for a comparison that could not run: name, reference, candidate, "status": "error",
// "pass": false and "error": the message.
nlohmann::ordered_json errorJson(const std::string& name, const std::filesystem::path& reference,
                                 const std::filesystem::path& candidate,
                                 const std::string& message);

// HTML for one comparison: heading with the status, reasons, reference | candidate | FLIP heat
// map | absolute difference (scaled to its maximum), the flip-on-hover view and the metrics.
// `id` makes the element ids unique on a page with several sections ("" for the first).
std::string htmlSection(const CompareInputs& inputs, const CompareResult& result,
                        const std::string& name, const std::string& id);
std::string htmlErrorSection(const std::string& name, const std::filesystem::path& reference,
                             const std::filesystem::path& candidate, const std::string& message);

// One row of the summary table a page of several sections starts with.
struct HtmlSummaryRow {
    std::string name, status, detail, anchor;
};

// Atomic. Images are embedded as base64 PNG data URIs, so the page stands alone. A summary table
// comes first when there is more than one section.
void writeHtmlPage(const std::filesystem::path& html, const std::string& title,
                   const std::vector<HtmlSummaryRow>& summary,
                   const std::vector<std::string>& sections);
void writeHtmlReport(const std::filesystem::path& html, const CompareInputs& inputs,
                     const CompareResult& result);  // one comparison

// One <testcase> per comparison.
struct JunitCase {
    std::string name;       // e.g. the candidate's file name
    std::string className;  // e.g. "pbrender.compare"
    double seconds = 0.0;
    bool passed = false;
    bool error = false;  // could not compare: an <error> element, not a <failure>
    std::vector<std::string>
        reasons;  // the failure (or error) message lines, or the passing checks
    std::string details;               // free text for <system-out>, e.g. the metrics
};

JunitCase junitCase(const CompareInputs& inputs, const CompareResult& result, double seconds);
JunitCase junitErrorCase(const std::string& name, const std::filesystem::path& reference,
                         const std::filesystem::path& candidate, const std::string& message);

// Atomic. Writes <testsuites><testsuite name=suite ...> with one <testcase> per case (failures
// and errors counted apart).
void writeJunitXml(const std::filesystem::path& xml, const std::string& suite,
                   std::span<const JunitCase> cases);

// Escapes &, <, >, " and ' (for HTML and XML text and attributes); drops control characters
// that XML 1.0 forbids.
std::string escapeMarkup(std::string_view text);

// A short human summary of the metrics, one "name: value" per line.
std::string metricsSummary(const CompareResult& result);

}  // namespace pbr::compare
