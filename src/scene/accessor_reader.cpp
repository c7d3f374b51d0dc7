#include "scene/accessor_reader.h"

#include <cstring>

#include "core/error.h"

namespace isd::scene {
namespace {

size_t componentBytes(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

size_t componentsOf(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    default: return 0;
  }
}

const char* typeName(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    default: return "another type";
  }
}

template <typename T>
T loadUnaligned(const uint8_t* bytes) {
  T value;
  std::memcpy(&value, bytes, sizeof(T));  // buffer data need not be aligned for T
  return value;
}

}  // namespace

void AccessorReader::fail(const std::string& use, int accessor, const std::string& why) const {
  throw Error(ExitCode::kBadScene,
              "'" + source_ + "': " + use + " (accessor " + std::to_string(accessor) + ") " + why);
}

AccessorReader::Layout AccessorReader::layout(int index, const std::string& use, int expected_type) const {
  if (index < 0 || static_cast<size_t>(index) >= model_.accessors.size())
    fail(use, index, "does not exist (there are " + std::to_string(model_.accessors.size()) + " accessors)");
  const tinygltf::Accessor& accessor = model_.accessors[static_cast<size_t>(index)];
  if (accessor.sparse.isSparse) fail(use, index, "is sparse, which isd does not support");
  if (accessor.type != expected_type)
    fail(use, index, std::string("has the wrong type (expected ") + typeName(expected_type) + ")");
  const size_t component_bytes = componentBytes(accessor.componentType);
  if (component_bytes == 0) fail(use, index, "has an invalid componentType " + std::to_string(accessor.componentType));
  if (accessor.count == 0) fail(use, index, "has count 0");
  if (accessor.bufferView < 0 || static_cast<size_t>(accessor.bufferView) >= model_.bufferViews.size())
    fail(use, index, "has no valid bufferView");
  const tinygltf::BufferView& view = model_.bufferViews[static_cast<size_t>(accessor.bufferView)];
  if (view.buffer < 0 || static_cast<size_t>(view.buffer) >= model_.buffers.size())
    fail(use, index, "uses a bufferView with no valid buffer");
  const tinygltf::Buffer& buffer = model_.buffers[static_cast<size_t>(view.buffer)];

  const uint64_t element_bytes = component_bytes * componentsOf(accessor.type);
  const uint64_t stride = view.byteStride != 0 ? view.byteStride : element_bytes;
  if (stride < element_bytes || stride > 252) fail(use, index, "has a byteStride outside one element..252 bytes");
  // Compared by subtraction so that huge JSON values cannot overflow the sums.
  if (view.byteOffset > buffer.data.size() || view.byteLength > buffer.data.size() - view.byteOffset)
    fail(use, index, "uses bufferView " + std::to_string(accessor.bufferView) + ", which runs past the end of buffer " +
                         std::to_string(view.buffer) + " (" + std::to_string(buffer.data.size()) + " bytes)");
  // Every element takes at least one byte, so a larger count cannot fit; after this check
  // stride * count stays far below 2^64 (stride <= 252, byteLength <= 1 GiB).
  if (accessor.count > view.byteLength || accessor.byteOffset > view.byteLength)
    fail(use, index, "claims more data than bufferView " + std::to_string(accessor.bufferView) + " holds (out of range)");
  const uint64_t needed = uint64_t{accessor.byteOffset} + stride * (uint64_t{accessor.count} - 1) + element_bytes;
  if (needed > view.byteLength)
    fail(use, index, "needs " + std::to_string(needed) + " bytes of bufferView " +
                         std::to_string(accessor.bufferView) + ", which has only " + std::to_string(view.byteLength) +
                         " (out of range)");
  Layout result;
  result.first = buffer.data.data() + view.byteOffset + accessor.byteOffset;
  result.stride = static_cast<size_t>(stride);
  result.count = accessor.count;
  result.component_type = accessor.componentType;
  return result;
}

size_t AccessorReader::count(int accessor, const std::string& use) const {
  const int type = (accessor >= 0 && static_cast<size_t>(accessor) < model_.accessors.size())
                       ? model_.accessors[static_cast<size_t>(accessor)].type
                       : TINYGLTF_TYPE_SCALAR;
  return layout(accessor, use, type).count;
}

std::vector<glm::vec3> AccessorReader::readVec3(int accessor, const std::string& use) const {
  const Layout source = layout(accessor, use, TINYGLTF_TYPE_VEC3);
  if (source.component_type != TINYGLTF_COMPONENT_TYPE_FLOAT)
    fail(use, accessor, "is not float (quantized attributes need KHR_mesh_quantization, unsupported)");
  std::vector<glm::vec3> values(source.count);
  for (size_t i = 0; i < source.count; ++i) {
    const uint8_t* element = source.first + i * source.stride;
    values[i] = {loadUnaligned<float>(element), loadUnaligned<float>(element + 4), loadUnaligned<float>(element + 8)};
  }
  return values;
}

std::vector<glm::vec2> AccessorReader::readTexcoord(int accessor, const std::string& use) const {
  const Layout source = layout(accessor, use, TINYGLTF_TYPE_VEC2);
  const bool normalized = model_.accessors[static_cast<size_t>(accessor)].normalized;
  std::vector<glm::vec2> values(source.count);
  for (size_t i = 0; i < source.count; ++i) {
    const uint8_t* element = source.first + i * source.stride;
    switch (source.component_type) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT:
        values[i] = {loadUnaligned<float>(element), loadUnaligned<float>(element + 4)};
        break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        if (!normalized) fail(use, accessor, "is unsigned byte but not normalized");
        values[i] = glm::vec2(element[0], element[1]) / 255.0f;
        break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        if (!normalized) fail(use, accessor, "is unsigned short but not normalized");
        values[i] = glm::vec2(loadUnaligned<uint16_t>(element), loadUnaligned<uint16_t>(element + 2)) / 65535.0f;
        break;
      default:
        fail(use, accessor, "has a component type glTF does not allow for TEXCOORD_0");
    }
  }
  return values;
}

std::vector<uint32_t> AccessorReader::readIndices(int accessor, const std::string& use) const {
  const Layout source = layout(accessor, use, TINYGLTF_TYPE_SCALAR);
  std::vector<uint32_t> values(source.count);
  for (size_t i = 0; i < source.count; ++i) {
    const uint8_t* element = source.first + i * source.stride;
    switch (source.component_type) {
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: values[i] = element[0]; break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: values[i] = loadUnaligned<uint16_t>(element); break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: values[i] = loadUnaligned<uint32_t>(element); break;
      default: fail(use, accessor, "has a component type glTF does not allow for indices");
    }
  }
  return values;
}

}  // namespace isd::scene
