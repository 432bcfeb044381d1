// The video module's loader: the real module loads and answers through the
// forwarders; a missing file, a file that is not a shared library and a
// library without the entry point are refused with a message naming them.
#include "video_module/module_loader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "keyanim/video/image.h"
#include "keyanim/video/video_module.h"

namespace keyanim::internal {
namespace {

namespace fs = std::filesystem;

const std::string kClip = std::string(KEYANIM_TEST_ASSETS_DIR) + "/clips/horse_breed_gallop_plate";

std::string TmpDir() {
  const std::string dir = KEYANIM_TEST_TMP_DIR;
  fs::create_directories(dir);
  return dir;
}

TEST(VideoModuleLoader, LoadsTheBuiltModuleAndReadsThroughIt) {
  Result<const VideoModuleApi*> api = OpenVideoModule(KEYANIM_VIDEO_MODULE_BUILD_PATH);
  ASSERT_TRUE(api.ok()) << api.status().message();
  EXPECT_EQ((*api)->version, kVideoModuleApiVersion);
  EXPECT_EQ((*api)->size, sizeof(VideoModuleApi));
  // The bundled clip's frames are 320 x 180 (its clip.json); its exact mask
  // is 0/255 and holds the animal.
  Result<Image> mask = (*api)->read_image(kClip + "/masks/0000.png", 1);
  ASSERT_TRUE(mask.ok()) << mask.status().message();
  EXPECT_EQ(mask->width, 320);
  EXPECT_EQ(mask->height, 180);
  int on = 0;
  for (uint8_t v : mask->data) {
    EXPECT_TRUE(v == 0 || v == 255);
    on += v == 255;
  }
  EXPECT_GT(on, 1000);
}

TEST(VideoModuleLoader, ForwardersLoadTheModuleOnce) {
  // Found beside the test or in the build tree, unless the environment says.
  if (std::getenv("KEYANIM_VIDEO_MODULE") != nullptr)
    GTEST_SKIP() << "KEYANIM_VIDEO_MODULE is set: the search order is not under test";
  Result<Image> bg = ReadImage(kClip + "/background.png", 3);
  ASSERT_TRUE(bg.ok()) << bg.status().message();
  EXPECT_EQ(bg->channels, 3);
  EXPECT_EQ(bg->width, 320);
  Result<const VideoModuleApi*> first = VideoModule();
  ASSERT_TRUE(first.ok()) << first.status().message();
  Result<std::string> path = LoadVideoModule();
  ASSERT_TRUE(path.ok()) << path.status().message();
  EXPECT_EQ(fs::path(*path).filename(), "libkeyanim_video.so");
  EXPECT_EQ(*path, LoadedVideoModulePath());
  // Loaded once: every later call answers with the same table.
  Result<const VideoModuleApi*> again = VideoModule();
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(*again, *first);
}

TEST(VideoModuleLoader, ARelativePathIsOpenedAsAFile) {
  // A bare file name must not send dlopen searching the library path.
  const fs::path module = KEYANIM_VIDEO_MODULE_BUILD_PATH;
  const fs::path cwd = fs::current_path();
  fs::current_path(module.parent_path());
  Result<const VideoModuleApi*> api = OpenVideoModule(module.filename().string());
  fs::current_path(cwd);
  ASSERT_TRUE(api.ok()) << api.status().message();
  EXPECT_EQ((*api)->version, kVideoModuleApiVersion);
}

TEST(VideoModuleLoader, RefusesAMissingFile) {
  const std::string path = TmpDir() + "/absent/libkeyanim_video.so";
  Result<const VideoModuleApi*> api = OpenVideoModule(path);
  ASSERT_FALSE(api.ok());
  EXPECT_EQ(api.status().code(), StatusCode::kFailedPrecondition);
  EXPECT_EQ(api.status().message(), "the video module " + path + " is missing");
}

TEST(VideoModuleLoader, RefusesAFileThatIsNotALibrary) {
  const std::string path = TmpDir() + "/garbage.so";
  std::ofstream(path) << "not an ELF file, just text\n";
  Result<const VideoModuleApi*> api = OpenVideoModule(path);
  ASSERT_FALSE(api.ok());
  EXPECT_EQ(api.status().message().rfind("the video module " + path + " cannot be loaded: ", 0), 0u)
      << api.status().message();
}

TEST(VideoModuleLoader, RefusesALibraryWithoutTheEntryPoint) {
  // libdl's own library is a shared object any Linux has, and is no module.
  const char* candidates[] = {"/lib/x86_64-linux-gnu/libdl.so.2", "/lib64/libdl.so.2",
                              "/usr/lib/libdl.so.2"};
  for (const char* path : candidates) {
    if (!fs::exists(path)) continue;
    Result<const VideoModuleApi*> api = OpenVideoModule(path);
    ASSERT_FALSE(api.ok());
    EXPECT_EQ(api.status().message(),
              std::string(path) + " is not a keyanim video module (no keyanim_video_module_api)");
    return;
  }
  GTEST_SKIP() << "no libdl.so.2 found to stand for a library that is not a module";
}

TEST(VideoModuleLoader, CandidatesHonourTheEnvironment) {
  ASSERT_EQ(setenv("KEYANIM_VIDEO_MODULE", "/somewhere/libkeyanim_video.so", 1), 0);
  EXPECT_EQ(VideoModuleCandidates(), std::vector<std::string>{"/somewhere/libkeyanim_video.so"});
  ASSERT_EQ(unsetenv("KEYANIM_VIDEO_MODULE"), 0);
  const std::vector<std::string> paths = VideoModuleCandidates();
  ASSERT_FALSE(paths.empty());
  EXPECT_EQ(paths.back(), KEYANIM_VIDEO_MODULE_BUILD_PATH);
}

}  // namespace
}  // namespace keyanim::internal
