#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <set>
#include <span>
#include <utility>

#include "render/gltf_loader.h"
#include "render/limits.h"

// glTF geometry: accessors (any component type, normalised, sparse) and mesh primitives.
namespace liondance::render::gltf {

// Any accessor as floats, `components` per element (normalised integers map to [0,1]/[-1,1]).
std::vector<float> Loader::read_accessor(int index, int components) const {
  if (index < 0 || size_t(index) >= model_.accessors.size())
    fail("accessor " + std::to_string(index) + " does not exist");
  const tinygltf::Accessor& a = model_.accessors[size_t(index)];
  const int have = tinygltf::GetNumComponentsInType(uint32_t(a.type));
  const int size = tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType));
  if (have != components || size <= 0)
    fail("accessor " + std::to_string(index) + " has " + std::to_string(have) +
         " components, expected " + std::to_string(components));
  // Counts and strides come from the file: bound them before any arithmetic or allocation
  if (a.count > (size_t(1) << 28))
    fail("accessor " + std::to_string(index) + " has an implausible count");
  std::vector<float> out(a.count * size_t(components), 0.0f);

  auto convert = [&](const unsigned char* p) -> float {
    switch (a.componentType) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float f;
        std::memcpy(&f, p, 4);
        return f;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return a.normalized ? float(*p) / 255.0f : *p;
      case TINYGLTF_COMPONENT_TYPE_BYTE: {
        float v = float(int8_t(*p));
        return a.normalized ? std::max(v / 127.0f, -1.0f) : v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t v;
        std::memcpy(&v, p, 2);
        return a.normalized ? float(v) / 65535.0f : float(v);
      }
      case TINYGLTF_COMPONENT_TYPE_SHORT: {
        int16_t v;
        std::memcpy(&v, p, 2);
        return a.normalized ? std::max(float(v) / 32767.0f, -1.0f) : float(v);
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        uint32_t v;
        std::memcpy(&v, p, 4);
        return float(v);
      }
      default:
        fail("accessor " + std::to_string(index) + " has an unknown component type");
    }
  };
  // The bytes of `count` elements from a buffer view, bounds-checked
  auto view_bytes = [&](int view, size_t offset, size_t stride, size_t count, size_t element) {
    if (view < 0 || size_t(view) >= model_.bufferViews.size())
      fail("accessor " + std::to_string(index) + " names a missing buffer view");
    const tinygltf::BufferView& bv = model_.bufferViews[size_t(view)];
    if (bv.buffer < 0 || size_t(bv.buffer) >= model_.buffers.size())
      fail("buffer view " + std::to_string(view) + " names a missing buffer");
    const std::vector<unsigned char>& data = model_.buffers[size_t(bv.buffer)].data;
    if (stride > 256 || count > data.size() || bv.byteOffset > data.size() || offset > data.size())
      fail("accessor " + std::to_string(index) + " reads past the end of its buffer");
    size_t begin = bv.byteOffset + offset;
    size_t end = count == 0 ? begin : begin + (count - 1) * stride + element;
    if (end > data.size() || end > bv.byteOffset + bv.byteLength)
      fail("accessor " + std::to_string(index) + " reads past the end of its buffer");
    return data.data() + begin;
  };

  const size_t element = size_t(size) * size_t(components);
  if (a.bufferView >= 0) {
    if (size_t(a.bufferView) >= model_.bufferViews.size())
      fail("accessor " + std::to_string(index) + " names a missing buffer view");
    const tinygltf::BufferView& bv = model_.bufferViews[size_t(a.bufferView)];
    size_t stride = bv.byteStride ? bv.byteStride : element;
    const unsigned char* base = view_bytes(a.bufferView, a.byteOffset, stride, a.count, element);
    for (size_t i = 0; i < a.count; ++i)
      for (int c = 0; c < components; ++c)
        out[i * size_t(components) + size_t(c)] = convert(base + i * stride + size_t(c * size));
  }
  if (a.sparse.isSparse) {
    // Sparse substitution: indices and values of the elements that differ
    const size_t n = size_t(a.sparse.count);
    const int index_size =
        tinygltf::GetComponentSizeInBytes(uint32_t(a.sparse.indices.componentType));
    if (index_size <= 0) fail("accessor " + std::to_string(index) + " has bad sparse indices");
    const unsigned char* idx =
        view_bytes(a.sparse.indices.bufferView, size_t(a.sparse.indices.byteOffset),
                   size_t(index_size), n, size_t(index_size));
    const unsigned char* val = view_bytes(a.sparse.values.bufferView,
                                          size_t(a.sparse.values.byteOffset), element, n, element);
    for (size_t k = 0; k < n; ++k) {
      uint32_t target = 0;
      if (index_size == 1) target = idx[k];
      if (index_size == 2) {
        uint16_t v;
        std::memcpy(&v, idx + 2 * k, 2);
        target = v;
      }
      if (index_size == 4) std::memcpy(&target, idx + 4 * k, 4);
      if (target >= a.count)
        fail("accessor " + std::to_string(index) + " sparse index out of range");
      for (int c = 0; c < components; ++c)
        out[target * size_t(components) + size_t(c)] =
            convert(val + k * element + size_t(c * size));
    }
  }
  return out;
}

std::vector<uint32_t> Loader::read_indices(int index) const {
  if (index < 0 || size_t(index) >= model_.accessors.size())
    fail("index accessor " + std::to_string(index) + " does not exist");
  const tinygltf::Accessor& a = model_.accessors[size_t(index)];
  if (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
      a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    fail("index accessor " + std::to_string(index) + " is not an unsigned integer type");
  if (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT || a.sparse.isSparse ||
      a.bufferView < 0) {
    std::vector<float> f = read_accessor(index, 1);
    return std::vector<uint32_t>(f.begin(), f.end());
  }
  // 32-bit indices do not survive a trip through float beyond 2^24: copy them as they are
  // (read_accessor has checked the bounds)
  read_accessor(index, 1);
  const tinygltf::BufferView& bv = model_.bufferViews.at(size_t(a.bufferView));
  const std::vector<unsigned char>& data = model_.buffers.at(size_t(bv.buffer)).data;
  size_t stride = bv.byteStride ? bv.byteStride : 4;
  size_t begin = bv.byteOffset + a.byteOffset;
  std::vector<uint32_t> out(a.count);
  for (size_t i = 0; i < a.count; ++i)
    std::memcpy(&out[i], data.data() + begin + i * stride, 4);
  return out;
}

void Loader::add_primitive(const tinygltf::Primitive& p, const std::string& name,
                           const Mat4& transform, std::vector<Mesh>& out) {
  if (p.mode != TINYGLTF_MODE_TRIANGLES && p.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
      p.mode != TINYGLTF_MODE_TRIANGLE_FAN) {
    warn(name + ": points and lines are not rendered");
    return;
  }
  auto attribute = [&](const char* key) {
    auto it = p.attributes.find(key);
    return it == p.attributes.end() ? -1 : it->second;
  };
  const int position = attribute("POSITION");
  if (position < 0) fail(name + " has no POSITION");
  Mesh mesh;
  mesh.name = name;
  mesh.transform = transform;
  if (p.material >= 0) {
    if (size_t(p.material) >= material_names_.size())
      fail(name + " names material " + std::to_string(p.material) + ", which does not exist");
    mesh.material = material_names_[size_t(p.material)];
  }
  std::vector<float> v = read_accessor(position, 3);
  // The glTF validator's ACCESSOR_INVALID_FLOAT: a vertex nowhere has no place in a scene.
  for (size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      fail(name + ": POSITION (accessor " + std::to_string(position) + ") of vertex " +
           std::to_string(i / 3) + " is not finite");
  std::vector<Vec3>& points = mesh.positions.emplace_back(v.size() / 3);
  for (size_t i = 0; i < points.size(); ++i)
    points[i] = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
  if (int normal = attribute("NORMAL"); normal >= 0) {
    std::vector<float> n = read_accessor(normal, 3);
    if (n.size() != v.size()) fail(name + ": NORMAL and POSITION counts differ");
    for (size_t i = 0; i < n.size(); ++i)
      if (!std::isfinite(n[i]))
        fail(name + ": NORMAL (accessor " + std::to_string(normal) + ") of vertex " +
             std::to_string(i / 3) + " is not finite");
    std::vector<Vec3>& normals = mesh.normals.emplace_back(n.size() / 3);
    for (size_t i = 0; i < normals.size(); ++i)
      normals[i] = {n[3 * i], n[3 * i + 1], n[3 * i + 2]};
  }
  if (int uv = attribute("TEXCOORD_0"); uv >= 0) {
    std::vector<float> t = read_accessor(uv, 2);
    if (t.size() / 2 != points.size()) fail(name + ": TEXCOORD_0 and POSITION counts differ");
    for (size_t i = 0; i < t.size(); ++i)
      if (!std::isfinite(t[i]))
        fail(name + ": TEXCOORD_0 (accessor " + std::to_string(uv) + ") of vertex " +
             std::to_string(i / 2) + " is not finite");
    mesh.uvs.resize(points.size());
    for (size_t i = 0; i < mesh.uvs.size(); ++i)
      mesh.uvs[i] = {t[2 * i], t[2 * i + 1]};
  }
  std::vector<uint32_t> order;
  if (p.indices >= 0) {
    order = read_indices(p.indices);
  } else {
    order.resize(points.size());
    for (size_t i = 0; i < order.size(); ++i)
      order[i] = uint32_t(i);
  }
  for (uint32_t i : order)
    if (i >= points.size()) fail(name + ": index " + std::to_string(i) + " out of range");
  // Strips and fans become triangle lists (winding kept)
  if (p.mode == TINYGLTF_MODE_TRIANGLES) {
    order.resize(order.size() / 3 * 3);
    mesh.indices = std::move(order);
  } else {
    for (size_t i = 2; i < order.size(); ++i) {
      if (p.mode == TINYGLTF_MODE_TRIANGLE_FAN)
        mesh.indices.insert(mesh.indices.end(), {order[0], order[i - 1], order[i]});
      else if (i % 2 == 0)
        mesh.indices.insert(mesh.indices.end(), {order[i - 2], order[i - 1], order[i]});
      else
        mesh.indices.insert(mesh.indices.end(), {order[i - 1], order[i - 2], order[i]});
    }
  }
  if (!p.targets.empty()) warn(name + ": morph targets ignored (rest shape rendered)");
  if (mesh.indices.empty()) return;
  out.push_back(std::move(mesh));
}

}  // namespace liondance::render::gltf
