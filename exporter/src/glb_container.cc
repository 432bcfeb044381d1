// Structural check of a binary glTF container (glTF 2.0 spec, "GLB File Format
// Specification"). Hand-written because it is 12 + 8 * chunks bytes of header:
// tinygltf would also parse the whole file, and Assimp 5.2.5 must not see a
// truncated file at all (it either reads past the buffer or accepts a partial
// mesh silently).
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "assimp_internal.h"

namespace keyanim::assimp_internal {
namespace {

uint32_t ReadU32(const std::vector<char>& bytes, size_t offset) {
  uint32_t v = 0;
  std::memcpy(&v, bytes.data() + offset, sizeof(v));  // glb is little-endian, as is x86/arm
  return v;
}

std::string Bytes(uint64_t n) { return std::to_string(n) + " bytes"; }

}  // namespace

Status ValidateGlbContainer(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return IoError(path + ": cannot open for reading");
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const uint64_t size = bytes.size();
  if (size < 12)
    return DataLoss(path + ": truncated glb: " + Bytes(size) + ", the header alone is 12 bytes");
  if (std::memcmp(bytes.data(), "glTF", 4) != 0) return DataLoss(path + ": not a glb (bad magic)");
  const uint32_t version = ReadU32(bytes, 4);
  if (version != 2)
    return DataLoss(path + ": glb version " + std::to_string(version) + " (only 2 is supported)");
  const uint64_t declared = ReadU32(bytes, 8);
  if (declared > size)
    return DataLoss(path + ": truncated glb: file is " + Bytes(size) + ", its header declares " +
                    Bytes(declared));
  if (declared < size)
    return DataLoss(path + ": corrupt glb: header declares " + Bytes(declared) +
                    " but the file has " + Bytes(size));
  uint64_t offset = 12;
  int chunk = 0;
  uint64_t bin_length = 0;
  while (offset < size) {
    if (offset + 8 > size)
      return DataLoss(path + ": truncated glb: chunk " + std::to_string(chunk) +
                      " header at byte " + std::to_string(offset) + " runs past the end (" +
                      Bytes(size) + ")");
    const uint64_t length = ReadU32(bytes, offset);
    const uint32_t type = ReadU32(bytes, offset + 4);
    if (offset + 8 + length > size)
      return DataLoss(path + ": truncated glb: chunk " + std::to_string(chunk) + " declares " +
                      Bytes(length) + " at byte " + std::to_string(offset + 8) +
                      " but the file has " + Bytes(size));
    if (chunk == 0) {
      if (type != 0x4E4F534Au)  // "JSON"
        return DataLoss(path + ": corrupt glb: first chunk is not JSON");
      const char* begin = bytes.data() + offset + 8;
      if (!nlohmann::json::accept(begin, begin + length))
        return DataLoss(path + ": corrupt glb: the JSON chunk (" + Bytes(length) +
                        ") does not parse");
    } else if (type == 0x004E4942u) {  // "BIN\0"
      bin_length = length;
    }
    offset += 8 + length;
    ++chunk;
  }
  if (chunk == 0) return DataLoss(path + ": truncated glb: no JSON chunk");
  // The JSON's first buffer (the BIN chunk) must fit in the chunk.
  const char* begin = bytes.data() + 20;
  const nlohmann::json doc =
      nlohmann::json::parse(begin, begin + ReadU32(bytes, 12), nullptr, false);
  if (doc.is_object() && doc.contains("buffers") && doc["buffers"].is_array() &&
      !doc["buffers"].empty() && !doc["buffers"][0].contains("uri")) {
    const auto& len = doc["buffers"][0]["byteLength"];
    if (len.is_number_unsigned() && len.get<uint64_t>() > bin_length)
      return DataLoss(path + ": truncated glb: buffer 0 declares " + Bytes(len.get<uint64_t>()) +
                      ", the BIN chunk holds " + Bytes(bin_length));
  }
  return Status::Ok();
}

}  // namespace keyanim::assimp_internal
