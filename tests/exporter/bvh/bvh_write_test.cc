// BVH writer: the channel values give back the clip's local rotations and
// translations, and Assimp's BVH importer reads the file.
#include "keyanim/exporter/bvh_write.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <assimp/Importer.hpp>
#include <sstream>

#include "synthetic_rig.h"

namespace keyanim {
namespace {

using testing::AxisAngleDeg;

Clip TestClip(const Skeleton& s) {
  Clip c;
  c.fps = 30;
  c.has_translation.assign(s.num_joints(), false);
  c.has_translation[4] = true;
  for (int f = 0; f < 5; ++f) {
    std::vector<Transform> t = s.rest_local;
    for (int j = 0; j < s.num_joints(); ++j)
      t[j].rotation = s.rest_local[j].rotation * AxisAngleDeg(40.0 * f, Eigen::Vector3d(1, 0.5, j));
    t[4].translation += Eigen::Vector3d(0, 0.01 * f, 0);
    c.frames.push_back(t);
  }
  return c;
}

TEST(Bvh, ChannelsGiveBackTheClip) {
  const Skeleton s = testing::SyntheticSkeleton();
  const Clip clip = TestClip(s);
  for (BvhRotationOrder order : {BvhRotationOrder::kZXY, BvhRotationOrder::kZYX}) {
    BvhWriteOptions o;
    o.order = order;
    o.precision = 12;
    Result<std::string> text = BvhText(s, clip, o);
    ASSERT_TRUE(text.ok()) << text.status().message();
    std::istringstream in(*text);
    std::string line;
    while (std::getline(in, line) && line.rfind("Frame Time", 0) != 0) {
    }
    // Depth-first order of the synthetic rig: root body neck head tail tail_tip.
    const int order_j[] = {0, 1, 2, 3, 4, 5};
    const Eigen::Vector3i ax =
        order == BvhRotationOrder::kZXY ? Eigen::Vector3i(2, 0, 1) : Eigen::Vector3i(2, 1, 0);
    for (int f = 0; f < 5; ++f) {
      ASSERT_TRUE(std::getline(in, line));
      std::istringstream row(line);
      for (int j : order_j) {
        if (j == 0 || j == 4) {
          Eigen::Vector3d t;
          row >> t.x() >> t.y() >> t.z();
          EXPECT_LT((t - clip.frames[f][j].translation).norm(), 1e-9);
        }
        double e[3];
        row >> e[0] >> e[1] >> e[2];
        Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
        for (int k = 0; k < 3; ++k)
          q = q * Eigen::AngleAxisd(e[k] * M_PI / 180, Eigen::Vector3d::Unit(ax[k]));
        EXPECT_LT(AngleBetweenDeg(q, clip.frames[f][j].rotation), 1e-5)
            << "frame " << f << " joint " << j;
      }
    }
  }
}

TEST(Bvh, AssimpReadsIt) {
  const Skeleton s = testing::SyntheticSkeleton();
  Result<std::string> text = BvhText(s, TestClip(s));
  ASSERT_TRUE(text.ok());
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFileFromMemory(text->data(), text->size(), 0, "bvh");
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  ASSERT_EQ(scene->mNumAnimations, 1u);
  EXPECT_EQ(scene->mAnimations[0]->mNumChannels, 6u);
  EXPECT_EQ(scene->mAnimations[0]->mChannels[0]->mNumRotationKeys, 5u);
  EXPECT_NE(scene->mRootNode->FindNode("tail_tip"), nullptr);
}

TEST(Bvh, BadClipIsAnError) {
  const Skeleton s = testing::SyntheticSkeleton();
  Clip c;
  EXPECT_FALSE(BvhText(s, c).ok());
}

}  // namespace
}  // namespace keyanim
