#include "compare/compare_run.h"

#include <chrono>
#include <cstdio>

#include "compare/compare.h"
#include "compare/compare_pairs.h"
#include "compare/diff_map.h"
#include "compare/report.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_text.h"

namespace fs = std::filesystem;

namespace pbr::compare {
namespace {

struct Outcome {
    std::string name;
    Status status = Status::Error;
    std::string line;  // the stderr line after the status word
    std::vector<std::string> details;
    nlohmann::ordered_json json;
    JunitCase junit;
    std::string html;
    HtmlSummaryRow summary;
};

std::string suiteName(const CompareArgs& a) {
    return a.suite.empty() ? "pbrender compare" : a.suite;
}
std::string className(const CompareArgs& a) {
    return a.suite.empty() ? "pbrender.compare" : a.suite;
}

std::string caseName(const CompareArgs& a, const ImagePair& p) {
    if (p.name.empty()) return a.name.empty() ? p.candidate.filename().string() : a.name;
    return a.name.empty() ? p.name : a.name + "/" + p.name;
}

std::string upper(Status s) {
    std::string text(toString(s));
    for (char& c : text) c = char(std::toupper(static_cast<unsigned char>(c)));
    return text;
}

// --diff DIR/name.png for folders and sequences, the file itself for two images.
fs::path outputFor(const fs::path& option, const PairSet& set, const ImagePair& p) {
    if (!set.many) return option;
    const fs::path rel(p.name);  // "a.exr" → a.exr.png, so a.exr and a.png do not collide
    return option / (rel.extension() == ".png" ? rel : fs::path(p.name + ".png"));
}

Outcome compareOne(const CompareArgs& a, const PairSet& set, const ImagePair& p,
                   const ToleranceSpec& tol, int index) {
    Outcome o;
    o.name = caseName(a, p);
    const std::string id = index == 0 ? "" : "-" + std::to_string(index);
    const auto start = std::chrono::steady_clock::now();
    try {
        if (p.candidateMissing)
            throw InputError(p.candidate.string(),
                             "missing candidate: the reference '" + p.reference.string() +
                                 "' has no counterpart (did its render fail?)");
        if (p.referenceMissing)
            throw InputError(p.candidate.string(),
                             "no reference: '" + p.reference.string() + "' does not exist");
        const CompareInputs inputs =
            loadCompareInputs(p.reference, p.candidate, MaskOptions{a.mask, a.maskAlpha});
        const CompareResult result = compareImages(inputs, tol.fail, tol.warn);
        o.status = result.status();
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (a.diffPng)
            writeDisplayPng(outputFor(*a.diffPng, set, p), heatMap(result.flip, inputs.mask));
        if (a.diffAbsPng)
            writeDisplayPng(outputFor(*a.diffAbsPng, set, p),
                            absDifferenceImage(
                                inputs, a.diffScale.value_or(autoDifferenceScale(result.pixels))));
        if (a.json) {
            o.json = toJson(inputs, result, tol.fail);
            o.json["name"] = o.name;
        }
        if (a.junitXml) {
            o.junit = junitCase(inputs, result, seconds);
            o.junit.name = o.name;
            o.junit.className = className(a);
        }
        if (a.reportHtml) o.html = htmlSection(inputs, result, set.many ? o.name : "", id);
        char buf[160];
        std::snprintf(buf, sizeof buf, " (%s mean %.6g, max abs %.6g)",
                      result.flip.hdr ? "HDR-FLIP" : "FLIP", result.flipStats.mean,
                      result.pixels.maxAbs);
        o.summary.detail = std::string(buf).substr(2, std::string(buf).size() - 3);
        o.line = buf;
        for (const std::string& reason : result.verdict.reasons()) o.details.push_back(reason);
        if (result.warn)
            for (const CheckOutcome& c : result.warn->checks)
                if (!c.pass) o.details.push_back("WARN: " + c.detail);
    } catch (const InputError& e) {
        o.status = Status::Error;
        o.json = errorJson(o.name, p.reference, p.candidate, e.what());
        o.junit = junitErrorCase(o.name, p.reference, p.candidate, e.what());
        o.junit.className = className(a);
        o.html = htmlErrorSection(set.many ? o.name : "", p.reference, p.candidate, e.what());
        o.summary.detail = e.what();
        o.details.push_back(e.what());
    }
    o.summary.name = o.name;
    o.summary.status = std::string(toString(o.status));
    o.summary.anchor = "case-" + (set.many ? o.name : "");
    return o;
}

int exitCodeOf(Status worst) {
    switch (worst) {
        case Status::Pass:
            return kExitOk;
        case Status::Warn:
            return kExitWarn;
        case Status::Fail:
            return kExitFailed;
        case Status::Error:
            return kExitBadInput;
    }
    return kExitBadInput;
}

void writeReports(const CompareArgs& a, const PairSet& set, const std::vector<Outcome>& outcomes,
                  Status worst, std::ostream& out) {
    if (a.json) {
        if (!set.many && outcomes.size() == 1) {
            out << dumpJson(outcomes[0].json, 2) << '\n';
        } else {
            nlohmann::ordered_json doc = {{"reference", a.reference.string()},
                                          {"candidate", a.candidate.string()},
                                          {"status", std::string(toString(worst))},
                                          {"pass", worst == Status::Pass || worst == Status::Warn}};
            std::map<std::string, int> counts = {
                {"pass", 0}, {"warn", 0}, {"fail", 0}, {"error", 0}};
            for (const Outcome& o : outcomes) ++counts[std::string(toString(o.status))];
            doc["counts"] = counts;
            doc["cases"] = nlohmann::ordered_json::array();
            for (const Outcome& o : outcomes) doc["cases"].push_back(o.json);
            out << dumpJson(doc, 2) << '\n';
        }
    }
    if (a.junitXml) {
        std::vector<JunitCase> cases;
        for (const Outcome& o : outcomes) cases.push_back(o.junit);
        writeJunitXml(*a.junitXml, suiteName(a), cases);
    }
    if (a.reportHtml) {
        std::vector<HtmlSummaryRow> rows;
        std::vector<std::string> sections;
        for (const Outcome& o : outcomes) rows.push_back(o.summary), sections.push_back(o.html);
        const std::string title = std::string(toString(worst)) + ": " + a.reference.string() +
                                  " vs " + a.candidate.string();
        writeHtmlPage(*a.reportHtml, title, rows, sections);
    }
}

// Reports for arguments that cannot be compared at all: one error case, so CI still has a file.
void writeErrorReports(const CompareArgs& a, const std::string& message, std::ostream& out) {
    const ImagePair p{"", a.reference, a.candidate};
    const std::string name = caseName(a, p);
    auto attempt = [](const std::function<void()>& f) {
        try {
            f();
        } catch (const std::exception&) {  // the original error is what gets reported
        }
    };
    if (a.json) out << dumpJson(errorJson(name, a.reference, a.candidate, message), 2) << '\n';
    if (a.junitXml)
        attempt([&] {
            JunitCase c = junitErrorCase(name, a.reference, a.candidate, message);
            c.className = className(a);
            writeJunitXml(*a.junitXml, suiteName(a), std::span<const JunitCase>(&c, 1));
        });
    if (a.reportHtml)
        attempt([&] {
            writeHtmlPage(*a.reportHtml, "error: " + name, {},
                          {htmlErrorSection("", a.reference, a.candidate, message)});
        });
}

}  // namespace

int runCompare(const CompareArgs& args, std::ostream& out, std::ostream& err) {
    std::vector<Outcome> outcomes;
    PairSet set;
    ToleranceSpec tol;
    try {
        if (args.toleranceFile) tol = readToleranceSpec(*args.toleranceFile);
        validateTolerance(args.flags, "command line");
        validateTolerance(args.warnFlags, "command line (warn)");
        tol.fail = overlay(tol.fail, args.flags);
        tol.warn = overlay(tol.warn, args.warnFlags);
        if (args.diffScale && !(*args.diffScale > 0.0f))
            throw InputError("--diff-scale", "must be > 0, got " + std::to_string(*args.diffScale));
        set = matchInputs(args.reference, args.candidate);
        for (const auto& output : {args.reportHtml, args.junitXml})
            if (output) checkWritable(*output);
        for (const auto& output : {args.diffPng, args.diffAbsPng}) {
            if (!output) continue;
            std::error_code ec;
            if (set.many && fs::exists(*output, ec) && !fs::is_directory(*output, ec))
                throw InputError(output->string(),
                                 "comparing folders or sequences writes one image per pair: "
                                 "give a folder, not a file");
            checkWritable(set.many ? *output / "x.png" : *output);
        }
    } catch (const InputError& e) {
        writeErrorReports(args, e.what(), out);
        throw;
    }
    Status worst = Status::Pass;
    for (size_t i = 0; i < set.pairs.size(); ++i) {
        outcomes.push_back(compareOne(args, set, set.pairs[i], tol, int(i)));
        worst = std::max(worst, outcomes.back().status);
    }
    writeReports(args, set, outcomes, worst, out);

    for (const Outcome& o : outcomes) {
        if (o.status == Status::Error && !set.many) {  // two files: the usual "error: ..." line
            err << "error: " << o.details.front() << '\n';
            continue;
        }
        const ImagePair& p = set.pairs[size_t(&o - outcomes.data())];
        err << upper(o.status) << ": " << (set.many ? o.name + ": " : "") << p.reference.string()
            << " vs " << p.candidate.string() << o.line << '\n';
        for (const std::string& d : o.details) err << "  " << d << '\n';
    }
    if (set.many) {
        int counts[4] = {};
        for (const Outcome& o : outcomes) ++counts[int(o.status)];
        err << outcomes.size() << " comparisons: " << counts[0] << " passed, " << counts[1]
            << " warned, " << counts[2] << " failed, " << counts[3] << " errors\n";
    }
    return exitCodeOf(worst);
}

}  // namespace pbr::compare
