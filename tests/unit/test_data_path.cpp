// Where data files are found: the working directory, beside the file naming them, then
// share/taut beside the binary's bin/ (here build/share/taut, a link to deploy/).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "common/util/data_path.hpp"

namespace taut::util {
namespace {

namespace fs = std::filesystem;

class DataPath : public ::testing::Test {
 protected:
  void SetUp() override {
    saved_ = fs::current_path();
    dir_ = fs::temp_directory_path() / ("taut-data-path-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "missions");
    fs::current_path(dir_);
  }
  void TearDown() override {
    fs::current_path(saved_);
    fs::remove_all(dir_);
  }
  fs::path saved_, dir_;
};

TEST_F(DataPath, TheInstalledDeployIsShareTautBesideBin) {
  const std::string data = data_dir();
  ASSERT_FALSE(data.empty());
  EXPECT_TRUE(fs::exists(fs::path(data) / "qos" / "taut_qos.xml")) << data;
  // No deploy/ here: a deploy/ path names the file in share/taut, as does a bare one.
  EXPECT_EQ(fs::path(find_data_file("deploy/missions/fig6a.yaml")),
            fs::path(data) / "missions" / "fig6a.yaml");
  EXPECT_EQ(fs::path(find_data_file("scenarios/fig6a.yaml")),
            fs::path(data) / "scenarios" / "fig6a.yaml");
}

TEST_F(DataPath, WorkingDirectoryThenBesideTheReferrerComeFirst) {
  fs::create_directories(dir_ / "deploy" / "missions");
  std::ofstream(dir_ / "deploy" / "missions" / "fig6a.yaml") << "name: mine\n";
  EXPECT_EQ(find_data_file("deploy/missions/fig6a.yaml"),
            (dir_ / "deploy" / "missions" / "fig6a.yaml").string());
  std::ofstream(dir_ / "missions" / "field.yaml") << "obstacles: []\n";
  EXPECT_EQ(find_data_file("field.yaml", (dir_ / "missions" / "m.yaml").string()),
            (dir_ / "missions" / "field.yaml").string());
}

TEST_F(DataPath, AMissingFileNamesEveryPlaceLooked) {
  try {
    find_data_file("scenarios/nowhere.yaml", (dir_ / "missions" / "m.yaml").string());
    FAIL() << "found a file that does not exist";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("scenarios/nowhere.yaml: no such file (looked in "), std::string::npos)
        << what;
    EXPECT_NE(what.find((dir_ / "scenarios").string()), std::string::npos) << what;
    EXPECT_NE(what.find((dir_ / "missions" / "scenarios").string()), std::string::npos) << what;
    EXPECT_NE(what.find(data_dir() + "/scenarios"), std::string::npos) << what;
  }
  EXPECT_THROW(find_data_file("/nonexistent/x.yaml"), std::runtime_error);
}

}  // namespace
}  // namespace taut::util
