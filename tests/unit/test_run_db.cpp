// A run's recording is one SQLite file once written, and reading it leaves nothing beside it.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "common/recording/run_db.hpp"

namespace taut::recording {
namespace {
namespace fs = std::filesystem;

TEST(RunDb, AFinishedRecordingIsOneFileAndReadingItLeavesNoneBeside) {
  const fs::path dir = fs::temp_directory_path() / ("taut-rundb-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "recording.sqlite").string();
  {
    RunDb db(path, RunDb::Mode::kCreate);
    Record r;
    r.topic = "taut/vehicle_state";
    r.type = "taut::msg::VehicleState";
    r.seq = 7;
    r.cdr = {0, 1, 0, 0, 42};
    db.insert(r);
    db.set_meta("outcome", "goal_reached");
  }
  auto beside = [&] {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir))
      n += e.path().filename() != "recording.sqlite";
    return n;
  };
  EXPECT_EQ(beside(), 0u) << "a -wal or -shm file left by the writer";
  {
    RunDb db(path, RunDb::Mode::kRead);
    EXPECT_EQ(db.meta("outcome"), "goal_reached");
    std::size_t samples = 0;
    db.for_each("", [&](const Record& r) {
      EXPECT_EQ(r.seq, 7u);
      ++samples;
      return true;
    });
    EXPECT_EQ(samples, 1u);
  }
  EXPECT_EQ(beside(), 0u) << "a -wal or -shm file left by the reader";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace taut::recording
