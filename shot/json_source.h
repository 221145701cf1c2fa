#pragma once
// A small JSON reader that remembers the line of every value, so that shot file errors can
// point at the line of the offending field (nlohmann::json keeps no positions). Internal to
// the shot library.

#include <string>
#include <string_view>
#include <vector>

namespace liondance::shot::detail {

struct JsonValue {
  enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject };

  Kind kind = Kind::kNull;
  int line = 0;  // 1-based line of the value's first character
  bool boolean = false;
  double number = 0.0;              // may be +-inf when the literal overflows a double
  std::string text;                 // kString: the decoded string; kNumber: the literal as written
  std::vector<std::string> keys;    // kObject: member names, in file order
  std::vector<JsonValue> elements;  // kArray: the elements; kObject: the member values

  // kObject: the member named `key`, or nullptr.
  const JsonValue* find(std::string_view key) const;
};

// "a number", "an object", ...: for "expected X, got Y" messages.
const char* kind_name(JsonValue::Kind kind);

// Malformed text: where the parser stopped, and the JSON pointer of the value it was in.
struct JsonSyntaxError {
  int line;
  std::string pointer;
  std::string problem;
};

// Strict RFC 8259 JSON (a UTF-8 byte order mark is skipped). Duplicate member names are an
// error, since which one counts would be a guess. Throws JsonSyntaxError.
JsonValue parse_json(std::string_view text);

// RFC 6901: "/" + key with '~' and '/' escaped.
std::string pointer_append(const std::string& pointer, std::string_view key);
std::string pointer_append(const std::string& pointer, std::size_t index);

}  // namespace liondance::shot::detail
