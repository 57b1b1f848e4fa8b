// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <cstring>

#include "TestScenes.h"
#include "render/Painter.h"
#include "render/Projection.h"

namespace btsynth::render {
namespace {

using testing::goldenScene;

TEST(Projection, TopViewPutsRowOneAtTheTop) {
  Scene s;
  s.rows = 7;
  s.cols = 9;
  Projection p = Projection::top(s, {0, 0, 900, 700});
  EXPECT_DOUBLE_EQ(p.scale(), 100.0);
  ScreenPoint bottomLeft = p.apply(s.cellCentre({7, 1}));
  EXPECT_FLOAT_EQ(bottomLeft.x, 50.0f);
  EXPECT_FLOAT_EQ(bottomLeft.y, 650.0f);
  ScreenPoint topRight = p.apply(s.cellCentre({1, 9}));
  EXPECT_FLOAT_EQ(topRight.x, 850.0f);
  EXPECT_FLOAT_EQ(topRight.y, 50.0f);
}

TEST(Projection, TopViewCentresAWorldOfAnotherShape) {
  Scene s;
  s.rows = 2;
  s.cols = 2;
  s.cellSize = 0.5;
  Projection p = Projection::top(s, {10, 20, 410, 220});  // 400 x 200 px, world 1 x 1 m
  EXPECT_DOUBLE_EQ(p.scale(), 200.0);
  ScreenPoint origin = p.apply(0.0, 0.0);
  EXPECT_FLOAT_EQ(origin.x, 110.0f);  // (400 - 200) / 2 to each side
  EXPECT_FLOAT_EQ(origin.y, 220.0f);
}

TEST(Projection, ObliqueViewRecedesNorthAndRaisesHeight) {
  Scene s;
  s.rows = 7;
  s.cols = 9;
  Viewport vp{0, 0, 800, 600};
  Projection p = Projection::oblique(s, vp, 0.6);
  ScreenPoint south = p.apply(4.5, 0.5), north = p.apply(4.5, 6.5);
  EXPECT_LT(north.y, south.y);  // further away is higher on screen
  EXPECT_GT(north.z, south.z);  // and deeper
  ScreenPoint ground = p.apply(4.5, 3.5, 0.0), raised = p.apply(4.5, 3.5, 0.6);
  EXPECT_LT(raised.y, ground.y);
  EXPECT_LT(raised.z, ground.z);  // the top of a wall is nearer the camera
  for (double x : {0.0, 9.0})
    for (double y : {0.0, 7.0})
      for (double z : {0.0, 0.6}) {
        ScreenPoint c = p.apply(x, y, z);
        EXPECT_GE(c.x, -1.0f);
        EXPECT_LE(c.x, 801.0f);
        EXPECT_GE(c.y, -1.0f);
        EXPECT_LE(c.y, 601.0f);
        EXPECT_GT(c.z, -1.0f);
        EXPECT_LT(c.z, 1.0f);
      }
}

TEST(Painter, GoldenSceneIsValid) {
  EXPECT_EQ(validateScene(goldenScene(View::Top)), "");
  EXPECT_EQ(validateScene(goldenScene(View::Oblique)), "");
}

TEST(Painter, RejectsMalformedScenes) {
  Scene s = goldenScene(View::Top);
  s.blocked.resize(29);
  EXPECT_EQ(validateScene(s), "scene: layer 'blocked' has 29 cells, the 5x6 grid has 30");

  s = goldenScene(View::Top);
  s.regions[0].cells.push_back({6, 1});
  EXPECT_EQ(validateScene(s), "scene: region 'Z' cell (6,1) is outside the 5x6 grid");

  s = goldenScene(View::Top);
  s.width = 8;
  EXPECT_EQ(validateScene(s), "scene: image size 8x240 is outside 16..8192 pixels");

  s = goldenScene(View::Top);
  s.objects[0].held = true;
  s.objects[0].holder = "Q";
  EXPECT_EQ(validateScene(s), "scene: object 'O' is held by 'Q', which is not a robot");

  s = goldenScene(View::Top);
  s.winningLayer[7] = -2;
  EXPECT_EQ(validateScene(s), "scene: winning layer -2 at cell (2,2) (layers are -1 or more)");

  s = goldenScene(View::Top);
  s.rows = 0;
  EXPECT_EQ(validateScene(s),
            "scene: the grid needs at least one row and one column, got 0x6 grid");

  s = goldenScene(View::Top);
  s.obstacles.push_back(SceneObstacle::cylinder({1, 1}, 0.0));
  EXPECT_EQ(validateScene(s), "scene: a cylinder obstacle needs a positive radius");

  PaintResult r = paintScene(s);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, "scene: a cylinder obstacle needs a positive radius");
  EXPECT_EQ(r.drawList.triangleCount(), 0u);
}

TEST(Painter, PaintingIsDeterministic) {
  for (View v : {View::Top, View::Oblique}) {
    PaintResult a = paintScene(goldenScene(v)), b = paintScene(goldenScene(v));
    ASSERT_TRUE(a.ok);
    ASSERT_EQ(a.drawList.passes.size(), b.drawList.passes.size());
    for (std::size_t i = 0; i < a.drawList.passes.size(); ++i) {
      const auto& ta = a.drawList.passes[i].triangles;
      const auto& tb = b.drawList.passes[i].triangles;
      ASSERT_EQ(ta.size(), tb.size());
      EXPECT_EQ(std::memcmp(ta.data(), tb.data(), ta.size() * sizeof(Vertex)), 0);
    }
  }
}

TEST(Painter, TopViewNeedsNoDepthAndObliqueUsesGroundThenSolids) {
  PaintResult top = paintScene(goldenScene(View::Top));
  ASSERT_TRUE(top.ok);
  ASSERT_EQ(top.drawList.passes.size(), 1u);
  EXPECT_EQ(top.drawList.passes[0].depth, DepthMode::None);

  PaintResult oblique = paintScene(goldenScene(View::Oblique));
  ASSERT_TRUE(oblique.ok);
  ASSERT_EQ(oblique.drawList.passes.size(), 3u);
  EXPECT_EQ(oblique.drawList.passes[0].depth, DepthMode::Ground);
  EXPECT_EQ(oblique.drawList.passes[1].depth, DepthMode::Solid);
  EXPECT_EQ(oblique.drawList.passes[2].depth, DepthMode::None);
}

TEST(Painter, EveryVertexIsInsideTheImageAndDepthRange) {
  for (View v : {View::Top, View::Oblique}) {
    PaintResult r = paintScene(goldenScene(v));
    ASSERT_TRUE(r.ok);
    for (const DrawPass& pass : r.drawList.passes)
      for (const Vertex& x : pass.triangles) {
        EXPECT_GE(x.x, 0.0f);
        EXPECT_LE(x.x, 320.0f);
        EXPECT_GE(x.y, 0.0f);
        EXPECT_LE(x.y, 240.0f);
        EXPECT_GE(x.z, -1.0f);
        EXPECT_LE(x.z, 1.0f);
      }
  }
}

TEST(Painter, LegendListsOnlyWhatTheSceneShows) {
  PaintResult r = paintScene(goldenScene(View::Top));
  ASSERT_TRUE(r.ok);
  ASSERT_TRUE(r.layout.legendShown);
  EXPECT_EQ(r.layout.legendLabels,
            (std::vector<std::string>{"obstacle", "blocked cell", "slippery", "restricted zone",
                                      "target", "region", "object", "robot", "planned path",
                                      "trajectory", "winning set phi1"}));

  Scene bare;
  bare.rows = 3;
  bare.cols = 3;
  bare.width = 300;
  bare.height = 300;
  bare.obstacles = {SceneObstacle::atCell({2, 2})};
  r = paintScene(bare);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.layout.legendLabels, (std::vector<std::string>{"obstacle"}));

  bare.showLegend = false;
  r = paintScene(bare);
  EXPECT_FALSE(r.layout.legendShown);
  EXPECT_TRUE(r.layout.legendLabels.empty());
}

// The legend goes where it leaves the world larger: beside a tall world,
// below a wide one in a square image.
TEST(Painter, LegendSitsBesideOrBelowTheWorld) {
  Scene s = goldenScene(View::Top);
  s.width = 800;
  s.height = 800;
  s.rows = 5;
  s.cols = 6;
  PaintResult wide = paintScene(s);
  ASSERT_TRUE(wide.ok);
  EXPECT_GT(wide.layout.legend.y0, wide.layout.world.y1);  // below

  Scene tall;
  tall.rows = 9;
  tall.cols = 3;
  tall.width = 800;
  tall.height = 600;
  tall.obstacles = {SceneObstacle::atCell({2, 2})};
  PaintResult beside = paintScene(tall);
  ASSERT_TRUE(beside.ok);
  EXPECT_GT(beside.layout.legend.x0, beside.layout.world.x1);
  EXPECT_DOUBLE_EQ(beside.layout.legend.y0, beside.layout.world.y0);
}

TEST(Painter, LongTitlesShrinkThenAreCut) {
  Scene s = goldenScene(View::Top);
  s.width = 800;
  s.height = 800;
  s.title = "abc";
  EXPECT_EQ(paintScene(s).layout.title, "abc");
  s.width = 100;
  s.height = 100;
  s.title = "a very long title that cannot fit";
  // 100 px less two 6 px margins leave 88 px: 14 glyphs at scale 1, 11 and "...".
  EXPECT_EQ(paintScene(s).layout.title, "a very long...");
}

TEST(Painter, TinyImagesDropTheTitleBeforeTheWorld) {
  Scene s;
  s.rows = 1;
  s.cols = 1;
  s.width = 16;
  s.height = 16;
  s.title = "tiny";
  PaintResult r = paintScene(s);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.layout.title, "");
  EXPECT_FALSE(r.layout.legendShown);
  EXPECT_DOUBLE_EQ(r.layout.pixelsPerMetre, 4.0);  // 16 px less two 6 px margins
}

}  // namespace
}  // namespace btsynth::render
