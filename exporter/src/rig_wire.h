// Internal to keyanim_exporter: a Rig and its import warnings as bytes, so the
// bounded import's child (import_watchdog.cc) can hand its result to the
// parent instead of the parent parsing the file a second time.
// The encoding is the process's own memory layout of each number (native
// endianness, IEEE doubles, 32-bit ints), for a reader of the same build: it
// is never written to a file. Decoding restores every value bit for bit.
#pragma once

#include <string>
#include <vector>

#include "keyanim/base/status.h"
#include "keyanim/rig/rig.h"

namespace keyanim::rig_wire {

// The bytes EncodeRig writes for `rig` and `warnings`.
size_t EncodedSize(const Rig& rig, const std::vector<std::string>& warnings);
// Writes exactly EncodedSize(rig, warnings) bytes at `out`.
void EncodeRig(const Rig& rig, const std::vector<std::string>& warnings, char* out);

// Reads what EncodeRig wrote (`size` bytes at `data`) into *rig and appends
// the warnings to *warnings (may be null). Every count is checked against the
// bytes left before anything is allocated; a short or malformed buffer is
// Internal naming `path`.
Status DecodeRig(const char* data, size_t size, const std::string& path, Rig* rig,
                 std::vector<std::string>* warnings);

}  // namespace keyanim::rig_wire
