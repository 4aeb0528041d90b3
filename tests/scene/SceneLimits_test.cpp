// Large scenes: exact duplicates are dropped at load (with a note), the objects and
// primitives of a scene are capped with a clear error, and a scene of 10^5 boxes loads
// in bounded time and memory.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <sstream>
#include <string>

#include "hardening/Sanitizers.h"
#include "jitstar/Scene.h"
#include "support/SceneErrors.h"

namespace jitstar {
namespace {

using testing::expectSceneError;

/** One object of `count` unit boxes at x = 0, 0.5, ... (or all at 0 when coincident). */
std::string boxObject(const std::string& id, std::size_t count, bool coincident) {
  std::ostringstream os;
  os << "    - id: " << id << "\n      primitives:\n";
  for (std::size_t i = 0; i < count; ++i) os << "        - {type: box, dimensions: [1, 1, 1]}\n";
  os << "      primitive_poses:\n";
  for (std::size_t i = 0; i < count; ++i) {
    os << "        - {position: [" << (coincident ? 0.0 : 0.5 * static_cast<double>(i))
       << ", 0, 0], orientation: [0, 0, 0, 1]}\n";
  }
  return os.str();
}

/** `count` objects of one box each, the way MoveIt writes them (block style). */
std::string boxScene(std::size_t count) {
  std::ostringstream os;
  os << "world:\n  collision_objects:\n";
  for (std::size_t i = 0; i < count; ++i) {
    os << "    - id: box" << i << "\n      header: {frame_id: world}\n      primitives:\n"
       << "        - type: box\n          dimensions: [0.1, 0.1, 0.1]\n"
       << "      primitive_poses:\n        - position: [" << 0.01 * static_cast<double>(i % 100)
       << ", " << 0.01 * static_cast<double>(i / 100 % 100) << ", "
       << 0.01 * static_cast<double>(i / 10000) << "]\n          orientation: [0, 0, 0, 1]\n";
  }
  return os.str();
}

TEST(SceneLimits, ExactDuplicatesAreDroppedWithANote) {
  const std::string text = "world:\n  collision_objects:\n" + boxObject("first", 3, true) +
                           boxObject("second", 2, false) + boxObject("third", 1, true);
  const Scene s = sceneFromYaml(text, "scene 'dups.yaml'");
  // first: three at 0 (one kept); second: 0 (a repeat of first's) and 0.5; third: at 0.
  ASSERT_EQ(s.primitives.size(), 2u);
  EXPECT_EQ(s.primitives[0].object, "first");
  EXPECT_EQ(s.primitives[1].object, "second");
  EXPECT_EQ(s.primitives[1].pose.translation().x(), 0.5);
  ASSERT_EQ(s.notes.size(), 1u);
  EXPECT_NE(s.notes[0].find("scene 'dups.yaml': 4 of its 6 primitives repeat"), std::string::npos)
      << s.notes[0];
  // Another size, pose or frame is no duplicate.
  const Scene distinct =
      sceneFromYaml("world:\n  collision_objects:\n" + boxObject("a", 1, true) +
                    "    - id: b\n      primitives: [{type: box, dimensions: [1, 1, 2]}]\n"
                    "      primitive_poses: [{position: [0, 0, 0], orientation: [0, 0, 0, 1]}]\n"
                    "    - id: c\n      header: {frame_id: other}\n"
                    "      primitives: [{type: box, dimensions: [1, 1, 1]}]\n"
                    "      primitive_poses: [{position: [0, 0, 0], orientation: [0, 0, 0, 1]}]\n");
  EXPECT_EQ(distinct.primitives.size(), 3u);
  EXPECT_TRUE(distinct.notes.empty());
}

TEST(SceneLimits, TwoHundredThousandCoincidentBoxesLoadAsOne) {
  // One pose, aliased: the file is small, the list long.
  std::ostringstream os;
  os << "world:\n  collision_objects:\n    - id: pile\n      primitives: [";
  for (std::size_t i = 0; i < 200000; ++i)
    os << (i ? ", *b" : "&b {type: box, dimensions: [1, 1, 1]}");
  os << "]\n      primitive_poses: [";
  for (std::size_t i = 0; i < 200000; ++i)
    os << (i ? ", *p" : "&p {position: [0, 0, 0], orientation: [0, 0, 0, 1]}");
  os << "]\n";
  const Scene s = sceneFromYaml(os.str());
  EXPECT_EQ(s.primitives.size(), 1u);
  ASSERT_EQ(s.notes.size(), 1u);
}

TEST(SceneLimits, TooManyObjectsOrPrimitivesAreRefused) {
  std::string objects = "world:\n  collision_objects: [";
  for (std::size_t i = 0; i <= kMaxSceneObjects; ++i) objects += i ? ", {}" : "{}";
  objects += "]\n";
  expectSceneError([&] { sceneFromYaml(objects, "scene 'many.yaml'"); },
                   {"scene 'many.yaml' has 100001 collision objects, more than the 100000"});

  // Distinct primitives (an aliased size, poses apart) past the cap.
  std::ostringstream os;
  os << "world:\n  collision_objects:\n    - id: row\n      primitives: [";
  for (std::size_t i = 0; i <= kMaxScenePrimitives; ++i)
    os << (i ? ", *b" : "&b {type: box, dimensions: [1, 1, 1]}");
  os << "]\n      primitive_poses: [";
  for (std::size_t i = 0; i <= kMaxScenePrimitives; ++i)
    os << (i ? ", " : "") << "{position: [" << i << ", 0, 0], orientation: [0, 0, 0, 1]}";
  os << "]\n";
  expectSceneError([&] { sceneFromYaml(os.str(), "scene 'row.yaml'"); },
                   {"collision object 0 ('row').primitives[100000]",
                    "more than the 100000 primitives a scene may have"});
}

TEST(SceneLimits, TenThousandsOfBoxesLoadInBoundedTimeAndMemory) {
  // 10^5 boxes (22 MB): yaml-cpp's tree took 15.8 s and 1.42 GB. Measured in a child
  // process, whose peak memory is its own.
  if (testing::kUnderSanitizer) GTEST_SKIP() << "memory and time are the sanitizers' there";
  const std::string text = boxScene(100000);
  int pipefd[2];
  ASSERT_EQ(pipe(pipefd), 0);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    close(pipefd[0]);
    rusage before{};
    getrusage(RUSAGE_SELF, &before);
    const auto t0 = std::chrono::steady_clock::now();
    std::size_t primitives = 0;
    try {
      primitives = sceneFromYaml(text).primitives.size();
    } catch (...) {
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rusage after{};
    getrusage(RUSAGE_SELF, &after);
    char line[128];
    const int n = std::snprintf(line, sizeof(line), "%zu %.3f %ld %ld", primitives, seconds,
                                before.ru_maxrss, after.ru_maxrss);
    if (write(pipefd[1], line, static_cast<std::size_t>(n)) != n) _exit(2);
    _exit(0);
  }
  close(pipefd[1]);
  char buffer[128] = {};
  const ssize_t got = read(pipefd[0], buffer, sizeof(buffer) - 1);
  close(pipefd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_GT(got, 0);
  std::istringstream in(buffer);
  std::size_t primitives = 0;
  double seconds = 0.0;
  long rssBefore = 0, rssAfter = 0;  // kB
  in >> primitives >> seconds >> rssBefore >> rssAfter;
  EXPECT_EQ(primitives, 100000u);
  // Some 150 MB over the text and 1-3 s here; yaml-cpp's tree took more than 1.4 GB.
  EXPECT_LT(rssAfter - rssBefore, 500L * 1024) << "kB";
  EXPECT_LT(seconds, 60.0);
}

}  // namespace
}  // namespace jitstar
