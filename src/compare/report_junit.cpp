#include <cstdio>
#include <fstream>
#include <sstream>

#include "compare/report.h"
#include "core/atomic_file.h"
#include "core/error.h"

namespace pbr::compare {

std::string escapeMarkup(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (char ch : text) {
        switch (ch) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            case '\'':
                out += "&#39;";
                break;
            default:
                if (static_cast<unsigned char>(ch) < 0x20 && ch != '\n' && ch != '\t' && ch != '\r')
                    break;  // not allowed in XML 1.0
                out += ch;
        }
    }
    return out;
}

JunitCase junitCase(const CompareInputs& in, const CompareResult& r, double seconds) {
    std::vector<std::string> reasons = r.verdict.reasons();
    if (r.status() == Status::Warn)
        for (const CheckOutcome& c : r.warn->checks)
            if (!c.pass) reasons.push_back("WARN: " + c.detail);
    return {in.candidatePath.filename().string(),
            "pbrender.compare",
            seconds,
            r.verdict.pass,
            false,
            reasons,
            "reference: " + in.referencePath.string() +
                "\ncandidate: " + in.candidatePath.string() + "\n" + metricsSummary(r)};
}

JunitCase junitErrorCase(const std::string& name, const std::filesystem::path& reference,
                         const std::filesystem::path& candidate, const std::string& message) {
    JunitCase c{name, "pbrender.compare", 0.0, false, true, {message}, {}};
    c.details = "reference: " + reference.string() + "\ncandidate: " + candidate.string() + "\n";
    return c;
}

void writeJunitXml(const std::filesystem::path& path, const std::string& suite,
                   std::span<const JunitCase> cases) {
    size_t failures = 0, errors = 0;
    double total = 0.0;
    for (const JunitCase& c : cases) {
        errors += c.error;
        failures += !c.passed && !c.error;
        total += c.seconds;
    }
    auto seconds = [](double s) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.3f", s);
        return std::string(buf);
    };
    std::ostringstream out;
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites tests=\"" << cases.size()
        << "\" failures=\"" << failures << "\" errors=\"" << errors << "\" time=\""
        << seconds(total) << "\">\n"
        << "  <testsuite name=\"" << escapeMarkup(suite) << "\" tests=\"" << cases.size()
        << "\" failures=\"" << failures << "\" errors=\"" << errors << "\" skipped=\"0\" time=\""
        << seconds(total) << "\">\n";
    for (const JunitCase& c : cases) {
        out << "    <testcase name=\"" << escapeMarkup(c.name) << "\" classname=\""
            << escapeMarkup(c.className) << "\" time=\"" << seconds(c.seconds) << "\">\n";
        std::string message;
        for (const std::string& reason : c.reasons)
            message += (message.empty() ? "" : "; ") + reason;
        if (c.error)
            out << "      <error message=\"" << escapeMarkup(message) << "\" type=\"InputError\">"
                << escapeMarkup(message) << "</error>\n";
        else if (!c.passed)
            out << "      <failure message=\"" << escapeMarkup(message)
                << "\" type=\"ImageMismatch\">" << escapeMarkup(message) << "</failure>\n";
        if (!c.details.empty())
            out << "      <system-out>" << escapeMarkup(c.details) << "</system-out>\n";
        out << "    </testcase>\n";
    }
    out << "  </testsuite>\n</testsuites>\n";
    const std::string text = out.str();
    writeAtomically(path, [&](const std::filesystem::path& temp) {
        std::ofstream f(temp, std::ios::binary);
        f << text;
        f.close();
        if (!f) throw InputError(path.string(), "cannot write JUnit XML");
    });
}

}  // namespace pbr::compare
