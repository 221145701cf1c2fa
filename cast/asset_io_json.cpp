#include "cast/asset_io_json.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

#include "cast/asset_io.h"

namespace liondance::cast::detail {

std::string pointer_child(const std::string& pointer, const std::string& key) {
  std::string out = pointer + "/";
  for (char c : key)
    out += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
  return out;
}

std::string pointer_child(const std::string& pointer, std::size_t index) {
  return pointer + "/" + std::to_string(index);
}

std::string number_text(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

namespace {

using nlohmann::json;

// Far more than any asset needs; keeps every recursion into the JSON shallow.
constexpr int kMaxJsonDepth = 64;

// The glTF JSON, checked for what tinygltf lets through or would recurse on: nesting, numbers
// that are not finite, wrong types, missing fields and indices out of range, in the parts the
// animator reads.
class JsonCheck {
 public:
  JsonCheck(const std::string& file, const json& root) : file_(file), root_(root) {}

  void run() {
    depth_and_numbers(root_, "", 0);
    if (!root_.is_object()) fail("", "expected an object at the top level");
    for (const char* name :
         {"nodes", "skins", "meshes", "accessors", "bufferViews", "buffers", "materials"}) {
      std::size_t& n = sizes_[name];
      if (const json* a = find(root_, name)) {
        if (!a->is_array()) fail(pointer_child("", name), "expected an array");
        n = a->size();
        for (std::size_t i = 0; i < n; ++i)
          if (!(*a)[i].is_object())
            fail(pointer_child(pointer_child("", name), i), "expected an object");
      }
    }
    each("nodes", [&](const json& v, const std::string& p) { node(v, p); });
    each("skins", [&](const json& v, const std::string& p) { skin(v, p); });
    each("meshes", [&](const json& v, const std::string& p) { mesh(v, p); });
    each("accessors", [&](const json& v, const std::string& p) { accessor(v, p); });
    each("bufferViews", [&](const json& v, const std::string& p) { buffer_view(v, p); });
    each("buffers", [&](const json& v, const std::string& p) {
      whole(v, p, "byteLength", 1, kMaxAssetBytes, true);
    });
    each("materials", [&](const json& v, const std::string& p) { material(v, p); });
  }

 private:
  [[noreturn]] void fail(const std::string& pointer, const std::string& problem) const {
    throw AssetError(file_, pointer, problem);
  }

  static const json* find(const json& object, const char* key) {
    auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  }

  void depth_and_numbers(const json& v, const std::string& pointer, int depth) const {
    if (depth > kMaxJsonDepth) fail(pointer, "nested deeper than 64 levels");
    if (v.is_number_float() && !std::isfinite(v.get<double>()))
      fail(pointer, "expected a finite number");
    if (v.is_array())
      for (std::size_t i = 0; i < v.size(); ++i)
        depth_and_numbers(v[i], pointer_child(pointer, i), depth + 1);
    if (v.is_object())
      for (auto it = v.begin(); it != v.end(); ++it)
        depth_and_numbers(*it, pointer_child(pointer, it.key()), depth + 1);
  }

  template <typename F>
  void each(const char* name, F&& check) const {
    if (const json* a = find(root_, name))
      for (std::size_t i = 0; i < a->size(); ++i)
        check((*a)[i], pointer_child(pointer_child("", name), i));
  }

  // A whole number in [lo, hi] (written as an integer or as a whole decimal).
  std::optional<double> whole(const json& object, const std::string& pointer, const char* key,
                              double lo, double hi, bool required) const {
    const json* v = find(object, key);
    const std::string at = pointer_child(pointer, key);
    if (!v) {
      if (required) fail(at, "missing required field");
      return std::nullopt;
    }
    if (!v->is_number()) fail(at, "expected a whole number, got " + type_of(*v));
    const double x = v->get<double>();
    if (!(x == std::floor(x) && x >= lo && x <= hi))
      fail(at, "expected a whole number in [" + number_text(lo) + ", " + number_text(hi) +
                   "], got " + v->dump());
    return x;
  }

  // An index into the top-level array `of`.
  void index(const json& object, const std::string& pointer, const char* key, const char* of,
             bool required = false) const {
    const json* v = find(object, key);
    if (v)
      check_index(*v, pointer_child(pointer, key), of);
    else if (required)
      fail(pointer_child(pointer, key), "missing required field");
  }

  void check_index(const json& v, const std::string& at, const char* of) const {
    if (!v.is_number()) fail(at, "expected an index, got " + type_of(v));
    const double x = v.get<double>();
    if (!(x >= 0 && x == std::floor(x)))
      fail(at, "expected an index (a whole number >= 0), got " + v.dump());
    const std::size_t n = sizes_.at(of);
    if (x >= double(n))
      fail(at, "index " + v.dump() + " out of range: the file has " + std::to_string(n) + " " + of);
  }

  void indices(const json& object, const std::string& pointer, const char* key, const char* of,
               bool required, bool non_empty) const {
    const json* v = find(object, key);
    const std::string at = pointer_child(pointer, key);
    if (!v) {
      if (required) fail(at, "missing required field");
      return;
    }
    if (!v->is_array()) fail(at, "expected an array, got " + type_of(*v));
    if (non_empty && v->empty()) fail(at, "expected at least one index");
    for (std::size_t i = 0; i < v->size(); ++i)
      check_index((*v)[i], pointer_child(at, i), of);
  }

  void numbers(const json& object, const std::string& pointer, const char* key, std::size_t count,
               double lo, double hi) const {
    const json* v = find(object, key);
    if (!v) return;
    const std::string at = pointer_child(pointer, key);
    if (!v->is_array() || v->size() != count)
      fail(at, "expected an array of " + std::to_string(count) + " numbers");
    for (std::size_t i = 0; i < count; ++i) {
      if (!(*v)[i].is_number())
        fail(pointer_child(at, i), "expected a number, got " + type_of((*v)[i]));
      const double x = (*v)[i].get<double>();
      if (!(x >= lo && x <= hi))
        fail(pointer_child(at, i), "expected a number in [" + number_text(lo) + ", " +
                                       number_text(hi) + "], got " + number_text(x));
    }
  }

  void number_in(const json& object, const std::string& pointer, const char* key, double lo,
                 double hi) const {
    const json* v = find(object, key);
    if (!v) return;
    if (!v->is_number()) fail(pointer_child(pointer, key), "expected a number, got " + type_of(*v));
    const double x = v->get<double>();
    if (!(x >= lo && x <= hi))
      fail(pointer_child(pointer, key), "expected a number in [" + number_text(lo) + ", " +
                                            number_text(hi) + "], got " + number_text(x));
  }

  void text(const json& object, const std::string& pointer, const char* key,
            bool required = false) const {
    const json* v = find(object, key);
    if (!v) {
      if (required) fail(pointer_child(pointer, key), "missing required field");
      return;
    }
    if (!v->is_string()) fail(pointer_child(pointer, key), "expected a string, got " + type_of(*v));
  }

  static std::string type_of(const json& v) {
    if (v.is_object()) return "an object";
    if (v.is_array()) return "an array";
    if (v.is_string()) return "a string";
    if (v.is_boolean()) return "a boolean";
    if (v.is_null()) return "null";
    return "a number";
  }

  void node(const json& v, const std::string& p) const {
    text(v, p, "name");
    indices(v, p, "children", "nodes", false, false);
    numbers(v, p, "matrix", 16, -kMaxAssetMetres, kMaxAssetMetres);
    numbers(v, p, "translation", 3, -kMaxAssetMetres, kMaxAssetMetres);
    numbers(v, p, "rotation", 4, -1, 1);
    numbers(v, p, "scale", 3, -kMaxAssetMetres, kMaxAssetMetres);
    index(v, p, "mesh", "meshes");
    index(v, p, "skin", "skins");
  }

  void skin(const json& v, const std::string& p) const {
    indices(v, p, "joints", "nodes", true, true);
    index(v, p, "inverseBindMatrices", "accessors");
    index(v, p, "skeleton", "nodes");
  }

  void mesh(const json& v, const std::string& p) const {
    const json* prims = find(v, "primitives");
    const std::string pp = pointer_child(p, "primitives");
    if (!prims) fail(pp, "missing required field");
    if (!prims->is_array() || prims->empty()) fail(pp, "expected an array of primitives");
    for (std::size_t k = 0; k < prims->size(); ++k) {
      const json& prim = (*prims)[k];
      const std::string at = pointer_child(pp, k);
      if (!prim.is_object()) fail(at, "expected an object, got " + type_of(prim));
      const json* attributes = find(prim, "attributes");
      if (!attributes) fail(pointer_child(at, "attributes"), "missing required field");
      if (!attributes->is_object())
        fail(pointer_child(at, "attributes"), "expected an object, got " + type_of(*attributes));
      for (auto it = attributes->begin(); it != attributes->end(); ++it)
        index(*attributes, pointer_child(at, "attributes"), it.key().c_str(), "accessors");
      index(prim, at, "indices", "accessors");
      index(prim, at, "material", "materials");
      whole(prim, at, "mode", 0, 6, false);
    }
  }

  void accessor(const json& v, const std::string& p) const {
    index(v, p, "bufferView", "bufferViews");
    whole(v, p, "byteOffset", 0, double(kMaxAssetBytes), false);
    whole(v, p, "count", 1, double(kMaxAssetBytes), true);
    const json* c = find(v, "componentType");
    static const std::vector<int> kComponents = {5120, 5121, 5122, 5123, 5125, 5126};
    if (!c) fail(pointer_child(p, "componentType"), "missing required field");
    if (!c->is_number_integer() ||
        std::find(kComponents.begin(), kComponents.end(), c->get<int>()) == kComponents.end())
      fail(pointer_child(p, "componentType"),
           "expected one of 5120, 5121, 5122, 5123, 5125, 5126, got " + c->dump());
    text(v, p, "type", true);
    static const std::vector<std::string> kTypes = {"SCALAR", "VEC2", "VEC3", "VEC4",
                                                    "MAT2",   "MAT3", "MAT4"};
    const std::string type = find(v, "type")->get<std::string>();
    if (std::find(kTypes.begin(), kTypes.end(), type) == kTypes.end())
      fail(pointer_child(p, "type"), "unknown accessor type \"" + type + "\"");
    if (const json* n = find(v, "normalized"); n && !n->is_boolean())
      fail(pointer_child(p, "normalized"), "expected a boolean, got " + type_of(*n));
  }

  void buffer_view(const json& v, const std::string& p) const {
    index(v, p, "buffer", "buffers", true);
    whole(v, p, "byteOffset", 0, double(kMaxAssetBytes), false);
    whole(v, p, "byteLength", 1, double(kMaxAssetBytes), true);
    whole(v, p, "byteStride", 4, 252, false);
  }

  void material(const json& v, const std::string& p) const {
    text(v, p, "name");
    const json* pbr = find(v, "pbrMetallicRoughness");
    if (!pbr) return;
    const std::string at = pointer_child(p, "pbrMetallicRoughness");
    if (!pbr->is_object()) fail(at, "expected an object, got " + type_of(*pbr));
    numbers(*pbr, at, "baseColorFactor", 4, 0, 1);
    number_in(*pbr, at, "metallicFactor", 0, 1);
    number_in(*pbr, at, "roughnessFactor", 0, 1);
  }

  const std::string& file_;
  const json& root_;
  std::map<std::string, std::size_t> sizes_;
};

}  // namespace

void check_asset_json(const std::string& text, const std::string& file) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::exception& e) {
    std::string why = e.what();
    if (why.rfind("[json.exception.", 0) == 0) why = why.substr(why.find(']') + 2);
    throw AssetError(file, "", "not valid JSON: " + why);
  }
  JsonCheck(file, root).run();
}

}  // namespace liondance::cast::detail
