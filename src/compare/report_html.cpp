#include <fstream>
#include <sstream>

#include "compare/diff_map.h"
#include "compare/report.h"
#include "core/atomic_file.h"
#include "core/error.h"

namespace pbr::compare {
namespace {

// Inline style and script: the report must open from a CI artifact with no other files.
constexpr const char* kStyle = R"(
body { font-family: sans-serif; background: #222; color: #eee; margin: 1.5em; }
h1 { font-size: 1.3em; } h2 { font-size: 1.1em; margin-top: 2em; }
.pass { color: #7c4; } .warn { color: #fc4; } .fail, .error { color: #f65; }
.row { display: flex; gap: 1em; flex-wrap: wrap; }
figure { margin: 0; } figcaption { font-size: 0.9em; color: #bbb; margin-bottom: 0.3em; }
img { image-rendering: pixelated; max-width: 45vw; border: 1px solid #555; }
img.flip { cursor: pointer; }
table { border-collapse: collapse; margin-top: 1em; }
td, th { border: 1px solid #555; padding: 0.25em 0.6em; text-align: left; }
a { color: #8cf; }
)";

// Per flip view: hover shows the candidate, leaving shows the reference; a click pins it.
constexpr const char* kScript = R"(
document.querySelectorAll('img.flip').forEach(flip => {
  const caption = document.getElementById(flip.dataset.caption);
  let pinned = false;
  const show = which => {
    flip.src = document.getElementById(which === 'ref' ? flip.dataset.ref : flip.dataset.cand).src;
    caption.textContent = (which === 'ref' ? 'reference' : 'candidate') + ' (hover or click to flip)';
  };
  flip.addEventListener('mouseenter', () => { if (!pinned) show('cand'); });
  flip.addEventListener('mouseleave', () => { if (!pinned) show('ref'); });
  flip.addEventListener('click', () => { pinned = !pinned; show(pinned ? 'cand' : 'ref'); });
});
)";

std::string upper(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = char(std::toupper(static_cast<unsigned char>(c)));
    return out;
}

void figure(std::ostream& out, const std::string& id, const std::string& caption,
            const std::string& uri) {
    out << "<figure><figcaption>" << escapeMarkup(caption) << "</figcaption><img id=\"" << id
        << "\" alt=\"" << id << "\" src=\"" << uri << "\"></figure>\n";
}

void row(std::ostream& out, const std::string& name, const std::string& value) {
    out << "<tr><th>" << escapeMarkup(name) << "</th><td>" << escapeMarkup(value) << "</td></tr>\n";
}

void heading(std::ostream& out, const std::string& status, const std::string& name,
             const std::filesystem::path& reference, const std::filesystem::path& candidate) {
    out << "<h1 class=\"" << status << "\" id=\"case-" << escapeMarkup(name) << "\">"
        << upper(status) << ": " << (name.empty() ? "" : escapeMarkup(name) + ": ")
        << escapeMarkup(reference.string()) << " vs " << escapeMarkup(candidate.string())
        << "</h1>\n";
}

void write(const std::filesystem::path& path, const std::string& text) {
    writeAtomically(path, [&](const std::filesystem::path& temp) {
        std::ofstream f(temp, std::ios::binary);
        f << text;
        f.close();
        if (!f) throw InputError(path.string(), "cannot write HTML report");
    });
}

}  // namespace

std::string htmlSection(const CompareInputs& in, const CompareResult& r, const std::string& name,
                        const std::string& id) {
    const std::string refUri = pngDataUri(displayImage(in.reference, in.hdr));
    const std::string candUri = pngDataUri(displayImage(in.candidate, in.hdr));
    const std::string diffUri = pngDataUri(heatMap(r.flip, in.mask));
    const float scale = autoDifferenceScale(r.pixels);
    const std::string absUri = pngDataUri(absDifferenceImage(in, scale));
    std::ostringstream out;
    heading(out, std::string(toString(r.status())), name, in.referencePath, in.candidatePath);
    out << "<ul>\n";
    for (const std::string& reason : r.verdict.reasons())
        out << "<li>" << escapeMarkup(reason) << "</li>\n";
    if (r.warn)
        for (const CheckOutcome& c : r.warn->checks)
            out << "<li class=\"" << (c.pass ? "pass" : "warn") << "\">"
                << (c.pass ? "warn check ok: " : "WARN: ") << escapeMarkup(c.detail) << "</li>\n";
    out << "</ul>\n<div class=\"row\">\n";
    figure(out, "ref" + id, "reference", refUri);
    figure(out, "cand" + id, "candidate", candUri);
    figure(
        out, "diff" + id,
        std::string(r.flip.hdr ? "HDR-FLIP" : "FLIP") + " error (black = none, yellow = maximal)",
        diffUri);
    char caption[96];
    std::snprintf(caption, sizeof caption,
                  "|reference - candidate| x %.4g (white = the largest difference)", scale);
    figure(out, "abs" + id, caption, absUri);
    out << "</div>\n<div class=\"row\"><figure><figcaption id=\"flipcaption" << id
        << "\">reference (hover or click to flip)</figcaption><img class=\"flip\" id=\"flip" << id
        << "\" alt=\"flip view\" data-ref=\"ref" << id << "\" data-cand=\"cand" << id
        << "\" data-caption=\"flipcaption" << id << "\" src=\"" << refUri
        << "\"></figure>\n<table>\n";
    std::istringstream summary(metricsSummary(r));
    for (std::string line; std::getline(summary, line);) {
        const size_t colon = line.find(": ");
        if (colon != std::string::npos) row(out, line.substr(0, colon), line.substr(colon + 2));
    }
    row(out, "size",
        std::to_string(in.reference.width) + "x" + std::to_string(in.reference.height));
    if (r.flip.hdr)
        row(out, "exposures",
            std::to_string(r.flip.exposures) + " from " + std::to_string(r.flip.startExposure) +
                " to " + std::to_string(r.flip.stopExposure) + " EV");
    out << "</table></div>\n";
    return out.str();
}

std::string htmlErrorSection(const std::string& name, const std::filesystem::path& reference,
                             const std::filesystem::path& candidate, const std::string& message) {
    std::ostringstream out;
    heading(out, "error", name, reference, candidate);
    out << "<p class=\"error\">" << escapeMarkup(message) << "</p>\n";
    return out.str();
}

void writeHtmlPage(const std::filesystem::path& path, const std::string& title,
                   const std::vector<HtmlSummaryRow>& summary,
                   const std::vector<std::string>& sections) {
    std::ostringstream out;
    out << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>"
        << escapeMarkup(title) << "</title>\n<style>" << kStyle << "</style></head><body>\n";
    if (summary.size() > 1) {
        out << "<h1>" << escapeMarkup(title)
            << "</h1>\n<table>\n<tr><th>case</th><th>status</th><th>detail</th></tr>\n";
        for (const HtmlSummaryRow& r : summary)
            out << "<tr><td><a href=\"#" << escapeMarkup(r.anchor) << "\">" << escapeMarkup(r.name)
                << "</a></td><td class=\"" << r.status << "\">" << upper(r.status) << "</td><td>"
                << escapeMarkup(r.detail) << "</td></tr>\n";
        out << "</table>\n";
    }
    for (const std::string& s : sections) out << s;
    out << "<script>" << kScript << "</script>\n</body></html>\n";
    write(path, out.str());
}

void writeHtmlReport(const std::filesystem::path& path, const CompareInputs& in,
                     const CompareResult& r) {
    const std::string title =
        upper(toString(r.status())) + ": " + in.candidatePath.filename().string();
    writeHtmlPage(path, title, {}, {htmlSection(in, r, "", "")});
}

}  // namespace pbr::compare
