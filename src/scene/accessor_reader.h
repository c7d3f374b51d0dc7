// Reading glTF accessors into plain arrays after checking, ourselves, that every byte read lies
// inside its buffer view and buffer (tinygltf does not check accessors). Each reader accepts only
// the component types glTF allows for that use and names the accessor and its use on failure.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <tiny_gltf.h>

namespace isd::scene {

class AccessorReader {
 public:
  AccessorReader(const tinygltf::Model& model, const std::string& source) : model_(model), source_(source) {}

  // Number of elements, after validating the accessor's range; throws kBadScene.
  size_t count(int accessor, const std::string& use) const;
  // POSITION / NORMAL: float VEC3.
  std::vector<glm::vec3> readVec3(int accessor, const std::string& use) const;
  // TEXCOORD_0: float, or normalized unsigned byte/short, VEC2.
  std::vector<glm::vec2> readTexcoord(int accessor, const std::string& use) const;
  // Indices: unsigned byte/short/int SCALAR.
  std::vector<uint32_t> readIndices(int accessor, const std::string& use) const;

 private:
  struct Layout {
    const uint8_t* first = nullptr;  // first element
    size_t stride = 0;
    size_t count = 0;
    int component_type = 0;
  };
  Layout layout(int accessor, const std::string& use, int expected_type) const;
  [[noreturn]] void fail(const std::string& use, int accessor, const std::string& why) const;

  const tinygltf::Model& model_;
  const std::string& source_;
};

}  // namespace isd::scene
