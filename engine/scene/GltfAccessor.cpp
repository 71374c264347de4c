#include "scene/GltfAccessor.hpp"

#include "util/Errors.hpp"

#include <tiny_gltf.h>
#include <algorithm>
#include <cstring>

namespace illum {

namespace {

int componentBytes(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

// Reads component `type` at `p` as a double; normalized integers map to [0,1] or [-1,1] (glTF
// 3.11).
double readComponent(const unsigned char* p, int type, bool normalized) {
  auto get = [&](auto value, double scale) {
    std::memcpy(&value, p, sizeof value);
    return normalized ? std::max(static_cast<double>(value) / scale, -1.0)
                      : static_cast<double>(value);
  };
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return get(std::int8_t{}, 127.0);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return get(std::uint8_t{}, 255.0);
    case TINYGLTF_COMPONENT_TYPE_SHORT: return get(std::int16_t{}, 32767.0);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return get(std::uint16_t{}, 65535.0);
    case TINYGLTF_COMPONENT_TYPE_INT: return get(std::int32_t{}, 2147483647.0);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return get(std::uint32_t{}, 4294967295.0);
    default: {
      float f;
      std::memcpy(&f, p, sizeof f);
      return f;
    }
  }
}

struct View {
  const unsigned char* data;
  std::size_t stride;
};

// Checks that `count` elements of `elementBytes` fit in the buffer view at `offset`; returns where
// they start.
View checkedView(const tinygltf::Model& model, int viewIndex, std::size_t offset, std::size_t count,
                 std::size_t elementBytes, const std::string& what) {
  if (viewIndex < 0 || viewIndex >= static_cast<int>(model.bufferViews.size()))
    throw Error(what + " refers to bufferView " + std::to_string(viewIndex) +
                ", which does not exist");
  const auto& view = model.bufferViews[viewIndex];
  if (view.buffer < 0 || view.buffer >= static_cast<int>(model.buffers.size()))
    throw Error(what + ": bufferView " + std::to_string(viewIndex) + " refers to a missing buffer");
  const auto& buffer = model.buffers[view.buffer].data;
  const std::size_t stride = view.byteStride ? view.byteStride : elementBytes;
  if (stride < elementBytes) throw Error(what + ": byteStride is smaller than one element");
  if (view.byteOffset > buffer.size() || view.byteLength > buffer.size() - view.byteOffset)
    throw Error(what + ": bufferView " + std::to_string(viewIndex) +
                " runs past the end of its buffer (" + std::to_string(buffer.size()) + " bytes)");
  if (count > 0) {
    // (count - 1) * stride + elementBytes <= byteLength - offset, written so nothing overflows.
    if (offset > view.byteLength || elementBytes > view.byteLength - offset ||
        (count - 1) > (view.byteLength - offset - elementBytes) / stride)
      throw Error(what + ": " + std::to_string(count) + " elements do not fit in bufferView " +
                  std::to_string(viewIndex) + " (" + std::to_string(view.byteLength) + " bytes)");
  }
  return {buffer.data() + view.byteOffset + offset, stride};
}

std::vector<double> readAccessor(const tinygltf::Model& model, int index, int components) {
  const std::string what = "accessor " + std::to_string(index);
  if (index < 0 || index >= static_cast<int>(model.accessors.size()))
    throw Error(what + " does not exist");
  const auto& a = model.accessors[index];
  const int bytes = componentBytes(a.componentType);
  if (bytes == 0)
    throw Error(what + ": unsupported componentType " + std::to_string(a.componentType));
  const int have = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
  if (have != components)
    throw Error(what + ": expected " + std::to_string(components) + " components, has " +
                std::to_string(have));
  if (a.count > (std::size_t{1} << 28))
    throw Error(what + ": count " + std::to_string(a.count) + " is absurd");

  std::vector<double> out(a.count * components, 0.0);  // no bufferView: zeros (glTF 3.6.2.3)
  const std::size_t elementBytes = static_cast<std::size_t>(bytes) * components;
  if (a.bufferView >= 0) {
    const View v = checkedView(model, a.bufferView, a.byteOffset, a.count, elementBytes, what);
    for (std::size_t i = 0; i < a.count; ++i)
      for (int c = 0; c < components; ++c)
        out[i * components + c] =
            readComponent(v.data + i * v.stride + c * bytes, a.componentType, a.normalized);
  }
  if (a.sparse.isSparse) {
    const auto& s = a.sparse;
    const int ib = componentBytes(s.indices.componentType);
    if (ib == 0 || s.count < 0 || static_cast<std::size_t>(s.count) > a.count)
      throw Error(what + ": malformed sparse block");
    const View iv = checkedView(model, s.indices.bufferView, s.indices.byteOffset, s.count, ib,
                                what + " sparse indices");
    const View vv = checkedView(model, s.values.bufferView, s.values.byteOffset, s.count,
                                elementBytes, what + " sparse values");
    for (int k = 0; k < s.count; ++k) {
      const auto target =
          static_cast<std::size_t>(readComponent(iv.data + k * ib, s.indices.componentType, false));
      if (target >= a.count) throw Error(what + ": sparse index out of range");
      for (int c = 0; c < components; ++c)
        out[target * components + c] =
            readComponent(vv.data + k * elementBytes + c * bytes, a.componentType, a.normalized);
    }
  }
  return out;
}

}  // namespace

std::vector<float> readFloats(const tinygltf::Model& model, int accessor, int components) {
  const auto values = readAccessor(model, accessor, components);
  return {values.begin(), values.end()};
}

std::vector<std::uint32_t> readIndices(const tinygltf::Model& model, int accessor) {
  if (accessor >= 0 && accessor < static_cast<int>(model.accessors.size())) {
    const int type = model.accessors[accessor].componentType;
    if (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
      throw Error("accessor " + std::to_string(accessor) + ": indices must be unsigned integers");
    if (model.accessors[accessor].normalized)
      throw Error("accessor " + std::to_string(accessor) + ": indices cannot be normalized");
  }
  const auto values = readAccessor(model, accessor, 1);
  std::vector<std::uint32_t> out(values.size());
  std::transform(values.begin(), values.end(), out.begin(),
                 [](double v) { return static_cast<std::uint32_t>(v); });
  return out;
}

}  // namespace illum
