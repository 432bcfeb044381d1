// The bounded import's wire format (exporter/src/rig_wire.h) on a hand-built
// rig: a round trip is exact, and a short or forged buffer is refused before
// anything is allocated for it.
#include "rig_wire.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "synthetic_rig.h"

namespace keyanim {
namespace {

std::vector<char> Encode(const Rig& rig, const std::vector<std::string>& warnings) {
  std::vector<char> bytes(rig_wire::EncodedSize(rig, warnings));
  rig_wire::EncodeRig(rig, warnings, bytes.data());
  return bytes;
}

TEST(RigWire, RoundTripIsExact) {
  const Rig rig = testing::SyntheticRig();
  const std::vector<char> bytes = Encode(rig, {"one warning", "two"});
  Rig back;
  std::vector<std::string> warnings{"kept"};
  ASSERT_TRUE(rig_wire::DecodeRig(bytes.data(), bytes.size(), "r.glb", &back, &warnings).ok());
  EXPECT_EQ(warnings, (std::vector<std::string>{"kept", "one warning", "two"}));
  EXPECT_EQ(back.skeleton.names, rig.skeleton.names);
  EXPECT_EQ(back.skeleton.parents, rig.skeleton.parents);
  ASSERT_EQ(back.meshes.size(), rig.meshes.size());
  EXPECT_EQ(back.meshes[0].positions, rig.meshes[0].positions);
  ASSERT_EQ(back.clips.size(), rig.clips.size());
  EXPECT_EQ(back.clips[1].name, rig.clips[1].name);
  // Encoding what was decoded gives the same bytes: nothing was lost.
  EXPECT_EQ(Encode(back, {"one warning", "two"}), bytes);
}

TEST(RigWire, EveryShortBufferIsRefused) {
  const std::vector<char> bytes = Encode(testing::SyntheticRig(), {"w"});
  for (size_t n = 0; n < bytes.size(); ++n) {
    Rig rig;
    const Status s = rig_wire::DecodeRig(bytes.data(), n, "r.glb", &rig, nullptr);
    ASSERT_FALSE(s.ok()) << n << " of " << bytes.size() << " bytes accepted";
    EXPECT_EQ(s.message(), "r.glb: the bounded import's result is malformed (" +
                               std::to_string(n) + " bytes)");
  }
}

TEST(RigWire, AForgedCountIsRefusedBeforeAllocation) {
  std::vector<char> bytes = Encode(testing::SyntheticRig(), {});
  // The first field is the source path's length: 2^63 bytes would throw
  // bad_alloc (or worse) if it were trusted.
  const uint64_t huge = uint64_t{1} << 63;
  std::memcpy(bytes.data(), &huge, sizeof(huge));
  Rig rig;
  const Status s = rig_wire::DecodeRig(bytes.data(), bytes.size(), "r.glb", &rig, nullptr);
  EXPECT_FALSE(s.ok());
  EXPECT_TRUE(rig.source_path.empty());
}

}  // namespace
}  // namespace keyanim
