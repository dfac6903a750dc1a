// ravon-vo's live view in a real window: the program runs the simulated world under Xvfb, and the test reads
// the window back from the X server as a user would see it. It checks that the window opens, that the top
// view draws the path as it grows, and that the status line changes from frame to frame, and it keeps the
// screenshots (live_view_cov00.png and live_view_cov40.png in the test's folder).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <string>
#include <thread>

#include "test_support/logged_child.hpp"
// Last: Xlib defines macros (Status, None, Bool) that other headers' names would run into.
#include <X11/Xlib.h>
#include <X11/Xutil.h>

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

constexpr const char* kXvfb = "/usr/bin/Xvfb";

// Starts Xvfb on a free display; its name, once the server has said which it took.
std::optional<std::string> start_xvfb(const fs::path& log, pid_t& pid) {
  pid = ravon::test_support::spawn_logged(
      {kXvfb, "-displayfd", "1", "-screen", "0", "1600x900x24", "-nolisten", "tcp"}, log);
  for (int i = 0; i < 100; ++i) {
    std::ifstream in(log);
    std::string first;
    if (in >> first && std::isdigit(static_cast<unsigned char>(first[0]))) return ":" + first;
    std::this_thread::sleep_for(100ms);
  }
  return std::nullopt;
}

struct Child {
  pid_t pid = -1;
  ~Child() {
    if (pid > 0) {
      kill(pid, SIGTERM);
      waitpid(pid, nullptr, 0);
    }
  }
};

struct DisplayCloser {
  void operator()(Display* display) const { XCloseDisplay(display); }
};

struct ImageDestroyer {
  void operator()(XImage* image) const { XDestroyImage(image); }
};

Window find_window(Display* display, Window parent, const char* name) {
  char* title = nullptr;
  if (XFetchName(display, parent, &title) != 0 && title != nullptr) {
    const bool match = std::string(title) == name;
    XFree(title);
    if (match) return parent;
  }
  Window root = 0, up = 0, *children = nullptr;
  unsigned count = 0;
  if (XQueryTree(display, parent, &root, &up, &children, &count) == 0) return 0;
  Window found = 0;
  for (unsigned i = 0; i < count && found == 0; ++i) found = find_window(display, children[i], name);
  if (children != nullptr) XFree(children);
  return found;
}

// What the screen shows where the window is, as BGR.
cv::Mat grab(Display* display, Window window) {
  XWindowAttributes attributes{};
  if (XGetWindowAttributes(display, window, &attributes) == 0 || attributes.map_state != IsViewable)
    return {};
  int x = 0, y = 0;
  Window child = 0;
  const Window root = DefaultRootWindow(display);
  XTranslateCoordinates(display, window, root, 0, 0, &x, &y, &child);
  const std::unique_ptr<XImage, ImageDestroyer> image(
      XGetImage(display, root, x, y, static_cast<unsigned>(attributes.width),
                static_cast<unsigned>(attributes.height), AllPlanes, ZPixmap));
  if (!image) return {};
  cv::Mat out(attributes.height, attributes.width, CV_8UC3);
  for (int r = 0; r < out.rows; ++r) {
    for (int c = 0; c < out.cols; ++c) {
      const unsigned long pixel = XGetPixel(image.get(), c, r);
      out.at<cv::Vec3b>(r, c) = cv::Vec3b(pixel & 0xff, (pixel >> 8) & 0xff, (pixel >> 16) & 0xff);
    }
  }
  return out;
}

// The fused path's red (top view) is the only red in the window: the overlay is a grey image with blue and
// yellow flow.
int fused_path_pixels(const cv::Mat& image) {
  int count = 0;
  for (int r = 0; r < image.rows; ++r) {
    for (int c = 0; c < image.cols; ++c) {
      const cv::Vec3b p = image.at<cv::Vec3b>(r, c);
      if (p[2] > 190 && p[1] < 40 && p[0] < 40) ++count;
    }
  }
  return count;
}

// The status bar: the rows where nearly the whole width is its dark grey.
cv::Rect status_bar(const cv::Mat& image) {
  int first = -1, last = -1;
  for (int r = 0; r < image.rows; ++r) {
    int dark = 0;
    for (int c = 0; c < image.cols; ++c) {
      const cv::Vec3b p = image.at<cv::Vec3b>(r, c);
      if (p[0] == 32 && p[1] == 32 && p[2] == 32) ++dark;
    }
    if (dark > image.cols * 7 / 10) {
      if (first < 0) first = r;
      last = r;
    }
  }
  return first < 0 ? cv::Rect() : cv::Rect(0, first, image.cols, last - first + 1);
}

class RavonVoLiveView : public testing::TestWithParam<double> {};

TEST_P(RavonVoLiveView, TheWindowShowsTheGrowingPathAndAStatusLineThatChanges) {
  if (!fs::exists(kXvfb)) GTEST_SKIP() << kXvfb << " is absent (Debian's xvfb): no window to test";
  const double coverage = GetParam();
  const std::string tag = coverage > 0 ? "cov40" : "cov00";
  const fs::path dir = fs::path(testing::TempDir()) / ("ravon_live_view_" + tag);
  fs::remove_all(dir);
  fs::create_directories(dir);

  Child xvfb;
  const std::optional<std::string> name = start_xvfb(dir / "xvfb.log", xvfb.pid);
  ASSERT_TRUE(name) << "Xvfb did not report its display; see " << (dir / "xvfb.log");
  setenv("DISPLAY", name->c_str(), 1);
  std::unique_ptr<Display, DisplayCloser> display(XOpenDisplay(name->c_str()));
  ASSERT_TRUE(display) << "cannot connect to " << *name;

  Child vo;
  vo.pid = ravon::test_support::spawn_logged(
      {RAVON_VO_BINARY, "--sim", "loop", "--disturbers", std::to_string(coverage), "--max-frames", "150",
       "--real-time", "--no-publish", "--output", (dir / "out").string()},
      dir / "ravon-vo.log");

  Window window = 0;
  for (int i = 0; i < 300 && window == 0; ++i) {
    std::this_thread::sleep_for(100ms);
    window = find_window(display.get(), DefaultRootWindow(display.get()), "ravon-vo");
  }
  ASSERT_NE(window, 0u) << "no window named ravon-vo opened; see " << (dir / "ravon-vo.log");
  std::this_thread::sleep_for(2s);
  const cv::Mat first = grab(display.get(), window);
  std::this_thread::sleep_for(2s);
  const cv::Mat second = grab(display.get(), window);
  ASSERT_FALSE(first.empty());
  ASSERT_FALSE(second.empty());
  const fs::path shot = fs::path(RAVON_SCREENSHOT_DIR) / ("live_view_" + tag + ".png");
  fs::create_directories(shot.parent_path());
  EXPECT_TRUE(cv::imwrite(shot.string(), second)) << shot;
  std::printf("screenshot: %s\n", shot.c_str());

  const int path_before = fused_path_pixels(first), path_after = fused_path_pixels(second);
  EXPECT_GT(path_before, 20) << "the top view shows no fused path";
  EXPECT_GT(path_after, path_before) << "the path did not grow in two seconds of driving";

  const cv::Rect bar = status_bar(second);
  ASSERT_GE(bar.height, 30) << "no status bar under the view";
  ASSERT_EQ(status_bar(first), bar);
  EXPECT_GT(cv::norm(first(bar), second(bar), cv::NORM_L1), 0) << "the status line did not change";

  int status = 0;
  ASSERT_EQ(waitpid(vo.pid, &status, 0), vo.pid);
  vo.pid = -1;
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "see " << (dir / "ravon-vo.log");
}

INSTANTIATE_TEST_SUITE_P(Disturbers, RavonVoLiveView, testing::Values(0.0, 0.4),
                         [](const testing::TestParamInfo<double>& cell) {
                           return cell.param > 0 ? std::string("Coverage40") : std::string("Coverage0");
                         });

}  // namespace
