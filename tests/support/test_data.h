// Where tests find ../shared/data: the environment variable KEYANIM_DATA_DIR,
// else the CMake cache variable of the same name (baked in at build time).
// Tests needing data call KEYANIM_REQUIRE_DATA(), which *skips loudly* (ctest
// reports the test as skipped, with the reason) rather than passing.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <unistd.h>

namespace keyanim::testing {

inline std::string DataDir() {
  if (const char* env = std::getenv("KEYANIM_DATA_DIR"); env && *env) return env;
#ifdef KEYANIM_TEST_DATA_DIR
  return KEYANIM_TEST_DATA_DIR;
#else
  return "";
#endif
}

inline std::string DataPath(const std::string& relative) { return DataDir() + "/" + relative; }

inline std::string AssetsDir() { return KEYANIM_TEST_ASSETS_DIR; }

// A fresh empty folder under the build tree for one test's outputs. It lives
// under a folder named after the running test, because ctest runs each test
// as its own process in parallel and two tests of one fixture must not wipe
// each other's files.
inline std::string TempDir(const std::string& name) {
  namespace fs = std::filesystem;
  // Outside a test (SetUpTestSuite) ctest may run several processes of the same
  // suite at once, one per test: the pid keeps their directories apart.
  std::string test = "suite_setup." + std::to_string(::getpid());
  if (const auto* info = ::testing::UnitTest::GetInstance()->current_test_info()) {
    test = std::string(info->test_suite_name()) + "." + info->name();
    for (char& c : test)
      if (c == '/' || c == ' ') c = '_';
  }
  fs::path p = fs::path(KEYANIM_TEST_TMP_DIR) / test / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

}  // namespace keyanim::testing

#define KEYANIM_REQUIRE_DATA(relative)                                                      \
  do {                                                                                      \
    const std::string _ka_p = ::keyanim::testing::DataPath(relative);                       \
    if (::keyanim::testing::DataDir().empty() || !std::filesystem::exists(_ka_p))           \
      GTEST_SKIP() << "SKIPPED: test data '" << (relative) << "' not found under '"         \
                   << ::keyanim::testing::DataDir()                                          \
                   << "' (set KEYANIM_DATA_DIR or -DKEYANIM_DATA_DIR to ../shared/data)";   \
  } while (0)
