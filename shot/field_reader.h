#pragma once
// Typed access to the line-annotated JSON tree, every failure a ShotError naming the file, the
// JSON pointer and the line. Internal to the shot library (shot.cpp, shot_look.cpp).

#include <array>
#include <cmath>
#include <string>
#include <string_view>

#include "planner/text.h"
#include "shot/json_source.h"
#include "shot/shot.h"

namespace liondance::shot::detail {

class FieldReader {
 public:
  using Kind = JsonValue::Kind;
  explicit FieldReader(const std::string& file) : file_(file) {}

  [[noreturn]] void fail(const std::string& pointer, int line, const std::string& problem) const {
    throw ShotError(file_, pointer, line, problem);
  }

  void expect(const JsonValue& v, Kind kind, const std::string& pointer) const {
    if (v.kind != kind)
      fail(pointer, v.line,
           std::string("expected ") + kind_name(kind) + ", got " + kind_name(v.kind));
  }

  // A missing field has no line of its own: report the object that should hold it.
  const JsonValue& member(const JsonValue& object, const std::string& pointer,
                          std::string_view key) const {
    const JsonValue* v = object.find(key);
    if (!v)
      fail(pointer_append(pointer, key), object.line,
           "missing required field \"" + std::string(key) + "\"");
    return *v;
  }

  double finite_number(const JsonValue& v, const std::string& pointer) const {
    expect(v, Kind::kNumber, pointer);
    if (!std::isfinite(v.number)) fail(pointer, v.line, "expected a finite number, got " + v.text);
    return v.number;
  }

  double positive_number(const JsonValue& v, const std::string& pointer) const {
    double x = finite_number(v, pointer);
    if (!(x > 0)) fail(pointer, v.line, "expected a positive number, got " + v.text);
    return x;
  }

  double non_negative_number(const JsonValue& v, const std::string& pointer) const {
    double x = finite_number(v, pointer);
    if (!(x >= 0)) fail(pointer, v.line, "expected a non-negative number, got " + v.text);
    return x;
  }

  double number_in(const JsonValue& v, const std::string& pointer, double lo, double hi) const {
    double x = finite_number(v, pointer);
    if (!(x >= lo && x <= hi))
      fail(
          pointer, v.line,
          "expected a number in [" + number_text(lo) + ", " + number_text(hi) + "], got " + v.text);
    return x;
  }

  int integer_in(const JsonValue& v, const std::string& pointer, int lo, int hi) const {
    double x = finite_number(v, pointer);
    if (!(x == std::floor(x) && x >= lo && x <= hi))
      fail(pointer, v.line,
           "expected a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) +
               "], got " + v.text);
    return int(x);
  }

  bool boolean(const JsonValue& v, const std::string& pointer) const {
    expect(v, Kind::kBool, pointer);
    return v.boolean;
  }

  const std::string& string(const JsonValue& v, const std::string& pointer) const {
    expect(v, Kind::kString, pointer);
    return v.text;
  }

  std::array<double, 3> vec3(const JsonValue& v, const std::string& pointer) const {
    expect(v, Kind::kArray, pointer);
    if (v.elements.size() != 3)
      fail(pointer, v.line,
           "expected 3 numbers, got " + std::to_string(v.elements.size()) + " elements");
    std::array<double, 3> out;
    for (std::size_t i = 0; i < 3; ++i)
      out[i] = finite_number(v.elements[i], pointer_append(pointer, i));
    return out;
  }

  // Fields of `object` not in `known`: an error, so that a misspelt key is not silently a
  // default (the shot's top level allows extra fields; its sections do not).
  template <std::size_t N>
  void only(const JsonValue& object, const std::string& pointer,
            const std::array<std::string_view, N>& known) const {
    for (std::size_t i = 0; i < object.keys.size(); ++i) {
      bool ok = false;
      for (std::string_view k : known)
        ok = ok || object.keys[i] == k;
      if (ok) continue;
      std::string list;
      for (std::string_view k : known)
        list += (list.empty() ? "" : ", ") + std::string(k);
      fail(pointer_append(pointer, object.keys[i]), object.elements[i].line,
           "unknown field \"" + object.keys[i] + "\" (known: " + list + ")");
    }
  }

  static std::string number_text(double x) { return planner::shortest_text(x); }

  const std::string& file() const { return file_; }

 private:
  const std::string& file_;
};

}  // namespace liondance::shot::detail
