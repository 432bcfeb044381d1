// Structural check of a binary glTF container (glTF 2.0 spec, "GLB File Format
// Specification"). Hand-written because it is 12 + 8 * chunks bytes of header:
// tinygltf would also parse the whole file, and Assimp 5.2.5 must not see a
// truncated file at all (it either reads past the buffer or accepts a partial
// mesh silently).
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "assimp_internal.h"

namespace keyanim::assimp_internal {
namespace {

uint32_t ReadU32(const char* bytes) {
  uint32_t v = 0;
  std::memcpy(&v, bytes, sizeof(v));  // glb is little-endian, as is x86/arm
  return v;
}

std::string Bytes(uint64_t n) { return std::to_string(n) + " bytes"; }

// `n` bytes at `offset` of `in` into *out (false: a read error).
bool ReadAt(std::ifstream& in, uint64_t offset, size_t n, char* out) {
  in.seekg(static_cast<std::streamoff>(offset));
  in.read(out, static_cast<std::streamsize>(n));
  return static_cast<size_t>(in.gcount()) == n;
}

// The JSON chunk's document with only its top-level "buffers" kept: the rest
// is parsed (so its syntax is checked) but not stored. Discarded: no parse.
nlohmann::json ParseBuffers(const std::string& json) {
  const nlohmann::json::parser_callback_t only_buffers =
      [](int depth, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
        return !(depth == 1 && event == nlohmann::json::parse_event_t::key && parsed != "buffers");
      };
  return nlohmann::json::parse(json, only_buffers, false);
}

// The first buffer (the BIN chunk, no "uri") declares no more than the BIN
// chunk holds.
Status CheckFirstBuffer(const std::string& path, const nlohmann::json& doc, uint64_t bin_length) {
  // find(), never a const operator[] on a missing key: that only asserts, and
  // a release build reads past the map (a corrupt file's "buffers": [{}]).
  const auto buffers = doc.is_object() ? doc.find("buffers") : doc.end();
  if (buffers == doc.end() || !buffers->is_array() || buffers->empty()) return Status::Ok();
  const nlohmann::json& first = buffers->front();
  if (!first.is_object() || first.contains("uri")) return Status::Ok();
  const auto length = first.find("byteLength");
  if (length != first.end()) {
    const nlohmann::json& len = *length;
    if (len.is_number_unsigned() && len.get<uint64_t>() > bin_length)
      return DataLoss(path + ": truncated glb: buffer 0 declares " + Bytes(len.get<uint64_t>()) +
                      ", the BIN chunk holds " + Bytes(bin_length));
  }
  return Status::Ok();
}

}  // namespace

// Reads the header, the chunk headers and the JSON chunk only: the BIN
// chunk's bytes are Assimp's to read.
Status ValidateGlbContainer(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return IoError(path + ": cannot open for reading");
  const uint64_t size = static_cast<uint64_t>(std::max<std::streamoff>(in.tellg(), 0));
  char header[12];
  if (size < 12)
    return DataLoss(path + ": truncated glb: " + Bytes(size) + ", the header alone is 12 bytes");
  if (!ReadAt(in, 0, sizeof(header), header)) return IoError(path + ": cannot read");
  if (std::memcmp(header, "glTF", 4) != 0) return DataLoss(path + ": not a glb (bad magic)");
  const uint32_t version = ReadU32(header + 4);
  if (version != 2)
    return DataLoss(path + ": glb version " + std::to_string(version) + " (only 2 is supported)");
  const uint64_t declared = ReadU32(header + 8);
  if (declared > size)
    return DataLoss(path + ": truncated glb: file is " + Bytes(size) + ", its header declares " +
                    Bytes(declared));
  if (declared < size)
    return DataLoss(path + ": corrupt glb: header declares " + Bytes(declared) +
                    " but the file has " + Bytes(size));
  uint64_t offset = 12;
  int chunk = 0;
  uint64_t bin_length = 0;
  nlohmann::json doc;
  while (offset < size) {
    if (offset + 8 > size)
      return DataLoss(path + ": truncated glb: chunk " + std::to_string(chunk) +
                      " header at byte " + std::to_string(offset) + " runs past the end (" +
                      Bytes(size) + ")");
    char chunk_header[8];
    if (!ReadAt(in, offset, sizeof(chunk_header), chunk_header))
      return IoError(path + ": cannot read");
    const uint64_t length = ReadU32(chunk_header);
    const uint32_t type = ReadU32(chunk_header + 4);
    if (offset + 8 + length > size)
      return DataLoss(path + ": truncated glb: chunk " + std::to_string(chunk) + " declares " +
                      Bytes(length) + " at byte " + std::to_string(offset + 8) +
                      " but the file has " + Bytes(size));
    if (chunk == 0) {
      if (type != 0x4E4F534Au)  // "JSON"
        return DataLoss(path + ": corrupt glb: first chunk is not JSON");
      std::string json(length, '\0');  // within the file: checked above
      if (!ReadAt(in, offset + 8, length, json.data())) return IoError(path + ": cannot read");
      doc = ParseBuffers(json);
      if (doc.is_discarded())
        return DataLoss(path + ": corrupt glb: the JSON chunk (" + Bytes(length) +
                        ") does not parse");
    } else if (type == 0x004E4942u) {  // "BIN\0"
      bin_length = length;
    }
    offset += 8 + length;
    ++chunk;
  }
  if (chunk == 0) return DataLoss(path + ": truncated glb: no JSON chunk");
  return CheckFirstBuffer(path, doc, bin_length);
}

}  // namespace keyanim::assimp_internal
