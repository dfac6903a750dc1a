// The gnuplot runner: a script in, its PNG out at the size the script sets; gnuplot's own error with the
// script's name; without gnuplot on PATH the script all the same, one notice per process, and success.
#include "plots/gnuplot.hpp"

#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <memory>
#include <sstream>

#include "plot_test_support.hpp"
#include "plots/script.hpp"
#include "plots/text_file.hpp"

namespace ravon::plots {
namespace {

using testing::gnuplot_on_path;
using testing::kNoGnuplot;
using testing::ScratchFolder;

// The default logger's output copied into `text` while the object lives.
class LogCapture {
 public:
  LogCapture() : sink_(std::make_shared<spdlog::sinks::ostream_sink_mt>(text_)) {
    spdlog::default_logger()->sinks().push_back(sink_);
  }
  ~LogCapture() { std::erase(spdlog::default_logger()->sinks(), sink_); }
  LogCapture(const LogCapture&) = delete;
  LogCapture& operator=(const LogCapture&) = delete;
  std::string text() const { return text_.str(); }

 private:
  std::ostringstream text_;
  std::shared_ptr<spdlog::sinks::ostream_sink_mt> sink_;
};

TEST(Gnuplot, DrawsTheScriptsPngAtTheSizeItSetsFromACsvBesideIt) {
  if (!gnuplot_on_path()) GTEST_SKIP() << kNoGnuplot;
  ScratchFolder folder;
  ASSERT_TRUE(write_text_file(folder.path() / "line.csv", "x,y\n0,1\n1,3\n2,2\n"));
  const std::string script =
      script_preamble(folder.path() / "line.png", 640, 360) + "plot 'line.csv' using 'x':'y' with lines\n";
  const hal::Status drawn = render(folder.path() / "line.gp", script);
  ASSERT_TRUE(drawn) << drawn.error().message;
  EXPECT_EQ(testing::png_size(folder.path() / "line.png"), cv::Size(640, 360));
  EXPECT_EQ(testing::read_text(folder.path() / "line.gp"), script);
}

TEST(Gnuplot, AScriptThatFailsIsAnErrorNamingItWithGnuplotsMessage) {
  if (!gnuplot_on_path()) GTEST_SKIP() << kNoGnuplot;
  ScratchFolder folder;
  const auto script_file = folder.path() / "broken.gp";
  const hal::Status drawn =
      render(script_file, script_preamble(folder.path() / "broken.png", 200, 100) + "plot 'no_such.csv'\n");
  ASSERT_FALSE(drawn);
  EXPECT_NE(drawn.error().message.find(script_file.string()), std::string::npos) << drawn.error().message;
  EXPECT_NE(drawn.error().message.find("no_such.csv"), std::string::npos) << drawn.error().message;
}

TEST(Gnuplot, WithoutGnuplotOnPathItWritesTheScriptsSaysSoOnceAndSucceeds) {
  ScratchFolder folder, no_programs;
  const bool said_before = gnuplot_missing();  // by an earlier test of this process
  LogCapture log;
  {
    const testing::PathOverride path(no_programs.path());
    for (const std::string name : {"one", "two"}) {
      const auto script_file = folder.path() / (name + ".gp");
      const hal::Status drawn =
          render(script_file, script_preamble(folder.path() / (name + ".png"), 200, 100) + "plot x\n");
      ASSERT_TRUE(drawn) << drawn.error().message;
      EXPECT_TRUE(std::filesystem::exists(script_file));
      EXPECT_FALSE(std::filesystem::exists(folder.path() / (name + ".png")));
    }
  }
  EXPECT_TRUE(gnuplot_missing());
  EXPECT_EQ(testing::occurrences(log.text(), "gnuplot is not on PATH"), said_before ? 0 : 1) << log.text();
  if (!said_before) {
    EXPECT_NE(log.text().find("one.gp"), std::string::npos) << log.text();
  }
}

TEST(Script, AStringLiteralTakesQuotesAndLineBreaksLiterally) {
  EXPECT_EQ(string_literal("it's a_b"), "'it''s a_b'");
  EXPECT_EQ(string_literal("two\nlines"), "'two lines'");
}

TEST(Script, ThePreambleNamesThePngBesideTheScriptAndItsSize) {
  const std::string preamble = script_preamble("/some/folder/top_view.png", 800, 600);
  EXPECT_NE(preamble.find("set terminal pngcairo size 800,600"), std::string::npos) << preamble;
  EXPECT_NE(preamble.find("set output 'top_view.png'"), std::string::npos) << preamble;
  EXPECT_NE(preamble.find("gnuplot top_view.gp"), std::string::npos) << preamble;
  EXPECT_EQ(preamble.find("/some/folder"), std::string::npos) << preamble;
}

}  // namespace
}  // namespace ravon::plots
