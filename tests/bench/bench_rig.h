// The rig the rendering benchmarks draw: the shared data's horse when it is
// there (the figures docs/ quotes), else the bundled horse_breed, with its
// proxies. One place, so render_bench and render_compare_bench time the same rig.
#pragma once

#include <filesystem>
#include <string>

#include "keyanim/exporter/rig_import.h"
#include "keyanim/rig/build_pieces.h"
#include "test_data.h"

namespace keyanim::bench {

// Empty on success, else the error; *path is the rig file read.
inline std::string LoadBenchRig(Rig* rig, RigPieces* pieces, std::string* path) {
  *path = testing::DataPath("rigs/horse/horse.glb");
  if (testing::DataDir().empty() || !std::filesystem::exists(*path))
    *path = testing::AssetsDir() + "/rigs/horse_breed/horse_breed.glb";
  auto imported = ImportRig(*path);
  if (!imported.ok()) return imported.status().message();
  *rig = std::move(*imported);
  auto built = BuildRigPieces(*rig);
  if (!built.ok()) return built.status().message();
  *pieces = std::move(*built);
  return "";
}

}  // namespace keyanim::bench
