// The 3-D views in a real browser: headless Chromium (Debian's `chromium`) opens a robot
// view and an abstract problem's view from file://, offline. The page must render with no
// error, console message or loaded resource, and the screenshot must show the robot (or
// the path) where the page says it is, over a background WebGL has cleared. Skips with a
// message when chromium is not installed (.ci/run installs it).
#include <gtest/gtest.h>
#include <zlib.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>

#include "jitstar/View.h"
#include "robot/RobotData.h"
#include "support/CliRunner.h"
#include "view/ViewTesting.h"

namespace jitstar {
namespace {

using testing::shellQuote;
using testing::TempDir;

constexpr int kWidth = 1000, kHeight = 700;
constexpr std::array<int, 3> kClearColour = {0xe9, 0xed, 0xf2};  // the view's background

std::string chromium() {
  if (const char* env = std::getenv("JITSTAR_CHROMIUM")) return env;
  for (const char* name : {"chromium", "chromium-browser"}) {
    if (std::system(("command -v " + std::string(name) + " >/dev/null 2>&1").c_str()) == 0) {
      return name;
    }
  }
  return "";
}

struct Browser {
  std::string dom, log;
  int status{-1};
};

/** Runs headless chromium on a page (software WebGL, its own profile) with `mode`
 *  (--dump-dom, or --screenshot=FILE); returns standard output and error. */
Browser runChromium(const std::string& url, const std::string& mode, const TempDir& dir) {
  const std::string out = dir.file("chromium.out"), err = dir.file("chromium.err");
  const std::string cmd =
      "timeout 300 " + shellQuote(chromium()) +
      " --headless --no-sandbox --no-first-run --disable-extensions --disable-sync"
      " --use-angle=swiftshader --enable-unsafe-swiftshader --hide-scrollbars"
      " --force-device-scale-factor=1 --window-size=" +
      std::to_string(kWidth) + "," + std::to_string(kHeight) +
      " --enable-logging=stderr --v=0 --user-data-dir=" + shellQuote(dir.file("profile")) + " " +
      mode + " " + shellQuote(url) + " >" + shellQuote(out) + " 2>" + shellQuote(err);
  Browser b;
  const int raw = std::system(cmd.c_str());
  b.status = raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  b.dom = testing::readFile(out);
  b.log = testing::readFile(err);
  return b;
}

std::string attribute(const std::string& dom, const std::string& name) {
  const std::regex re("<body[^>]*\\s" + name + "=\"([^\"]*)\"");
  std::smatch m;
  return std::regex_search(dom, m, re) ? m[1].str() : std::string("(missing)");
}

/** An 8-bit RGB or RGBA PNG, decoded (zlib, the five scanline filters). */
struct Image {
  int width{0}, height{0}, channels{0};
  std::vector<unsigned char> pixels;
  std::array<int, 3> at(int x, int y) const {
    const auto* p = &pixels[(static_cast<std::size_t>(y) * width + x) * channels];
    return {p[0], p[1], p[2]};
  }
};

std::uint32_t be32(const std::string& s, std::size_t at) {
  return (std::uint32_t(std::uint8_t(s[at])) << 24) |
         (std::uint32_t(std::uint8_t(s[at + 1])) << 16) |
         (std::uint32_t(std::uint8_t(s[at + 2])) << 8) | std::uint32_t(std::uint8_t(s[at + 3]));
}

Image readPng(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  const std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Image img;
  if (s.size() < 33 || s.compare(1, 3, "PNG") != 0) return img;
  std::string idat;
  int depth = 0, type = 0;
  for (std::size_t at = 8; at + 8 <= s.size();) {
    const std::uint32_t length = be32(s, at);
    const std::string kind = s.substr(at + 4, 4);
    if (kind == "IHDR") {
      img.width = static_cast<int>(be32(s, at + 8));
      img.height = static_cast<int>(be32(s, at + 12));
      depth = std::uint8_t(s[at + 16]);
      type = std::uint8_t(s[at + 17]);
    } else if (kind == "IDAT") {
      idat += s.substr(at + 8, length);
    }
    at += 12 + length;
  }
  if (depth != 8 || (type != 2 && type != 6)) return Image{};
  img.channels = type == 2 ? 3 : 4;
  const std::size_t stride = static_cast<std::size_t>(img.width) * img.channels;
  std::vector<unsigned char> raw((stride + 1) * img.height);
  uLongf size = raw.size();
  if (uncompress(raw.data(), &size, reinterpret_cast<const Bytef*>(idat.data()), idat.size()) !=
          Z_OK ||
      size != raw.size()) {
    return Image{};
  }
  img.pixels.resize(stride * img.height);
  const int bpp = img.channels;
  for (int y = 0; y < img.height; ++y) {
    const unsigned char filter = raw[y * (stride + 1)];
    const unsigned char* src = &raw[y * (stride + 1) + 1];
    unsigned char* row = &img.pixels[y * stride];
    const unsigned char* up = y > 0 ? &img.pixels[(y - 1) * stride] : nullptr;
    for (std::size_t i = 0; i < stride; ++i) {
      const int a = i >= static_cast<std::size_t>(bpp) ? row[i - bpp] : 0;
      const int b = up ? up[i] : 0;
      const int c = up && i >= static_cast<std::size_t>(bpp) ? up[i - bpp] : 0;
      int predictor = 0;
      switch (filter) {
        case 1:
          predictor = a;
          break;
        case 2:
          predictor = b;
          break;
        case 3:
          predictor = (a + b) / 2;
          break;
        case 4: {
          const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
          predictor = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
          break;
        }
        default:
          break;
      }
      row[i] = static_cast<unsigned char>(src[i] + predictor);
    }
  }
  return img;
}

int distance(const std::array<int, 3>& a, const std::array<int, 3>& b) {
  return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
}

/** Opens the page twice (DOM, then screenshot) and checks what the file comment says;
 *  minShare: the least share of the subject's box that is not background. */
void expectRendered(const std::string& html, double minShare) {
  TempDir dir;
  const std::string page = dir.file("view.html");
  testing::writeFile(page, html);
  const std::string url = "file://" + page + "#frame=0";
  const Browser dom = runChromium(url, "--dump-dom", dir);
  ASSERT_EQ(dom.status, 0) << dom.log;
  EXPECT_EQ(attribute(dom.dom, "data-status"), "ready") << dom.dom.substr(0, 2000);
  EXPECT_EQ(attribute(dom.dom, "data-errors"), "0") << dom.dom.substr(0, 4000);
  EXPECT_EQ(attribute(dom.dom, "data-resources"), "0");
  EXPECT_EQ(attribute(dom.dom, "data-frame"), "0");
  // The page writes nothing to the console; chromium logs every console message.
  std::istringstream log(dom.log);
  for (std::string line; std::getline(log, line);) {
    EXPECT_EQ(line.find(":CONSOLE"), std::string::npos) << line;
  }
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  ASSERT_EQ(std::sscanf(attribute(dom.dom, "data-subject-box").c_str(), "%d,%d,%d,%d", &x0, &y0,
                        &x1, &y1),
            4)
      << attribute(dom.dom, "data-subject-box");
  ASSERT_LT(x0, x1);
  ASSERT_LT(y0, y1);

  const std::string png = dir.file("view.png");
  const Browser shot = runChromium(url, "--screenshot=" + png, dir);
  ASSERT_EQ(shot.status, 0) << shot.log;
  const Image img = readPng(png);
  ASSERT_EQ(img.width, kWidth) << "no screenshot or not an 8-bit RGB(A) PNG: " << png;
  ASSERT_EQ(img.height, kHeight);
  ASSERT_LE(x1, kWidth);
  ASSERT_LE(y1, kHeight);
  // WebGL drew: the view's bottom-right corner is the cleared background.
  EXPECT_LE(distance(img.at(kWidth - 3, kHeight - 3), kClearColour), 6);
  std::size_t subject = 0, total = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      ++total;
      if (distance(img.at(x, y), kClearColour) > 40) ++subject;
    }
  }
  EXPECT_GE(static_cast<double>(subject), minShare * static_cast<double>(total))
      << subject << " of " << total << " pixels in the subject's box differ from the background";
}

const char* kScene = R"(world:
  collision_objects:
    - id: table
      primitives: [{type: box, dimensions: [0.8, 1.2, 0.04]}]
      primitive_poses: [{position: [0.5, 0, -0.03], orientation: [0, 0, 0, 1]}]
    - id: can
      primitives: [{type: cylinder, dimensions: [0.2, 0.05]}]
      primitive_poses: [{position: [0.6, 0.3, 0.1], orientation: [0, 0, 0, 1]}]
    - id: ball
      primitives: [{type: sphere, dimensions: [0.06]}]
      primitive_poses: [{position: [0.5, -0.4, 0.5], orientation: [0, 0, 0, 1]}]
)";

TEST(BrowserView, RobotViewRendersTheRobotWithoutErrors) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  JITSTAR_REQUIRE_THREE();
  if (chromium().empty()) GTEST_SKIP() << "chromium is not installed (apt-get install chromium)";
  Eigen::VectorXd a(7), b(7);
  a << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;
  b << 1.2, 0.2, 0.1, -1.6, 0, 2.0, 0.5;
  expectRendered(pathViewHtml(RobotModel::panda(), sceneFromYaml(kScene), {a, b}), 0.2);
}

TEST(BrowserView, ProblemViewRendersThePathAndTreesWithoutErrors) {
  JITSTAR_REQUIRE_THREE();
  if (chromium().empty()) GTEST_SKIP() << "chromium is not installed (apt-get install chromium)";
  const Problem problem = makeNarrowPassage(2);
  PlannerTrees trees;
  using Point = std::vector<double>;
  const auto edge = [](const Point& a, const Point& b) { return PlannerTrees::Edge{a, b}; };
  trees.forward = {edge(problem.start, {-0.1, 0.2}), edge({-0.1, 0.2}, {0.0, 0.1})};
  trees.reverse = {edge(problem.goal, {0.0, 0.1})};
  expectRendered(problemViewHtml(problem, {problem.start, {0.0, 0.1}, problem.goal}, trees), 0.02);
}

}  // namespace
}  // namespace jitstar
