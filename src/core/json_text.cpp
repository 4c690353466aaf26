#include "core/json_text.h"

#include <optional>
#include <unordered_set>
#include <vector>

#include "core/error.h"

namespace pbr {
namespace {

using nlohmann::json;

// A SAX pass that only tracks where it is, run again over text that failed to parse, to name the
// JSON pointer and position of the failure (nlohmann's overflow error has no position).
class Locator {
  public:
    bool null() { return value(); }
    bool boolean(bool) { return value(); }
    bool number_integer(json::number_integer_t) { return value(); }
    bool number_unsigned(json::number_unsigned_t) { return value(); }
    bool number_float(json::number_float_t, const json::string_t&) { return value(); }
    bool string(json::string_t&) { return value(); }
    bool binary(json::binary_t&) { return value(); }
    bool start_object(std::size_t) { return push(false); }
    bool end_object() { return pop(); }
    bool start_array(std::size_t) { return push(true); }
    bool end_array() { return pop(); }
    bool key(json::string_t& k) {
        Frame& f = frames_.back();
        f.key = k;
        f.hasKey = true;
        if (findDuplicates_ && !f.seen.insert(k).second) {
            duplicate = currentPointer();
            return false;  // stops the pass
        }
        return true;
    }
    explicit Locator(bool findDuplicates = false) : findDuplicates_(findDuplicates) {}
    bool parse_error(std::size_t position, const std::string& lastToken, const json::exception&) {
        tokenStart = position >= lastToken.size() ? position - lastToken.size() : 0;
        pointer = currentPointer();
        return false;
    }

    std::size_t tokenStart = 0;  // 0-based offset of the token that failed
    std::string pointer;         // of the value being read when it failed ("" = the root)
    std::optional<std::string> duplicate;  // pointer of the first key given twice in an object

  private:
    struct Frame {
        bool array = false;
        std::size_t next = 0;  // index of the array element being read
        std::string key;       // key of the object member being read
        bool hasKey = false;   // false until the object's first key is read
        std::unordered_set<std::string> seen;  // keys of the object so far (duplicate search)
    };
    bool value() {
        if (!frames_.empty() && frames_.back().array) ++frames_.back().next;
        return true;
    }
    bool push(bool array) {
        frames_.push_back({array, 0, {}, false, {}});
        return true;
    }
    bool pop() {
        frames_.pop_back();
        return value();
    }
    std::string currentPointer() const {
        std::string p;
        for (const Frame& f : frames_) {
            if (!f.array && !f.hasKey) break;  // failed before the object's first key
            p += '/';
            if (f.array) {
                p += std::to_string(f.next);
                continue;
            }
            for (char c : f.key) p += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
        }
        return p;
    }
    std::vector<Frame> frames_;
    bool findDuplicates_ = false;
};

struct TextPosition {
    std::size_t line = 1, column = 1;
};

TextPosition positionOf(std::string_view text, std::size_t offset) {
    TextPosition p;
    for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
        if (text[i] == '\n')
            ++p.line, p.column = 1;
        else
            ++p.column;
    }
    return p;
}

// "parse error at line 1, column 4: syntax error while parsing value - ..." → "syntax error ...".
std::string syntaxMessage(const std::string& what) {
    std::string text = withoutJsonExceptionPrefix(what);
    const std::size_t at = text.find("parse error");
    const std::size_t colon = text.find(": ", at == std::string::npos ? 0 : at);
    return colon == std::string::npos ? text : text.substr(colon + 2);
}

Locator locate(std::string_view text, JsonTextOptions options) {
    Locator locator;
    json::sax_parse(text, &locator, json::input_format_t::json, true, options.allowComments);
    return locator;
}

}  // namespace

std::string withoutJsonExceptionPrefix(std::string_view message) {
    std::string text(message);
    for (std::size_t at; (at = text.find("[json.exception.")) != std::string::npos;) {
        const std::size_t close = text.find("] ", at);
        if (close == std::string::npos) break;
        text.erase(at, close + 2 - at);
    }
    return text;
}

json parseJsonText(std::string_view text, const std::string& source, JsonTextOptions options) {
    try {
        json doc = json::parse(text, nullptr, true, options.allowComments);
        if (options.rejectDuplicateKeys && doc.is_structured()) {
            Locator finder(true);
            json::sax_parse(text, &finder, json::input_format_t::json, true, options.allowComments);
            if (finder.duplicate) {
                const std::size_t slash = finder.duplicate->rfind('/');
                throw JsonTextError(source + ":" + *finder.duplicate,
                                    "duplicate key '" + finder.duplicate->substr(slash + 1) +
                                        "': an object may name each key once");
            }
        }
        return doc;
    } catch (const json::parse_error& e) {
        // e.byte is 1-based: the position of the character that could not be read.
        const Locator where = locate(text, options);
        const std::string in = where.pointer.empty() ? "" : " (in " + where.pointer + ")";
        const TextPosition p = positionOf(text, e.byte > 0 ? e.byte - 1 : 0);
        throw JsonTextError(source + ":" + std::to_string(p.line) + ":" + std::to_string(p.column),
                            syntaxMessage(e.what()) + in);
    } catch (const json::exception& e) {  // out_of_range.406: a number too large for a double
        const Locator where = locate(text, options);
        std::string message = withoutJsonExceptionPrefix(e.what());
        const std::size_t quote = message.find('\'');
        if (e.id == 406 && quote != std::string::npos)
            message =
                "number " + message.substr(quote) + " does not fit a double (largest: 1.8e308)";
        const TextPosition p = positionOf(text, where.tokenStart);
        throw JsonTextError(source + ":" + (where.pointer.empty() ? "/" : where.pointer),
                            message + " (line " + std::to_string(p.line) + ", column " +
                                std::to_string(p.column) + ")");
    }
}

std::string dumpJson(const json& value, int indent) {
    return value.dump(indent, ' ', false, json::error_handler_t::replace);
}

std::string dumpJson(const nlohmann::ordered_json& value, int indent) {
    return value.dump(indent, ' ', false, json::error_handler_t::replace);
}

}  // namespace pbr
