// JSON (RFC 8259) with positions; numbers through from_chars, strings with \u escapes.
#include "gyropanel/lesson/json_reader.hpp"

#include <cctype>
#include <charconv>
#include <cmath>

namespace gyropanel::lesson::json {
namespace {

class Parser {
 public:
  Parser(std::string_view text, ParseError& error) : s_(text), error_(error) {}

  std::optional<Value> document() {
    skip_blanks();
    std::optional<Value> v = value(0);
    if (!v) return std::nullopt;
    skip_blanks();
    if (i_ < s_.size()) return fail("unexpected text after the JSON value");
    return v;
  }

 private:
  std::optional<Value> fail(std::string message) {
    if (error_.message.empty()) error_ = {line_, column(), std::move(message)};
    return std::nullopt;
  }
  int column() const { return int(i_ - line_start_) + 1; }
  void skip_blanks() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r')) {
      if (s_[i_] == '\n') {
        ++line_;
        line_start_ = i_ + 1;
      }
      ++i_;
    }
  }
  bool take(char c) {
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  bool word(std::string_view w) {
    if (s_.substr(i_, w.size()) != w) return false;
    i_ += w.size();
    return true;
  }

  std::optional<Value> value(int depth) {
    if (depth > 64) return fail("the JSON is nested too deeply");
    Value v;
    v.line = line_;
    v.column = column();
    if (i_ >= s_.size()) return fail("a value is missing");
    const char c = s_[i_];
    if (c == '{') return object(std::move(v), depth);
    if (c == '[') return array(std::move(v), depth);
    if (c == '"') {
      v.type = Value::Type::String;
      if (!string(v.string)) return std::nullopt;
      return v;
    }
    if (word("true") || word("false")) {
      v.type = Value::Type::Bool;
      v.boolean = c == 't';
      return v;
    }
    if (word("null")) return v;
    return number(std::move(v));
  }

  std::optional<Value> number(Value v) {
    const std::size_t start = i_;
    take('-');
    while (i_ < s_.size() && (std::isdigit((unsigned char)s_[i_]) || s_[i_] == '.' || s_[i_] == 'e' || s_[i_] == 'E' ||
                              s_[i_] == '+' || s_[i_] == '-'))
      ++i_;
    const std::string_view text = s_.substr(start, i_ - start);
    const std::size_t d = !text.empty() && text[0] == '-' ? 1 : 0;  // the first digit
    const bool bad_start = text.size() <= d || !std::isdigit((unsigned char)text[d]) ||
                           (text[d] == '0' && text.size() > d + 1 && std::isdigit((unsigned char)text[d + 1]));
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v.number);
    if (bad_start || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v.number) ||
        text.back() == '.' || text.find(".e") != std::string_view::npos) {
      i_ = start;
      if (text.empty()) return fail("expected a value (a number, a string, true, false, null, [ or {)");
      std::string message = "\"";
      message.append(text);
      message += "\" is not a JSON number";
      return fail(std::move(message));
    }
    v.type = Value::Type::Number;
    v.is_integer = text.find_first_of(".eE") == std::string_view::npos;
    return v;
  }

  bool hex4(unsigned& out) {
    out = 0;
    for (int k = 0; k < 4; ++k, ++i_) {
      if (i_ >= s_.size() || !std::isxdigit((unsigned char)s_[i_])) return false;
      const char h = s_[i_];
      out = out * 16 + unsigned(std::isdigit((unsigned char)h) ? h - '0' : (h | 0x20) - 'a' + 10);
    }
    return true;
  }
  static void append_utf8(std::string& out, unsigned cp) {
    if (cp < 0x80) {
      out += char(cp);
    } else if (cp < 0x800) {
      out += char(0xC0 | (cp >> 6));
      out += char(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += char(0xE0 | (cp >> 12));
      out += char(0x80 | ((cp >> 6) & 0x3F));
      out += char(0x80 | (cp & 0x3F));
    } else {
      out += char(0xF0 | (cp >> 18));
      out += char(0x80 | ((cp >> 12) & 0x3F));
      out += char(0x80 | ((cp >> 6) & 0x3F));
      out += char(0x80 | (cp & 0x3F));
    }
  }
  bool escape(std::string& out) {
    if (i_ >= s_.size()) return false;
    const char e = s_[i_++];
    switch (e) {
      case '"': out += '"'; return true;
      case '\\': out += '\\'; return true;
      case '/': out += '/'; return true;
      case 'b': out += '\b'; return true;
      case 'f': out += '\f'; return true;
      case 'n': out += '\n'; return true;
      case 'r': out += '\r'; return true;
      case 't': out += '\t'; return true;
      case 'u': break;
      default: return false;
    }
    unsigned cp = 0;
    if (!hex4(cp)) return false;
    if (cp >= 0xD800 && cp < 0xDC00) {  // a surrogate pair
      unsigned low = 0;
      if (!word("\\u") || !hex4(low) || low < 0xDC00 || low >= 0xE000) return false;
      cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
    } else if (cp >= 0xDC00 && cp < 0xE000) {
      return false;
    }
    append_utf8(out, cp);
    return true;
  }
  bool string(std::string& out) {
    ++i_;  // the opening quote
    while (i_ < s_.size() && s_[i_] != '"') {
      const char c = s_[i_];
      if ((unsigned char)c < 0x20) return bool(fail("a string must not hold a control character or a line break"));
      if (c == '\\') {
        ++i_;
        if (!escape(out)) return bool(fail("a bad escape in a string"));
        continue;
      }
      out += c;
      ++i_;
    }
    if (!take('"')) return bool(fail("a string is not closed"));
    return true;
  }

  std::optional<Value> array(Value v, int depth) {
    v.type = Value::Type::Array;
    ++i_;
    skip_blanks();
    if (take(']')) return v;
    while (true) {
      skip_blanks();
      std::optional<Value> item = value(depth + 1);
      if (!item) return std::nullopt;
      v.items.push_back(std::move(*item));
      skip_blanks();
      if (take(']')) return v;
      if (!take(',')) return fail("expected , or ] in the array");
    }
  }

  std::optional<Value> object(Value v, int depth) {
    v.type = Value::Type::Object;
    ++i_;
    skip_blanks();
    if (take('}')) return v;
    while (true) {
      skip_blanks();
      if (i_ >= s_.size() || s_[i_] != '"') return fail("expected a key in quotes");
      std::string key;
      if (!string(key)) return std::nullopt;
      skip_blanks();
      if (!take(':')) return fail("expected : after the key");
      skip_blanks();
      std::optional<Value> member = value(depth + 1);
      if (!member) return std::nullopt;
      v.members.push_back(Member{std::move(key), std::move(*member)});
      skip_blanks();
      if (take('}')) return v;
      if (!take(',')) return fail("expected , or } in the object");
    }
  }

  std::string_view s_;
  ParseError& error_;
  std::size_t i_ = 0, line_start_ = 0;
  int line_ = 1;
};

}  // namespace

std::optional<Value> parse(std::string_view text, ParseError& error) {
  error = {};
  return Parser(text, error).document();
}

}  // namespace gyropanel::lesson::json
