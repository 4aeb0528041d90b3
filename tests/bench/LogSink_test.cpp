// The library's diagnostics go to one sink (jitstar/Log.h): a custom sink receives a
// campaign's warning, and nothing of it reaches std::cerr; the default writes the line
// the CLI has always printed.
#include <gtest/gtest.h>

#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "bench/campaign/Storage.h"
#include "jitstar/Log.h"
#include "support/CliRunner.h"

namespace jitstar::testing {
namespace {

/** std::cerr into a string for its lifetime. */
class CaptureCerr {
 public:
  CaptureCerr() : old_(std::cerr.rdbuf(text_.rdbuf())) {}
  ~CaptureCerr() { std::cerr.rdbuf(old_); }
  CaptureCerr(const CaptureCerr&) = delete;
  CaptureCerr& operator=(const CaptureCerr&) = delete;
  std::string text() const { return text_.str(); }

 private:
  std::ostringstream text_;
  std::streambuf* old_;
};

/** A sink installed for its lifetime, collecting what it receives. */
class CollectingSink {
 public:
  CollectingSink()
      : previous_(setLogSink([this](LogLevel level, const std::string& message) {
          messages_.emplace_back(level, message);
        })) {}
  ~CollectingSink() { setLogSink(previous_); }
  CollectingSink(const CollectingSink&) = delete;
  CollectingSink& operator=(const CollectingSink&) = delete;
  const std::vector<std::pair<LogLevel, std::string>>& messages() const { return messages_; }

 private:
  std::vector<std::pair<LogLevel, std::string>> messages_;
  LogSink previous_;
};

TEST(LogSink, AWarningOfTheLibraryReachesTheSinkAndNotStdCerr) {
  TempDir dir;
  std::filesystem::create_directories(dir.path() / "runs" / "np4");
  writeFile((dir.path() / "runs" / "np4" / "0.json").string(), "not a run record");
  const bench::Storage storage(dir.path());
  CollectingSink sink;
  std::vector<bench::RunRecord> runs;
  std::string err;
  {
    const CaptureCerr capture;
    runs = storage.readRuns();
    err = capture.text();
  }
  EXPECT_TRUE(runs.empty());
  EXPECT_EQ(err, "");
  ASSERT_EQ(sink.messages().size(), 1u);
  EXPECT_EQ(sink.messages()[0].first, LogLevel::Warning);
  EXPECT_NE(sink.messages()[0].second.find("skipping unreadable run file"), std::string::npos)
      << sink.messages()[0].second;
  EXPECT_NE(sink.messages()[0].second.find("0.json"), std::string::npos);
}

TEST(LogSink, TheDefaultWritesOneLineOnStdCerrAsBefore) {
  const LogSink previous = setLogSink({});  // the default
  std::string err;
  {
    const CaptureCerr capture;
    logMessage(LogLevel::Warning, "merging 1 of 2 shards; the report is partial");
    logMessage(LogLevel::Note, "figures not rendered");
    logMessage(LogLevel::Error, "np4 / JITstar run 0: failed");
    logMessage(LogLevel::Info, "interrupted: 1 of 2 runs are stored");
    err = capture.text();
  }
  setLogSink(previous);
  EXPECT_EQ(err,
            "warning: merging 1 of 2 shards; the report is partial\n"
            "note: figures not rendered\n"
            "error: np4 / JITstar run 0: failed\n"
            "interrupted: 1 of 2 runs are stored\n");
}

TEST(LogSink, SetLogSinkReturnsTheSinkItReplaces) {
  int first = 0, second = 0;
  const LogSink previous = setLogSink([&first](LogLevel, const std::string&) { ++first; });
  const LogSink replaced = setLogSink([&second](LogLevel, const std::string&) { ++second; });
  logMessage(LogLevel::Note, "to the second");
  setLogSink(replaced);
  logMessage(LogLevel::Note, "to the first");
  setLogSink(previous);
  EXPECT_EQ(first, 1);
  EXPECT_EQ(second, 1);
}

}  // namespace
}  // namespace jitstar::testing
