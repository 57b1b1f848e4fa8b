// SPDX-License-Identifier: GPL-3.0-or-later
// End to end through a real GL back end. Each back end's tests skip, saying
// why, when its library cannot be opened; they never pass without rendering.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>

#include "GoldenImage.h"
#include "TestScenes.h"
#include "render/ImageCompare.h"
#include "render/Png.h"
#include "render/Renderer.h"

namespace btsynth::render {
namespace {

using testing::goldenScene;
using testing::matchesGolden;

// Pixels are pinned to llvmpipe before any context exists.
class PinLlvmpipe : public ::testing::Environment {
 public:
  void SetUp() override {
    setenv("GALLIUM_DRIVER", "llvmpipe", 1);
    setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
    unsetenv("BTSYNTH_OSMESA_LIBRARY");
    unsetenv("BTSYNTH_EGL_LIBRARY");
  }
};
const auto* const kPin = ::testing::AddGlobalTestEnvironment(new PinLlvmpipe);

std::string tempPath(const std::string& name) {
  return ::testing::TempDir() + "btsynth_render_" + std::to_string(getpid()) + "_" + name;
}

bool fileExists(const std::string& path) { return access(path.c_str(), F_OK) == 0; }

// "" when the back end renders; otherwise why not, for GTEST_SKIP.
std::string unavailable(const char* name) {
  for (const BackendProbe& p : probeBackends())
    if (p.name == name) return p.available ? "" : p.detail;
  return "no such back end";
}

#define SKIP_UNLESS_BACKEND(name)                                                              \
  do {                                                                                         \
    if (std::string why = unavailable(name); !why.empty())                                     \
      GTEST_SKIP() << "the " << (name) << " back end is unavailable on this machine: " << why; \
  } while (0)

class Backends : public ::testing::TestWithParam<BackendChoice> {};

TEST_P(Backends, TopViewMatchesGolden) {
  const char* name = backendChoiceName(GetParam());
  SKIP_UNLESS_BACKEND(name);
  std::string path = tempPath(std::string(name) + "_top.png");
  RenderResult r = renderToPng({goldenScene(View::Top), path, GetParam()});
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.backendUsed, name);
  EXPECT_NE(r.renderer.find("llvmpipe"), std::string::npos) << r.renderer;
  PngReadResult png = readPng(path);
  ASSERT_TRUE(png.ok) << png.error;
  EXPECT_TRUE(matchesGolden(png.image, std::string(name) + "_top"));
  std::remove(path.c_str());
}

TEST_P(Backends, ObliqueViewMatchesGolden) {
  const char* name = backendChoiceName(GetParam());
  SKIP_UNLESS_BACKEND(name);
  ImageRenderResult r = renderToImage(goldenScene(View::Oblique), GetParam());
  ASSERT_TRUE(r.status.ok) << r.status.error;
  EXPECT_EQ(r.status.backendUsed, name);
  EXPECT_TRUE(matchesGolden(r.image, std::string(name) + "_oblique"));
}

// The context is created once; later frames reuse it, at any image size.
TEST_P(Backends, ReusesTheContextAcrossFramesAndSizes) {
  const char* name = backendChoiceName(GetParam());
  SKIP_UNLESS_BACKEND(name);
  Scene scene = goldenScene(View::Top);
  ImageRenderResult first = renderToImage(scene, GetParam());
  ASSERT_TRUE(first.status.ok) << first.status.error;
  EXPECT_TRUE(first.status.contextReused);  // the probe opened it

  Scene small = scene;
  small.width = 200;
  small.height = 100;
  ImageRenderResult other = renderToImage(small, GetParam());
  ASSERT_TRUE(other.status.ok) << other.status.error;
  EXPECT_TRUE(other.status.contextReused);
  EXPECT_EQ(other.image.width, 200);
  EXPECT_EQ(other.image.height, 100);

  ImageRenderResult again = renderToImage(scene, GetParam());
  ASSERT_TRUE(again.status.ok) << again.status.error;
  EXPECT_TRUE(again.image == first.image);
}

TEST_P(Backends, UnwritablePathIsAnErrorValue) {
  const char* name = backendChoiceName(GetParam());
  SKIP_UNLESS_BACKEND(name);
  RenderResult r =
      renderToPng({goldenScene(View::Top), "/nonexistent-btsynth-dir/x.png", GetParam()});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, "cannot write '/nonexistent-btsynth-dir/x.png': No such file or directory");
}

INSTANTIATE_TEST_SUITE_P(Render, Backends,
                         ::testing::Values(BackendChoice::Osmesa, BackendChoice::Egl),
                         [](const auto& info) {
                           return std::string(backendChoiceName(info.param));
                         });

TEST(Renderer, PermissionDeniedIsReportedAsSuch) {
  if (availableBackends() == "none") GTEST_SKIP() << "no rendering back end on this machine";
  // Root writes anywhere a mode allows, but not into sysfs; elsewhere a
  // read-only directory does it.
  std::string dir = tempPath("readonly");
  std::string path = geteuid() == 0 ? "/sys/btsynth-render-test.png" : dir + "/x.png";
  if (geteuid() != 0) {
    ASSERT_EQ(mkdir(dir.c_str(), 0555), 0) << std::strerror(errno);
  } else {
    int fd = open(path.c_str(), O_WRONLY | O_CREAT, 0644);
    int err = errno;
    if (fd >= 0) close(fd), unlink(path.c_str());
    if (fd >= 0 || err != EACCES)
      GTEST_SKIP() << "running as root and " << path << " does not refuse with EACCES";
  }
  RenderResult r = renderToPng({goldenScene(View::Top), path, BackendChoice::Auto});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, "cannot write '" + path + "': Permission denied");
  if (geteuid() != 0) rmdir(dir.c_str());
}

TEST(Renderer, BothBackEndsDrawTheSamePicture) {
  SKIP_UNLESS_BACKEND("osmesa");
  SKIP_UNLESS_BACKEND("egl");
  for (View v : {View::Top, View::Oblique}) {
    // Interleaved, so switching back ends within a process is covered too.
    ImageRenderResult a = renderToImage(goldenScene(v), BackendChoice::Osmesa);
    ImageRenderResult b = renderToImage(goldenScene(v), BackendChoice::Egl);
    ImageRenderResult c = renderToImage(goldenScene(v), BackendChoice::Osmesa);
    ASSERT_TRUE(a.status.ok && b.status.ok && c.status.ok)
        << a.status.error << b.status.error << c.status.error;
    EXPECT_TRUE(a.image == c.image);
    CompareResult cmp = compareImages(a.image, b.image);
    EXPECT_TRUE(cmp.match) << describeComparison(cmp);
  }
}

TEST(Renderer, AutoPrefersOsmesa) {
  SKIP_UNLESS_BACKEND("osmesa");
  ImageRenderResult r = renderToImage(goldenScene(View::Top));
  ASSERT_TRUE(r.status.ok) << r.status.error;
  EXPECT_EQ(r.status.backendUsed, "osmesa");
}

TEST(Renderer, SceneErrorsComeBeforeAnyBackEnd) {
  Scene s = goldenScene(View::Top);
  s.slippery.resize(3);
  RenderResult r = renderToPng({s, tempPath("bad.png"), BackendChoice::Auto});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, "scene: layer 'slippery' has 3 cells, the 5x6 grid has 30");
  EXPECT_EQ(r.backendUsed, "");
  EXPECT_FALSE(fileExists(tempPath("bad.png")));
}

// With no back end at all rendering fails with a value that says why, and
// nothing crashes. The overrides point dlopen at libraries that do not exist.
class NoBackEnd : public ::testing::Test {
 protected:
  void SetUp() override {
    setenv("BTSYNTH_OSMESA_LIBRARY", "libbtsynth-missing-osmesa.so.8", 1);
    setenv("BTSYNTH_EGL_LIBRARY", "libbtsynth-missing-egl.so.1", 1);
  }
  void TearDown() override {
    unsetenv("BTSYNTH_OSMESA_LIBRARY");
    unsetenv("BTSYNTH_EGL_LIBRARY");
  }
};

TEST_F(NoBackEnd, AutoReportsEveryBackEndsReason) {
  std::string path = tempPath("none.png");
  RenderResult r = renderToPng({goldenScene(View::Top), path, BackendChoice::Auto});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error,
            "cannot render: no rendering back end works ("
            "osmesa: cannot load libbtsynth-missing-osmesa.so.8 (cannot open shared object file: "
            "No such file or directory); "
            "egl: cannot load libbtsynth-missing-egl.so.1 (cannot open shared object file: "
            "No such file or directory))");
  EXPECT_EQ(r.backendUsed, "");
  EXPECT_FALSE(fileExists(path));
  // Asking again gives the same answer (the failure is remembered, not retried).
  EXPECT_EQ(renderToPng({goldenScene(View::Top), path, BackendChoice::Auto}).error, r.error);
}

TEST_F(NoBackEnd, ExplicitChoiceNamesItsBackEnd) {
  RenderResult r = renderToPng({goldenScene(View::Top), tempPath("none.png"), BackendChoice::Egl});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error,
            "cannot render with egl: cannot load libbtsynth-missing-egl.so.1 (cannot open shared "
            "object file: No such file or directory)");
}

TEST_F(NoBackEnd, ProbeSaysNone) {
  EXPECT_EQ(availableBackends(), "none");
  std::vector<BackendProbe> probes = probeBackends();
  ASSERT_EQ(probes.size(), 2u);
  EXPECT_EQ(probes[0].name, "osmesa");
  EXPECT_FALSE(probes[0].available);
  EXPECT_EQ(probes[0].detail,
            "cannot load libbtsynth-missing-osmesa.so.8 (cannot open shared object file: No such "
            "file or directory)");
  EXPECT_EQ(probes[1].name, "egl");
  EXPECT_FALSE(probes[1].available);
}

// A library that loads but is not the one expected (zlib is always there, as
// libpng needs it) is refused by its missing entry points.
TEST(Renderer, LibraryWithoutTheEntryPointsIsRefused) {
  setenv("BTSYNTH_OSMESA_LIBRARY", "libz.so.1", 1);
  setenv("BTSYNTH_EGL_LIBRARY", "libz.so.1", 1);
  RenderResult osmesa =
      renderToPng({goldenScene(View::Top), tempPath("z.png"), BackendChoice::Osmesa});
  RenderResult egl = renderToPng({goldenScene(View::Top), tempPath("z.png"), BackendChoice::Egl});
  unsetenv("BTSYNTH_OSMESA_LIBRARY");
  unsetenv("BTSYNTH_EGL_LIBRARY");
  EXPECT_EQ(osmesa.error, "cannot render with osmesa: libz.so.1 lacks the OSMesa entry points");
  EXPECT_EQ(egl.error, "cannot render with egl: libz.so.1 lacks the EGL 1.4 entry points");
  EXPECT_FALSE(fileExists(tempPath("z.png")));
}

// Mesa 25.1 and later ship no OSMesa: Auto must carry on with EGL.
TEST(Renderer, AutoFallsBackToEglWithoutOsmesa) {
  SKIP_UNLESS_BACKEND("egl");
  ImageRenderResult egl = renderToImage(goldenScene(View::Top), BackendChoice::Egl);
  ASSERT_TRUE(egl.status.ok) << egl.status.error;
  setenv("BTSYNTH_OSMESA_LIBRARY", "libbtsynth-missing-osmesa.so.8", 1);
  ImageRenderResult r = renderToImage(goldenScene(View::Top), BackendChoice::Auto);
  unsetenv("BTSYNTH_OSMESA_LIBRARY");
  ASSERT_TRUE(r.status.ok) << r.status.error;
  EXPECT_EQ(r.status.backendUsed, "egl");
  EXPECT_TRUE(r.image == egl.image);
}

TEST(Renderer, ProbeListsWorkingBackEndsInAutoOrder) {
  std::vector<BackendProbe> probes = probeBackends();
  ASSERT_EQ(probes.size(), 2u);
  EXPECT_EQ(probes[0].name, "osmesa");
  EXPECT_EQ(probes[1].name, "egl");
  std::string expected;
  for (const BackendProbe& p : probes) {
    if (p.available) {
      EXPECT_NE(p.detail.find("llvmpipe"), std::string::npos) << p.detail;
      expected += (expected.empty() ? "" : ", ") + p.name;
    }
  }
  EXPECT_EQ(availableBackends(), expected.empty() ? "none" : expected);
}

TEST(Renderer, BackendChoiceParsesItsThreeNames) {
  EXPECT_EQ(parseBackendChoice("auto"), BackendChoice::Auto);
  EXPECT_EQ(parseBackendChoice("osmesa"), BackendChoice::Osmesa);
  EXPECT_EQ(parseBackendChoice("egl"), BackendChoice::Egl);
  EXPECT_EQ(parseBackendChoice("gpu"), std::nullopt);
  EXPECT_EQ(parseBackendChoice("EGL"), std::nullopt);
  EXPECT_STREQ(backendChoiceName(BackendChoice::Egl), "egl");
}

}  // namespace
}  // namespace btsynth::render
