#pragma once
// Typed access to the line-annotated JSON tree, every failure a ShotProblem naming the JSON
// pointer and the line. A failed field is recorded and reading goes on with the next one, so
// that one reading reports every problem of a file. Internal to the shot library (shot.cpp,
// look.cpp).

#include <array>
#include <cmath>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "planner/text.h"
#include "shot/json_source.h"
#include "shot/shot.h"

namespace liondance::shot::detail {

// The problems found so far. Beyond kMaxKept only the count grows: the message shows 20.
class Problems {
 public:
  static constexpr std::size_t kMaxKept = 10000;

  void add(const ShotProblem& p) {
    ++total_;
    if (list_.size() < kMaxKept) list_.push_back(p);
  }
  bool empty() const { return total_ == 0; }
  std::size_t total() const { return total_; }
  // The ShotError for everything found, problems in the order of their lines.
  [[noreturn]] void raise(const std::string& file) const;

 private:
  std::vector<ShotProblem> list_;
  std::size_t total_ = 0;
};

// The known name closest to `name` by edit distance (adjacent transpositions count one,
// letters' case is ignored) when it is close enough to be a likely misspelling, or a known
// name that is `name` plus a unit suffix ("azimuth" -> "azimuth_degrees"); "" when none is.
std::string closest_name(std::string_view name, const std::vector<std::string_view>& known);

// `unknown <what> "name" (did you mean "x"?)`, or with the known names listed when none is
// close.
std::string unknown_name_problem(const char* what, std::string_view name,
                                 const std::vector<std::string_view>& known);

class FieldReader {
 public:
  using Kind = JsonValue::Kind;
  FieldReader(const std::string& file, Problems& problems) : file_(file), problems_(problems) {}

  // Ends the reading of the current field: attempt() records the problem.
  [[noreturn]] void fail(const std::string& pointer, int line, const std::string& problem) const {
    throw ShotError(file_, pointer, line, problem);
  }

  // Records a problem without ending the current field.
  void report(const std::string& pointer, int line, const std::string& problem) const {
    problems_.add({pointer, line, problem});
  }

  // Runs `read`; a problem it fails with is recorded. False when it failed.
  template <typename F>
  bool attempt(F&& read) const {
    try {
      read();
      return true;
    } catch (const ShotError& e) {
      for (const ShotProblem& p : e.problems())
        problems_.add(p);
      return false;
    }
  }

  // read(value, pointer) for the member `key` of `object` when it is there. False only when
  // it is there and could not be read.
  template <typename F>
  bool field(const JsonValue& object, const std::string& pointer, std::string_view key,
             F&& read) const {
    const JsonValue* x = object.find(key);
    if (!x) return true;
    const std::string at = pointer_append(pointer, key);
    return attempt([&] { read(*x, at); });
  }

  bool failed_any() const { return !problems_.empty(); }
  std::size_t problem_count() const { return problems_.total(); }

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

  // Three numbers, each in [lo, hi].
  std::array<double, 3> vec3(const JsonValue& v, const std::string& pointer, double lo,
                             double hi) const {
    expect(v, Kind::kArray, pointer);
    if (v.elements.size() != 3)
      fail(pointer, v.line,
           "expected 3 numbers, got " + std::to_string(v.elements.size()) + " elements");
    std::array<double, 3> out;
    for (std::size_t i = 0; i < 3; ++i)
      out[i] = number_in(v.elements[i], pointer_append(pointer, i), lo, hi);
    return out;
  }

  // Records every field of `object` not in `known`, with the closest known name, so that a
  // misspelt key is never silently a default.
  void only(const JsonValue& object, const std::string& pointer,
            const std::vector<std::string_view>& known) const {
    for (std::size_t i = 0; i < object.keys.size(); ++i) {
      bool ok = false;
      for (std::string_view k : known)
        ok = ok || object.keys[i] == k;
      if (!ok)
        report(pointer_append(pointer, object.keys[i]), object.elements[i].line,
               unknown_name_problem("field", object.keys[i], known));
    }
  }

  static std::string number_text(double x) { return planner::shortest_text(x); }

  const std::string& file() const { return file_; }

 private:
  const std::string& file_;
  Problems& problems_;
};

}  // namespace liondance::shot::detail
