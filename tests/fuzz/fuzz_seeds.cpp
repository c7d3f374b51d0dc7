#include "fuzz/fuzz_seeds.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>
#include <nlohmann/json.hpp>
#include <stb_image_write.h>
#include <unistd.h>

#include "content/gltf_assembler.h"
#include "content/mesh_builder.h"
#include "fuzz/fuzz_table_params.h"
#include "io/exr_codec.h"
#include "sh_cli/coeffs_json.h"

namespace isd::fuzz {
namespace {

using nlohmann::json;
using Bytes = std::vector<uint8_t>;

Bytes smallSceneGlb() {
  content::GltfAssembler scene;
  const int mirror = scene.addMaterial("mirror", {0.9f, 0.9f, 0.9f}, 1.0f, 0.0f);
  const int mesh = scene.addMesh("sphere", content::makeUvSphere(3, 4), mirror);
  scene.addNode("sphere", mesh, {0.0f, 0.0f, 0.0f});
  scene.addNode("child", mesh, {1.0f, 0.5f, 0.0f}, glm::quat(0.7071f, 0.0f, 0.7071f, 0.0f), glm::vec3(0.5f));
  scene.addLookAtCamera("camera", {0.0f, 1.0f, 4.0f}, {0.0f, 0.0f, 0.0f}, 40.0f, 0.1f, 100.0f);
  return scene.packGlb();
}

// GLB = 12-byte header, then chunks of (uint32 length, uint32 type, data); JSON first, BIN second.
void splitGlb(const Bytes& glb, json& document, Bytes& binary) {
  uint32_t json_length = 0;
  std::memcpy(&json_length, glb.data() + 12, 4);
  document = json::parse(glb.begin() + 20, glb.begin() + 20 + json_length);
  const size_t bin_start = 20 + json_length;
  uint32_t bin_length = 0;
  std::memcpy(&bin_length, glb.data() + bin_start, 4);
  binary.assign(glb.begin() + bin_start + 8, glb.begin() + bin_start + 8 + bin_length);
}

Bytes joinGlb(const json& document, const Bytes& binary) {
  std::string text = document.dump();
  while (text.size() % 4) text += ' ';
  Bytes glb;
  auto put32 = [&](uint32_t value) {
    for (int i = 0; i < 4; ++i) glb.push_back(static_cast<uint8_t>(value >> (8 * i)));
  };
  put32(0x46546C67u);  // "glTF"
  put32(2);
  put32(static_cast<uint32_t>(12 + 8 + text.size() + 8 + binary.size()));
  put32(static_cast<uint32_t>(text.size()));
  put32(0x4E4F534Au);  // "JSON"
  glb.insert(glb.end(), text.begin(), text.end());
  put32(static_cast<uint32_t>(binary.size()));
  put32(0x004E4942u);  // "BIN\0"
  glb.insert(glb.end(), binary.begin(), binary.end());
  return glb;
}

std::string base64(const Bytes& bytes) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const uint32_t a = bytes[i], b = i + 1 < bytes.size() ? bytes[i + 1] : 0, c = i + 2 < bytes.size() ? bytes[i + 2] : 0;
    const uint32_t triple = (a << 16) | (b << 8) | c;
    out += alphabet[(triple >> 18) & 63];
    out += alphabet[(triple >> 12) & 63];
    out += i + 1 < bytes.size() ? alphabet[(triple >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? alphabet[triple & 63] : '=';
  }
  return out;
}

Bytes tinyPng() {
  const uint8_t rgba[2 * 2 * 4] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 128};
  Bytes png;
  stbi_write_png_to_func(
      [](void* context, void* data, int size) {
        auto* out = static_cast<Bytes*>(context);
        out->insert(out->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
      },
      &png, 2, 2, 4, rgba, 2 * 4);
  return png;
}

// The small scene with a base-colour texture (a 2x2 PNG as a data URI) on its material.
json withTexture(json document) {
  document["images"] = json::array({{{"uri", "data:image/png;base64," + base64(tinyPng())}}});
  document["textures"] = json::array({{{"source", 0}}});
  document["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
  return document;
}

Bytes textBytes(const std::string& text) { return Bytes(text.begin(), text.end()); }

Bytes readAndRemove(const std::filesystem::path& path) {
  Bytes bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  std::filesystem::remove(path);
  return bytes;
}

std::filesystem::path scratchPath(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("isd-fuzz-seed-" + std::to_string(::getpid()) + "-" + name);
}

// Half-float channels in another compression than the project's writer uses (ZIP, float).
Bytes halfExr(Imf::Compression compression, bool grey) {
  const int width = 8, height = 4;
  std::vector<half> values(width * height * 3);
  for (size_t i = 0; i < values.size(); ++i) values[i] = half(0.25f * static_cast<float>(i % 7));
  Imf::Header header(width, height);
  header.compression() = compression;
  const char* names[3] = {"R", "G", "B"};
  const int channels = grey ? 1 : 3;
  for (int c = 0; c < channels; ++c) header.channels().insert(grey ? "Y" : names[c], Imf::Channel(Imf::HALF));
  const std::filesystem::path path = scratchPath("half.exr");
  {
    Imf::OutputFile file(path.c_str(), header);
    Imf::FrameBuffer frame;
    for (int c = 0; c < channels; ++c)
      frame.insert(grey ? "Y" : names[c], Imf::Slice(Imf::HALF, reinterpret_cast<char*>(values.data() + c),
                                                     3 * sizeof(half), 3 * sizeof(half) * width));
    file.setFrameBuffer(frame);
    file.writePixels(height);
  }
  return readAndRemove(path);
}

Bytes projectExr() {
  ImageRGB image(8, 4);
  for (size_t i = 0; i < image.texels.size(); ++i) image.texels[i] = 0.1f * static_cast<float>(i % 11);
  const std::filesystem::path path = scratchPath("zip.exr");
  io::encodeExrFile(path, image);
  return readAndRemove(path);
}

// Radiance RGBE, 16 x 2: the first row run-length encoded (runs and literals), the second flat.
Bytes smallHdr(bool run_length) {
  const int width = 16, height = 2;
  std::string header = "#?RADIANCE\n# fuzz seed\nFORMAT=32-bit_rle_rgbe\nEXPOSURE=1.0\n\n-Y " +
                       std::to_string(height) + " +X " + std::to_string(width) + "\n";
  Bytes out = textBytes(header);
  for (int y = 0; y < height; ++y) {
    if (run_length) {
      out.insert(out.end(), {2, 2, 0, static_cast<uint8_t>(width)});
      for (int component = 0; component < 4; ++component) {
        out.insert(out.end(), {128 + 8, static_cast<uint8_t>(component == 3 ? 129 : 40 * component)});
        out.push_back(8);
        for (int x = 0; x < 8; ++x) out.push_back(static_cast<uint8_t>(component == 3 ? 128 + x : 17 * x));
      }
    } else {
      for (int x = 0; x < width; ++x) out.insert(out.end(), {static_cast<uint8_t>(x * 9), 100, 50, 130});
    }
  }
  return out;
}

Bytes shCoefficientsJson() {
  sh::ShCoefficientsRGB coefficients(2, sh::Window::kHann);
  for (size_t i = 0; i < coefficients.rgb.size(); ++i) coefficients.rgb[i] = {0.5 / (i + 1), -0.25 * i, 1e-3};
  return textBytes(sh_cli::coefficientsToJson(coefficients));
}

}  // namespace

std::vector<Seed> makeFuzzSeeds() {
  std::vector<Seed> seeds;
  const Bytes glb = smallSceneGlb();
  json document;
  Bytes binary;
  splitGlb(glb, document, binary);
  seeds.push_back({"glb", "small_scene.glb", glb});
  seeds.push_back({"glb", "small_scene_textured.glb", joinGlb(withTexture(document), binary)});

  json embedded = document;
  embedded["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64(binary);
  seeds.push_back({"gltf", "small_scene_data_uri.gltf", textBytes(embedded.dump(1))});
  seeds.push_back({"gltf", "small_scene_textured.gltf", textBytes(withTexture(embedded).dump(1))});
  json external = document;
  external["buffers"][0]["uri"] = "missing%20buffer.bin";  // resolves in the empty folder: kFileAccess
  seeds.push_back({"gltf", "small_scene_external_buffer.gltf", textBytes(external.dump(1))});

  seeds.push_back({"exr", "zip_float.exr", projectExr()});
  seeds.push_back({"exr", "piz_half.exr", halfExr(Imf::PIZ_COMPRESSION, false)});
  seeds.push_back({"exr", "dwab_half.exr", halfExr(Imf::DWAB_COMPRESSION, false)});
  seeds.push_back({"exr", "rle_half_grey.exr", halfExr(Imf::RLE_COMPRESSION, true)});
  seeds.push_back({"exr", "none_half.exr", halfExr(Imf::NO_COMPRESSION, false)});
  seeds.push_back({"hdr", "rle.hdr", smallHdr(true)});
  seeds.push_back({"hdr", "flat.hdr", smallHdr(false)});
  seeds.push_back({"sh_coeffs", "lmax2_hann.json", shCoefficientsJson()});
  seeds.push_back({"table_cache", "lmax2_2x2.bin", sh::serializeTable(sh::buildDecompositionTable(fuzzTableParams(), 1))});
  return seeds;
}

}  // namespace isd::fuzz
