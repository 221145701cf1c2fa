#include "shot/json_source.h"

#include <charconv>
#include <cstdint>
#include <limits>
#include <system_error>

namespace liondance::shot::detail {

const JsonValue* JsonValue::find(std::string_view key) const {
  if (kind != Kind::kObject) return nullptr;
  for (std::size_t i = 0; i < keys.size(); ++i)
    if (keys[i] == key) return &elements[i];
  return nullptr;
}

const char* kind_name(JsonValue::Kind kind) {
  switch (kind) {
    case JsonValue::Kind::kNull:
      return "null";
    case JsonValue::Kind::kBool:
      return "a boolean";
    case JsonValue::Kind::kNumber:
      return "a number";
    case JsonValue::Kind::kString:
      return "a string";
    case JsonValue::Kind::kArray:
      return "an array";
    case JsonValue::Kind::kObject:
      return "an object";
  }
  return "a value";
}

std::string pointer_append(const std::string& pointer, std::string_view key) {
  std::string out = pointer + "/";
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

std::string pointer_append(const std::string& pointer, std::size_t index) {
  return pointer + "/" + std::to_string(index);
}

namespace {

// Deep enough for any sane file (a shot nests 5 levels), shallow enough that recursion cannot
// overflow the stack, even in a sanitizer's larger frames.
constexpr int kMaxDepth = 256;
// Values in one document: 65,535 piles take about 330,000. Bounds the memory a hostile file
// can make the tree take (a value is about 100 bytes, its text can be 2).
constexpr std::size_t kMaxValues = 1'000'000;

class Parser {
 public:
  explicit Parser(std::string_view text) : text_(text) {
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;
  }

  JsonValue parse_document() {
    skip_whitespace();
    if (at_end()) fail_at_end("empty file, expected a JSON value");
    JsonValue root = parse_value(0);
    skip_whitespace();
    if (!at_end()) fail("unexpected " + describe_here() + " after the end of the JSON value");
    return root;
  }

 private:
  bool at_end() const { return pos_ >= text_.size(); }
  char peek() const { return text_[pos_]; }

  void advance() {
    if (text_[pos_] == '\n') ++line_;
    ++pos_;
  }

  void skip_whitespace() {
    while (!at_end()) {
      char c = peek();
      if (c != ' ' && c != '\t' && c != '\n' && c != '\r') break;
      advance();
    }
  }

  // The JSON pointer of the value being read, built only when it is needed.
  std::string pointer() const {
    std::string out;
    for (const std::string& segment : path_)
      out += "/" + segment;
    return out;
  }

  [[noreturn]] void fail(const std::string& problem) const {
    throw JsonSyntaxError{line_, pointer(), problem};
  }

  // A trailing comma is the mistake, not the bracket after it: blame the comma's line.
  [[noreturn]] void fail_on_line(int line, const std::string& problem) const {
    throw JsonSyntaxError{line, pointer(), problem};
  }

  // At the end of input the useful line is the last one with content, not the empty line
  // after a final newline.
  [[noreturn]] void fail_at_end(const std::string& problem) const {
    int line = 1;
    std::size_t last = text_.find_last_not_of(" \t\r\n");
    if (last != std::string_view::npos)
      for (std::size_t i = 0; i < last; ++i)
        if (text_[i] == '\n') ++line;
    throw JsonSyntaxError{line, pointer(), problem};
  }

  std::string describe_here() const {
    if (at_end()) return "end of file";
    unsigned char c = static_cast<unsigned char>(peek());
    if (c < 0x20 || c >= 0x7f) return "byte 0x" + hex(c);
    return std::string("'") + char(c) + "'";
  }

  static std::string hex(unsigned value) {
    static constexpr char kDigits[] = "0123456789abcdef";
    std::string s;
    s += kDigits[(value >> 4) & 0xf];
    s += kDigits[value & 0xf];
    return s;
  }

  void expect_more(const char* what) const {
    if (at_end()) fail_at_end(std::string("unexpected end of file, expected ") + what);
  }

  JsonValue parse_value(int depth) {
    expect_more("a value");
    if (depth > kMaxDepth) fail("nesting deeper than 256 levels");
    if (++values_ > kMaxValues) fail("more than 1000000 values in one file");
    JsonValue v;
    v.line = line_;
    char c = peek();
    if (c == '{') {
      parse_object(v, depth);
    } else if (c == '[') {
      parse_array(v, depth);
    } else if (c == '"') {
      v.kind = JsonValue::Kind::kString;
      v.text = parse_string();
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      parse_number(v);
    } else if (c == 't' || c == 'f' || c == 'n' || c == 'N' || c == 'I') {
      parse_literal(v);
    } else {
      fail("expected a value, got " + describe_here());
    }
    return v;
  }

  void parse_object(JsonValue& v, int depth) {
    v.kind = JsonValue::Kind::kObject;
    advance();  // '{'
    skip_whitespace();
    expect_more("a member name or '}'");
    if (peek() == '}') {
      advance();
      return;
    }
    int comma_line = line_;
    while (true) {
      skip_whitespace();
      expect_more("a member name");
      if (peek() == '}') fail_on_line(comma_line, "trailing comma before '}'");
      if (peek() != '"') fail("expected a member name in quotes, got " + describe_here());
      std::string key = parse_string();
      path_.push_back(pointer_append("", key).substr(1));
      for (const std::string& k : v.keys)
        if (k == key) fail("duplicate member \"" + key + "\"");
      skip_whitespace();
      expect_more("':'");
      if (peek() != ':') fail("expected ':' after the member name, got " + describe_here());
      advance();
      skip_whitespace();
      v.elements.push_back(parse_value(depth + 1));
      v.keys.push_back(std::move(key));
      path_.pop_back();
      skip_whitespace();
      expect_more("',' or '}'");
      if (peek() == ',') {
        comma_line = line_;
        advance();
        continue;
      }
      if (peek() == '}') {
        advance();
        return;
      }
      fail("expected ',' or '}' after a member, got " + describe_here());
    }
  }

  void parse_array(JsonValue& v, int depth) {
    v.kind = JsonValue::Kind::kArray;
    advance();  // '['
    skip_whitespace();
    expect_more("a value or ']'");
    if (peek() == ']') {
      advance();
      return;
    }
    int comma_line = line_;
    while (true) {
      skip_whitespace();
      expect_more("a value");
      if (peek() == ']') fail_on_line(comma_line, "trailing comma before ']'");
      path_.push_back(std::to_string(v.elements.size()));
      v.elements.push_back(parse_value(depth + 1));
      path_.pop_back();
      skip_whitespace();
      expect_more("',' or ']'");
      if (peek() == ',') {
        comma_line = line_;
        advance();
        continue;
      }
      if (peek() == ']') {
        advance();
        return;
      }
      fail("expected ',' or ']' after an element, got " + describe_here());
    }
  }

  void parse_literal(JsonValue& v) {
    std::size_t start = pos_;
    while (!at_end() && ((peek() >= 'a' && peek() <= 'z') || (peek() >= 'A' && peek() <= 'Z')))
      ++pos_;  // letters only: no newline to count
    std::string_view word = text_.substr(start, pos_ - start);
    if (word == "true" || word == "false") {
      v.kind = JsonValue::Kind::kBool;
      v.boolean = word == "true";
    } else if (word == "null") {
      v.kind = JsonValue::Kind::kNull;
    } else if (word == "NaN" || word == "Infinity") {
      pos_ = start;
      fail("JSON has no " + std::string(word) + "; write a finite number");
    } else {
      pos_ = start;
      fail("expected a value, got '" + std::string(word) + "'");
    }
  }

  void parse_number(JsonValue& v) {
    std::size_t start = pos_;
    auto digits = [&] {
      std::size_t from = pos_;
      while (!at_end() && peek() >= '0' && peek() <= '9')
        ++pos_;
      return pos_ - from;
    };
    constexpr auto npos = std::string_view::npos;
    auto bad = [&](const char* why) {
      std::size_t end = pos_;
      // At most 40 characters of it: enough to recognise it in the file.
      while (end < text_.size() && end - start < 40 &&
             std::string_view(" \t\r\n,]}").find(text_[end]) == npos)
        ++end;
      pos_ = start;
      fail("invalid number '" + std::string(text_.substr(start, end - start)) + "': " + why);
    };
    if (peek() == '-') ++pos_;
    if (at_end() || !(peek() >= '0' && peek() <= '9')) bad("expected a digit");
    std::size_t int_start = pos_;
    std::size_t int_digits = digits();
    if (int_digits > 1 && text_[int_start] == '0') bad("leading zeros are not allowed");
    if (!at_end() && peek() == '.') {
      ++pos_;
      if (digits() == 0) bad("expected a digit after '.'");
    }
    if (!at_end() && (peek() == 'e' || peek() == 'E')) {
      ++pos_;
      if (!at_end() && (peek() == '+' || peek() == '-')) ++pos_;
      if (digits() == 0) bad("expected a digit in the exponent");
    }
    if (!at_end() && ((peek() >= 'a' && peek() <= 'z') || (peek() >= 'A' && peek() <= 'Z') ||
                      peek() == '.' || peek() == '_'))
      bad("unexpected character");

    v.kind = JsonValue::Kind::kNumber;
    v.text = std::string(text_.substr(start, pos_ - start));
    const char* first = v.text.data();
    const char* last = first + v.text.size();
    auto [ptr, ec] = std::from_chars(first, last, v.number);
    if (ec == std::errc::result_out_of_range) {
      // Overflow becomes +-inf (the shot reader rejects it by field), underflow becomes 0.
      bool negative = v.text[0] == '-';
      v.number = decimal_exponent(v.text) > 0 ? std::numeric_limits<double>::infinity() : 0.0;
      if (negative) v.number = -v.number;
    } else if (ec != std::errc() || ptr != last) {
      bad("not a number");
    }
  }

  // Rough power of ten of a valid JSON number literal: positive means huge, negative tiny.
  static long long decimal_exponent(const std::string& literal) {
    std::size_t i = literal[0] == '-' ? 1 : 0;
    long long leading = 0;  // digits before the point, or -(zeros after "0.")
    if (literal[i] != '0') {
      while (i < literal.size() && literal[i] >= '0' && literal[i] <= '9')
        ++leading, ++i;
    } else {
      ++i;
      if (i < literal.size() && literal[i] == '.') {
        ++i;
        while (i < literal.size() && literal[i] == '0')
          --leading, ++i;
      }
    }
    long long exponent = 0;
    std::size_t e = literal.find_first_of("eE");
    if (e != std::string::npos) {
      std::size_t j = e + 1;
      bool negative = false;
      if (literal[j] == '+' || literal[j] == '-') negative = literal[j++] == '-';
      for (; j < literal.size(); ++j) {
        exponent = exponent * 10 + (literal[j] - '0');
        if (exponent > 1'000'000'000) break;  // far beyond any double
      }
      if (negative) exponent = -exponent;
    }
    return leading + exponent;
  }

  unsigned parse_hex4() {
    unsigned value = 0;
    for (int k = 0; k < 4; ++k) {
      if (at_end()) fail_at_end("unexpected end of file in a \\u escape");
      char c = peek();
      unsigned digit;
      if (c >= '0' && c <= '9')
        digit = unsigned(c - '0');
      else if (c >= 'a' && c <= 'f')
        digit = unsigned(c - 'a' + 10);
      else if (c >= 'A' && c <= 'F')
        digit = unsigned(c - 'A' + 10);
      else
        fail("expected 4 hex digits after \\u, got " + describe_here());
      value = value * 16 + digit;
      ++pos_;
    }
    return value;
  }

  static void append_utf8(std::string& out, std::uint32_t cp) {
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

  std::string parse_string() {
    advance();  // opening quote
    std::string out;
    while (true) {
      if (at_end()) fail_at_end("unexpected end of file inside a string");
      char c = peek();
      if (c == '"') {
        advance();
        return out;
      }
      if (static_cast<unsigned char>(c) < 0x20)
        fail(c == '\n' ? "unterminated string (a newline inside quotes)"
                       : "control character " + describe_here() + " inside a string");
      if (c != '\\') {
        out += c;
        ++pos_;
        continue;
      }
      ++pos_;
      if (at_end()) fail_at_end("unexpected end of file in an escape");
      char e = peek();
      ++pos_;
      switch (e) {
        case '"':
        case '\\':
        case '/':
          out += e;
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u': {
          std::uint32_t cp = parse_hex4();
          if (cp >= 0xD800 && cp <= 0xDBFF) {
            if (text_.substr(pos_, 2) != "\\u") fail("unpaired UTF-16 surrogate");
            pos_ += 2;
            std::uint32_t low = parse_hex4();
            if (low < 0xDC00 || low > 0xDFFF) fail("unpaired UTF-16 surrogate");
            cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
          } else if (cp >= 0xDC00 && cp <= 0xDFFF) {
            fail("unpaired UTF-16 surrogate");
          }
          append_utf8(out, cp);
          break;
        }
        default:
          --pos_;
          fail("invalid escape '\\" + std::string(1, e) + "' in a string");
      }
    }
  }

  std::string_view text_;
  std::size_t pos_ = 0;
  int line_ = 1;
  std::vector<std::string> path_;  // escaped pointer segments of the value being read
  std::size_t values_ = 0;
};

}  // namespace

JsonValue parse_json(std::string_view text) {
  return Parser(text).parse_document();
}

}  // namespace liondance::shot::detail
