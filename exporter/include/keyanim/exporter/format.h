// Recognising rig files by content, so a renamed or broken file gets a precise
// message before Assimp sees it.
#pragma once

#include <string>

#include "keyanim/base/status.h"

namespace keyanim {

enum class RigFormat { kGlb, kGltf, kFbxBinary, kFbxAscii, kCollada, kUnknown };

const char* RigFormatName(RigFormat format);  // "glb", "gltf", "fbx", "fbx-ascii", "collada"

// Looks at the first bytes (magic numbers) of `path`, then at the extension.
// NotFound when the file does not exist, DataLoss when it is empty.
Result<RigFormat> DetectRigFormat(const std::string& path);

}  // namespace keyanim
