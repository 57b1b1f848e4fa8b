// SPDX-License-Identifier: GPL-3.0-or-later
#include "render/Painter.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <utility>
#include <vector>

#include "render/Font.h"
#include "render/Projection.h"

namespace btsynth::render {
namespace {

// The palette. Flat colours chosen to stay apart from each other when printed
// in grey too: zones red, targets green, waypoints blue, robot indigo.
constexpr Rgba kBackground{255, 255, 255, 255};
constexpr Rgba kFreeCell{255, 255, 255, 255};
constexpr Rgba kNotWinning{236, 231, 223, 255};
constexpr Rgba kBlocked{205, 205, 205, 255};
constexpr Rgba kGrid{158, 158, 158, 255};
constexpr Rgba kBorder{66, 66, 66, 255};
constexpr Rgba kObstacle{84, 110, 122, 255};
constexpr Rgba kObstacleTop{120, 144, 156, 255};
constexpr Rgba kObstacleEdge{38, 50, 56, 255};
constexpr Rgba kSlippery{41, 182, 246, 255};
constexpr Rgba kZoneFill{229, 57, 53, 64};
constexpr Rgba kZoneLine{198, 40, 40, 255};
constexpr Rgba kTargetFill{129, 199, 132, 110};
constexpr Rgba kTargetLine{27, 94, 32, 255};
constexpr Rgba kRegionFill{144, 202, 249, 80};
constexpr Rgba kRegionLine{21, 101, 192, 255};
constexpr Rgba kObject{251, 140, 0, 255};
constexpr Rgba kObjectEdge{191, 54, 12, 255};
constexpr Rgba kRobot{63, 81, 181, 255};
constexpr Rgba kRobotEdge{26, 35, 126, 255};
constexpr Rgba kPlanned{216, 27, 96, 255};
constexpr Rgba kTrajectory{0, 105, 92, 255};
constexpr Rgba kCounter{230, 81, 0, 255};
constexpr Rgba kAgent{194, 24, 91, 255};            // an environment agent (crimson)
constexpr Rgba kAgentEdge{136, 14, 79, 255};
constexpr Rgba kAgentTrajectory{240, 98, 146, 255};
constexpr Rgba kBlockingLine{142, 36, 170, 255};   // what cuts a refused leg (purple)
constexpr Rgba kText{33, 33, 33, 255};
constexpr Rgba kLayerText{93, 64, 55, 255};
constexpr Rgba kLabelBacking{255, 255, 255, 200};
constexpr Rgba kLegendFill{247, 247, 247, 255};
constexpr Rgba kLegendEdge{189, 189, 189, 255};
constexpr Rgba kWhite{255, 255, 255, 255};

// Level of detail: below kDetailPx pixels a cell, the ground is drawn by
// blocks of cells about a pixel wide, each the mean colour of its cells
// (region fills, zone hatches and slippery waves blended in), and grid lines,
// hatches, waves, whole-cell obstacle walls and the outlines of regions larger
// than kOutlineCells are left out: they would be narrower than a pixel and,
// at 5000 x 5000, tens of millions of triangles (docs/robustness.md).
constexpr float kDetailPx = 4.0f;
constexpr std::size_t kOutlineCells = 4096;

// Winning-set ramp: layer 0 (the goal) saturated green, the far layers pale.
constexpr Rgba kRampNear{102, 189, 99, 255};
constexpr Rgba kRampMid{217, 239, 139, 255};
constexpr Rgba kRampFar{254, 224, 139, 255};

Rgba lerp(Rgba a, Rgba b, double t) {
  auto mix = [t](std::uint8_t x, std::uint8_t y) {
    return static_cast<std::uint8_t>(std::lround(x + (y - x) * t));
  };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b), mix(a.a, b.a)};
}

Rgba rampColour(int layer, int maxLayer) {
  double t = maxLayer <= 0 ? 0.0 : static_cast<double>(layer) / maxLayer;
  return t <= 0.5 ? lerp(kRampNear, kRampMid, t * 2.0) : lerp(kRampMid, kRampFar, t * 2.0 - 1.0);
}

Rgba shaded(Rgba c, double factor) {
  auto f = [factor](std::uint8_t x) {
    return static_cast<std::uint8_t>(std::clamp(std::lround(x * factor), 0L, 255L));
  };
  return {f(c.r), f(c.g), f(c.b), c.a};
}

std::string cellText(Cell c) {
  return "(" + std::to_string(c.row) + "," + std::to_string(c.col) + ")";
}

bool inGrid(const Scene& s, Cell c) {
  return c.row >= 1 && c.row <= s.rows && c.col >= 1 && c.col <= s.cols;
}

// Sutherland-Hodgman against the half-plane nx*x + ny*y <= d.
std::vector<Point2> clipHalfPlane(const std::vector<Point2>& poly, double nx, double ny, double d) {
  std::vector<Point2> out;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    Point2 a = poly[i], b = poly[(i + 1) % poly.size()];
    double fa = nx * a.x + ny * a.y - d, fb = nx * b.x + ny * b.y - d;
    if (fa <= 0) out.push_back(a);
    if ((fa < 0 && fb > 0) || (fa > 0 && fb < 0)) {
      double t = fa / (fa - fb);
      out.push_back({a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t});
    }
  }
  return out;
}

// Counter-clockwise outline (seen from above) of an obstacle's footprint.
std::vector<Point2> obstacleOutline(const Scene& s, const SceneObstacle& o) {
  std::vector<Point2> out;
  switch (o.shape) {
    case ObstacleShape::Cell: {
      double x0 = (o.cell.col - 1) * s.cellSize, y0 = (s.rows - o.cell.row) * s.cellSize;
      out = {{x0, y0},
             {x0 + s.cellSize, y0},
             {x0 + s.cellSize, y0 + s.cellSize},
             {x0, y0 + s.cellSize}};
      break;
    }
    case ObstacleShape::Box: {
      double yaw = o.yawDeg * std::numbers::pi / 180.0;
      double c = std::cos(yaw), sn = std::sin(yaw);
      for (auto [u, v] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}) {
        double lx = u * o.sizeX / 2, ly = v * o.sizeY / 2;
        out.push_back({o.centre.x + c * lx - sn * ly, o.centre.y + sn * lx + c * ly});
      }
      break;
    }
    case ObstacleShape::Cylinder: {
      constexpr int kSides = 40;
      for (int i = 0; i < kSides; ++i) {
        double t = 2.0 * std::numbers::pi * i / kSides;
        out.push_back({o.centre.x + o.radius * std::cos(t), o.centre.y + o.radius * std::sin(t)});
      }
      break;
    }
  }
  return out;
}

std::vector<Point2> circle(Point2 centre, double radius, int sides) {
  std::vector<Point2> out;
  for (int i = 0; i < sides; ++i) {
    double t = 2.0 * std::numbers::pi * i / sides;
    out.push_back({centre.x + radius * std::cos(t), centre.y + radius * std::sin(t)});
  }
  return out;
}

// What the legend lists, in this order; only kinds the scene shows appear.
enum class LegendKind {
  Blocking,
  Obstacle,
  Blocked,
  Slippery,
  Restricted,
  Target,
  Region,
  Object,
  Robot,
  Agent,
  AgentTrajectory,
  Planned,
  Trajectory,
  Counter,
  Winning
};

// A legend item and where it went: `lines` tall, at `line` of `column`.
struct LegendBlock {
  LegendKind kind;
  std::string label;
  int lines = 1;
  int column = 0;
  int line = 0;
};

class ScenePainter {
 public:
  explicit ScenePainter(const Scene& scene)
      : s_(scene), out_(scene.width, scene.height, kBackground) {}

  DrawList paint();
  PaintLayout layoutSummary() const;

 private:
  void layout();
  void finishLayout();
  Projection projectInto(Viewport world) const;
  int flowLegend(int columns);
  void ground();
  void groundCells();      // one quad a cell, grid lines, hatches, waves
  void groundByBlocks();   // below kDetailPx pixels a cell
  void groundOverlays();   // obstacles, border, outlines, paths
  bool detailed() const { return cellPx_ >= kDetailPx; }
  void solids();
  void labels();
  void legend();

  // Geometry helpers in world metres.
  std::vector<Point2> cellSquare(Cell c) const;
  void fillGround(const std::vector<Point2>& poly, Rgba colour);
  void lineGround(Point2 a, Point2 b, float width, Rgba colour);
  void polyline(const std::vector<Point2>& pts, float width, Rgba colour, bool dashed);
  void arrowHead(const std::vector<Point2>& pts, float width, Rgba colour);
  void hatch(Cell c);
  void waves(Cell c);
  void outlineRegion(const SceneRegion& region, float width, Rgba colour);
  // Walls and cap of `outline` extruded from z = base to z = top.
  void prism(const std::vector<Point2>& outline, double base, double top, Rgba cap, Rgba side);
  void labelAt(float x, float y, const std::string& text, int scale, Rgba colour);

  int maxLayer() const;
  // A cell's ground colour: its winning-set layer, or blocked.
  Rgba cellFill(std::size_t i, int top) const;   // top: the highest layer
  const SceneRobot* robotNamed(const std::string& name) const;
  Point2 objectCentre(const SceneObject& o) const;
  double obstacleHeight(const SceneObstacle& o) const {
    return o.height > 0 ? o.height : 0.6 * s_.cellSize;
  }
  double robotHeight(const SceneRobot& r) const { return 1.8 * r.radius; }
  double objectSide() const { return 0.3 * s_.cellSize; }

  const Scene& s_;
  DrawListBuilder out_;
  Projection proj_;
  bool oblique_ = false;

  // Layout in pixels.
  int margin_ = 0;
  int titleScale_ = 1;
  int legendScale_ = 1;
  int labelScale_ = 1;
  Viewport world_;
  std::string title_;  // fitted to the width
  bool showLegend_ = false;
  float legendX0_ = 0, legendY0_ = 0, legendW_ = 0, legendH_ = 0;
  float legendColumnW_ = 0, legendColumnGap_ = 0;
  std::vector<LegendBlock> blocks_;
  float cellPx_ = 0;
};

int ScenePainter::maxLayer() const {
  int m = -1;
  for (std::int32_t layer : s_.winningLayer) m = std::max(m, static_cast<int>(layer));
  return m;
}

const SceneRobot* ScenePainter::robotNamed(const std::string& name) const {
  for (const SceneRobot& r : s_.robots)
    if (r.name == name) return &r;
  return nullptr;
}

// Objects sit in the upper-right quadrant of their cell so the robot and the
// region label in the same cell stay visible; held ones ride on the robot.
Point2 ScenePainter::objectCentre(const SceneObject& o) const {
  if (o.held) {
    const SceneRobot* r = robotNamed(o.holder);
    return r ? r->pose : Point2{};
  }
  Point2 c = s_.cellCentre(o.cell);
  return {c.x + 0.22 * s_.cellSize, c.y + 0.22 * s_.cellSize};
}

std::vector<Point2> ScenePainter::cellSquare(Cell c) const {
  double x0 = (c.col - 1) * s_.cellSize, y0 = (s_.rows - c.row) * s_.cellSize;
  double x1 = x0 + s_.cellSize, y1 = y0 + s_.cellSize;
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

void ScenePainter::fillGround(const std::vector<Point2>& poly, Rgba colour) {
  std::vector<ScreenPoint> screen;
  screen.reserve(poly.size());
  for (Point2 p : poly) screen.push_back(proj_.apply(p));
  out_.convexPolygon(screen, colour);
}

void ScenePainter::lineGround(Point2 a, Point2 b, float width, Rgba colour) {
  out_.segment(proj_.apply(a), proj_.apply(b), width, colour);
}

void ScenePainter::polyline(const std::vector<Point2>& pts, float width, Rgba colour, bool dashed) {
  if (!dashed) {
    for (std::size_t i = 1; i < pts.size(); ++i) lineGround(pts[i - 1], pts[i], width, colour);
    return;
  }
  // Dashes are laid in screen space and the phase carries across vertices, so
  // the pattern does not restart at every cell centre.
  const float on = 2.5f * width, off = 1.5f * width;
  float phase = 0.0f;  // distance into the current on+off period
  for (std::size_t i = 1; i < pts.size(); ++i) {
    ScreenPoint a = proj_.apply(pts[i - 1]), b = proj_.apply(pts[i]);
    float dx = b.x - a.x, dy = b.y - a.y, len = std::sqrt(dx * dx + dy * dy);
    float t = 0.0f;
    while (t < len) {
      float step;
      if (phase < on) {
        step = std::min(on - phase, len - t);
        ScreenPoint p{a.x + dx * t / len, a.y + dy * t / len, a.z + (b.z - a.z) * t / len};
        ScreenPoint q{a.x + dx * (t + step) / len, a.y + dy * (t + step) / len,
                      a.z + (b.z - a.z) * (t + step) / len};
        out_.segment(p, q, width, colour);
      } else {
        step = std::min(on + off - phase, len - t);
      }
      t += step;
      phase = std::fmod(phase + step, on + off);
    }
  }
}

void ScenePainter::arrowHead(const std::vector<Point2>& pts, float width, Rgba colour) {
  // Direction of the last segment that has a length on screen.
  for (std::size_t i = pts.size(); i-- > 1;) {
    ScreenPoint a = proj_.apply(pts[i - 1]), b = proj_.apply(pts[i]);
    float dx = b.x - a.x, dy = b.y - a.y, len = std::sqrt(dx * dx + dy * dy);
    if (len < 1e-3f) continue;
    dx /= len;
    dy /= len;
    float back = 3.5f * width, half = 2.0f * width;
    ScreenPoint base{b.x - dx * back, b.y - dy * back, b.z};
    out_.triangle(b, {base.x - dy * half, base.y + dx * half, b.z},
                  {base.x + dy * half, base.y - dx * half, b.z}, colour);
    return;
  }
}

// Diagonal bands clipped to the cell: a hatch that reads as "keep out" even
// under the winning-set colours.
void ScenePainter::hatch(Cell c) {
  std::vector<Point2> square = cellSquare(c);
  double sz = s_.cellSize, x0 = square[0].x, y0 = square[0].y;
  double spacing = sz / 5.0, band = sz / 14.0;
  for (int i = 0; i < 10; ++i) {
    // Band between the lines (x - x0) - (y - y0) = k and = k + band.
    double base = -sz + i * spacing + x0 - y0;
    std::vector<Point2> poly = clipHalfPlane(square, -1.0, 1.0, -base);  // x - y >= base
    poly = clipHalfPlane(poly, 1.0, -1.0, base + band);                  // x - y <= base+band
    if (poly.size() >= 3) fillGround(poly, kZoneLine);
  }
}

void ScenePainter::waves(Cell c) {
  Point2 centre = s_.cellCentre(c);
  double sz = s_.cellSize;
  float width = std::max(1.5f, cellPx_ / 28.0f);
  for (double dy : {-0.16, 0.16}) {
    std::vector<Point2> pts;
    for (int i = 0; i <= 6; ++i) {
      double u = -0.3 + 0.1 * i;
      pts.push_back({centre.x + u * sz, centre.y + (dy + (i % 2 ? 0.05 : -0.05)) * sz});
    }
    polyline(pts, width, kSlippery, false);
  }
}

void ScenePainter::outlineRegion(const SceneRegion& region, float width, Rgba colour) {
  std::set<std::pair<int, int>> cells;
  for (Cell c : region.cells) cells.insert({c.row, c.col});
  // Only edges between a member and a non-member: the union's boundary.
  for (auto [row, col] : cells) {
    std::vector<Point2> q = cellSquare({row, col});  // SW, SE, NE, NW
    if (!cells.count({row + 1, col})) lineGround(q[0], q[1], width, colour);
    if (!cells.count({row, col + 1})) lineGround(q[1], q[2], width, colour);
    if (!cells.count({row - 1, col})) lineGround(q[2], q[3], width, colour);
    if (!cells.count({row, col - 1})) lineGround(q[3], q[0], width, colour);
  }
}

void ScenePainter::prism(const std::vector<Point2>& outline, double base, double top,
                         Rgba capColour, Rgba side) {
  // Light from the camera's side (south-west) so the visible walls differ.
  const double lx = -0.45, ly = -0.89;
  for (std::size_t i = 0; i < outline.size(); ++i) {
    Point2 a = outline[i], b = outline[(i + 1) % outline.size()];
    double ex = b.x - a.x, ey = b.y - a.y, len = std::hypot(ex, ey);
    if (len <= 0) continue;
    double facing = std::max(0.0, (ey * lx - ex * ly) / len);  // outward normal (ey, -ex)
    Rgba c = shaded(side, 0.55 + 0.45 * facing);
    ScreenPoint a0 = proj_.apply(a, base), b0 = proj_.apply(b, base);
    ScreenPoint a1 = proj_.apply(a, top), b1 = proj_.apply(b, top);
    out_.triangle(a0, b0, b1, c);
    out_.triangle(a0, b1, a1, c);
  }
  std::vector<ScreenPoint> cap;
  for (Point2 p : outline) cap.push_back(proj_.apply(p, top));
  out_.convexPolygon(cap, capColour);
}

void ScenePainter::labelAt(float x, float y, const std::string& text, int scale, Rgba colour) {
  float w = static_cast<float>(textWidth(text, scale)), h = static_cast<float>(textHeight(scale));
  float pad = static_cast<float>(scale);
  out_.rect(std::floor(x) - pad, std::floor(y) - pad, std::floor(x) + w + pad,
            std::floor(y) + h + pad, kLabelBacking);
  out_.text(std::floor(x), std::floor(y), text, scale, colour);
}

// The longest prefix of `text` that fits in `maxWidth` pixels, with "..." when
// something had to go.
std::string fitText(const std::string& text, int scale, int maxWidth) {
  if (textWidth(text, scale) <= maxWidth) return text;
  int room = (maxWidth / scale + 1) / kGlyphAdvance - 3;  // glyphs beside "..."
  if (room <= 0) return "";
  std::size_t end = 0;
  for (int glyphs = 0; end < text.size() && glyphs < room; ++glyphs) {
    ++end;  // past the lead byte, then its continuation bytes
    while (end < text.size() && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) ++end;
  }
  return text.substr(0, end) + "...";
}

Projection ScenePainter::projectInto(Viewport world) const {
  if (!oblique_) return Projection::top(s_, world);
  double maxH = 0.0;
  for (const SceneObstacle& o : s_.obstacles) maxH = std::max(maxH, obstacleHeight(o));
  for (const SceneRobot& r : s_.robots) maxH = std::max(maxH, robotHeight(r) + objectSide());
  return Projection::oblique(s_, world, maxH);
}

// Lays the legend's blocks into `columns` columns, top to bottom, never
// splitting a block; returns the lines per column.
int ScenePainter::flowLegend(int columns) {
  int total = 0, tallest = 0;
  for (const LegendBlock& b : blocks_) {
    total += b.lines;
    tallest = std::max(tallest, b.lines);
  }
  for (int perColumn = std::max(tallest, (total + columns - 1) / columns);; ++perColumn) {
    int column = 0, line = 0;
    for (LegendBlock& b : blocks_) {
      if (line + b.lines > perColumn) {
        ++column;
        line = 0;
      }
      b.column = column;
      b.line = line;
      line += b.lines;
    }
    if (column < columns) return perColumn;
  }
}

void ScenePainter::layout() {
  int unit = std::min(s_.width, s_.height);
  margin_ = std::max(6, unit / 60);
  oblique_ = s_.view == View::Oblique;
  // The title shrinks, then is cut, to fit the width.
  titleScale_ = std::clamp(unit / 250, 1, 4);
  title_ = s_.title;
  while (titleScale_ > 1 && textWidth(title_, titleScale_) > s_.width - 2 * margin_) --titleScale_;
  title_ = fitText(title_, titleScale_, s_.width - 2 * margin_);
  float top = title_.empty() ? float(margin_) : float(2 * margin_ + textHeight(titleScale_));
  if (top - margin_ > 0.5f * float(s_.height - 2 * margin_)) {  // the world comes first
    title_.clear();
    top = float(margin_);
  }

  // Legend entries for what the scene actually shows.
  bool anyBlockedFree = false;
  std::set<std::pair<int, int>> obstacleCells;
  for (const SceneObstacle& o : s_.obstacles)
    if (o.shape == ObstacleShape::Cell) obstacleCells.insert({o.cell.row, o.cell.col});
  for (int r = 1; r <= s_.rows && !s_.blocked.empty(); ++r)
    for (int c = 1; c <= s_.cols; ++c)
      if (s_.blocked[s_.cellIndex({r, c})] && !obstacleCells.count({r, c})) anyBlockedFree = true;
  auto hasRegion = [&](RegionKind k) {
    return std::any_of(s_.regions.begin(), s_.regions.end(),
                       [k](const SceneRegion& g) { return g.kind == k; });
  };
  auto any = [](const std::vector<bool>& v) {
    return std::find(v.begin(), v.end(), true) != v.end();
  };
  auto robotsHave = [&](auto member) {
    return std::any_of(s_.robots.begin(), s_.robots.end(),
                       [&](const SceneRobot& r) { return (r.*member).size() >= 2; });
  };
  auto entry = [this](LegendKind k, const char* label) { blocks_.push_back({k, label, 1}); };
  if (!s_.obstacles.empty()) entry(LegendKind::Obstacle, "obstacle");
  if (anyBlockedFree) entry(LegendKind::Blocked, "blocked cell");
  if (any(s_.slippery)) entry(LegendKind::Slippery, "slippery");
  if (hasRegion(RegionKind::Restricted)) entry(LegendKind::Restricted, "restricted zone");
  if (hasRegion(RegionKind::Target)) entry(LegendKind::Target, "target");
  if (hasRegion(RegionKind::Other)) entry(LegendKind::Region, "region");
  if (!s_.objects.empty()) entry(LegendKind::Object, "object");
  if (!s_.robots.empty()) entry(LegendKind::Robot, "robot");
  if (!s_.agents.empty()) entry(LegendKind::Agent, "agent");
  if (std::any_of(s_.agents.begin(), s_.agents.end(), [](const SceneAgent& a) { return a.trajectory.size() >= 2; }))
    entry(LegendKind::AgentTrajectory, "agent's trajectory");
  if (robotsHave(&SceneRobot::plannedPath)) entry(LegendKind::Planned, "planned path");
  if (robotsHave(&SceneRobot::trajectory)) entry(LegendKind::Trajectory, "trajectory");
  if (robotsHave(&SceneRobot::counterPath)) entry(LegendKind::Counter, "environment's answer");
  if (!s_.blocking.empty()) entry(LegendKind::Blocking, "blocks the leg");
  if (!s_.winningLayer.empty())  // header, ramp, ramp ends, "not in W"
    blocks_.push_back({LegendKind::Winning,
                       s_.winningName.empty() ? "winning set" : "winning set " + s_.winningName,
                       4});

  int ls = legendScale_ = std::clamp(unit / 300, 1, 3);
  int textW = textWidth("not in W", ls);
  for (const LegendBlock& b : blocks_)
    textW = std::max(textW, b.kind == LegendKind::Winning ? textWidth(b.label, ls) - 12 * ls
                                                          : textWidth(b.label, ls));
  legendColumnW_ = float(12 * ls + textW);  // swatch, gap, text
  float pad = float(5 * ls), gap = float(10 * ls), lineH = float(11 * ls);

  Viewport full{double(margin_), double(top), double(s_.width - margin_),
                double(s_.height - margin_)};
  proj_ = projectInto(full);
  world_ = full;
  showLegend_ = false;
  if (!s_.showLegend || blocks_.empty()) return finishLayout();

  // Beside the world in one column, or below it in as many as fit: whichever
  // leaves the world bigger.
  int rightLines = flowLegend(1);
  float rightW = 2 * pad + legendColumnW_, rightH = 2 * pad + rightLines * lineH;
  bool rightFits = rightW <= 0.45f * s_.width && top + rightH <= float(s_.height - margin_);
  int belowColumns = std::max(
      1, static_cast<int>((s_.width - 2 * margin_ - 2 * pad + gap) / (legendColumnW_ + gap)));
  int belowLines = flowLegend(belowColumns);
  int usedColumns = 1;
  for (const LegendBlock& b : blocks_) usedColumns = std::max(usedColumns, b.column + 1);
  float belowW = 2 * pad + usedColumns * legendColumnW_ + (usedColumns - 1) * gap;
  float belowH = 2 * pad + belowLines * lineH;
  bool belowFits =
      belowW <= float(s_.width - 2 * margin_) && belowH <= 0.45f * float(s_.height - margin_ - top);

  Viewport besideWorld{full.x0, full.y0, full.x1 - rightW - margin_, full.y1};
  Viewport belowWorld{full.x0, full.y0, full.x1, full.y1 - belowH - margin_};
  double besideScale = rightFits ? projectInto(besideWorld).scale() : 0.0;
  double belowScale = belowFits ? projectInto(belowWorld).scale() : 0.0;
  if (besideScale <= 0.0 && belowScale <= 0.0) return finishLayout();
  showLegend_ = true;
  legendColumnGap_ = gap;
  if (besideScale >= belowScale) {
    flowLegend(1);
    legendW_ = rightW;
    legendH_ = rightH;
    legendX0_ = float(s_.width - margin_) - rightW;
    legendY0_ = top;
    world_ = besideWorld;
    proj_ = projectInto(besideWorld);
  } else {
    flowLegend(belowColumns);
    legendW_ = belowW;
    legendH_ = belowH;
    legendX0_ = float(margin_);
    legendY0_ = float(s_.height - margin_) - belowH;
    world_ = belowWorld;
    proj_ = projectInto(belowWorld);
  }
  finishLayout();
}

void ScenePainter::finishLayout() {
  cellPx_ = static_cast<float>(proj_.scale() * s_.cellSize);
  labelScale_ = std::clamp(static_cast<int>(cellPx_ / 24.0f), 1, 3);
}

void ScenePainter::ground() {
  out_.setDepth(oblique_ ? DepthMode::Ground : DepthMode::None);
  if (detailed()) groundCells();
  else groundByBlocks();
  groundOverlays();
}

Rgba ScenePainter::cellFill(std::size_t i, int top) const {
  Rgba fill = kFreeCell;
  if (!s_.winningLayer.empty()) fill = s_.winningLayer[i] >= 0 ? rampColour(s_.winningLayer[i], top) : kNotWinning;
  if (!s_.blocked.empty() && s_.blocked[i]) fill = kBlocked;
  return fill;
}

void ScenePainter::groundCells() {
  int top = maxLayer();
  for (int r = 1; r <= s_.rows; ++r)
    for (int c = 1; c <= s_.cols; ++c) fillGround(cellSquare({r, c}), cellFill(s_.cellIndex({r, c}), top));
  for (const SceneRegion& g : s_.regions) {
    for (Cell c : g.cells) {
      if (g.kind == RegionKind::Restricted) {
        fillGround(cellSquare(c), kZoneFill);
        hatch(c);
      } else {
        fillGround(cellSquare(c), g.kind == RegionKind::Target ? kTargetFill : kRegionFill);
      }
    }
  }
  if (!s_.slippery.empty())
    for (int r = 1; r <= s_.rows; ++r)
      for (int c = 1; c <= s_.cols; ++c)
        if (s_.slippery[s_.cellIndex({r, c})]) waves({r, c});

  float gridW = std::max(1.0f, std::round(cellPx_ / 70.0f));
  double W = s_.cols * s_.cellSize, H = s_.rows * s_.cellSize;
  for (int c = 1; c < s_.cols; ++c)
    lineGround({c * s_.cellSize, 0}, {c * s_.cellSize, H}, gridW, kGrid);
  for (int r = 1; r < s_.rows; ++r)
    lineGround({0, r * s_.cellSize}, {W, r * s_.cellSize}, gridW, kGrid);
}

namespace {

// `over` composited onto the opaque `under` (its alpha scaled by `share`).
void blendOnto(float rgb[3], Rgba over, float share = 1.0f) {
  const float a = over.a / 255.0f * share;
  rgb[0] = rgb[0] * (1 - a) + over.r * a;
  rgb[1] = rgb[1] * (1 - a) + over.g * a;
  rgb[2] = rgb[2] * (1 - a) + over.b * a;
}

}  // namespace

void ScenePainter::groundByBlocks() {
  const std::size_t cells = std::size_t(s_.rows) * std::size_t(s_.cols);
  // What covers each cell besides its base colour, as bits.
  enum : std::uint8_t { kZone = 1, kTarget = 2, kOther = 4, kWall = 8 };
  std::vector<std::uint8_t> cover(cells, 0);
  for (const SceneRegion& g : s_.regions) {
    const std::uint8_t bit = g.kind == RegionKind::Restricted ? kZone : g.kind == RegionKind::Target ? kTarget : kOther;
    for (Cell c : g.cells)
      if (inGrid(s_, c)) cover[s_.cellIndex(c)] |= bit;
  }
  for (const SceneObstacle& o : s_.obstacles)
    if (o.shape == ObstacleShape::Cell && inGrid(s_, o.cell)) cover[s_.cellIndex(o.cell)] |= kWall;
  const int top = maxLayer();
  // The colour a cell shows at full detail, without the lines on it.
  auto shown = [&](std::size_t i, float rgb[3]) {
    const Rgba base = cover[i] & kWall ? kObstacle : cellFill(i, top);
    rgb[0] = base.r, rgb[1] = base.g, rgb[2] = base.b;
    if (cover[i] & kOther) blendOnto(rgb, kRegionFill);
    if (cover[i] & kTarget) blendOnto(rgb, kTargetFill);
    if (cover[i] & kZone) {
      blendOnto(rgb, kZoneFill);
      blendOnto(rgb, kZoneLine, 0.36f);   // the hatch's share of the cell
    }
    if (!s_.slippery.empty() && s_.slippery[i]) blendOnto(rgb, kSlippery, 0.3f);   // the waves'
  };
  // Blocks of b x b cells, b cells about a pixel.
  const int b = std::max(1, int(std::ceil(1.0f / std::max(cellPx_, 1e-6f))));
  const double side = s_.cellSize;
  auto fillBlocks = [&](int r0, int r1, int c0, int c1, Rgba colour) {
    const double x0 = (c0 - 1) * side, x1 = c1 * side, y0 = (s_.rows - r1) * side, y1 = (s_.rows - r0 + 1) * side;
    fillGround({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, colour);
  };
  for (int r0 = 1; r0 <= s_.rows; r0 += b) {
    const int r1 = std::min(s_.rows, r0 + b - 1);
    int runStart = 0;
    Rgba runColour{};
    for (int c0 = 1; c0 <= s_.cols; c0 += b) {
      const int c1 = std::min(s_.cols, c0 + b - 1);
      // In double: a block may hold 10^8 cells, where float sums stall.
      double sum[3] = {0, 0, 0};
      for (int r = r0; r <= r1; ++r)
        for (int c = c0; c <= c1; ++c) {
          float rgb[3];
          shown(s_.cellIndex({r, c}), rgb);
          sum[0] += rgb[0], sum[1] += rgb[1], sum[2] += rgb[2];
        }
      const double n = double(r1 - r0 + 1) * double(c1 - c0 + 1);
      auto channel = [n](double total) { return std::uint8_t(std::clamp(total / n + 0.5, 0.0, 255.0)); };
      const Rgba colour{channel(sum[0]), channel(sum[1]), channel(sum[2]), 255};
      if (runStart && colour == runColour) continue;
      if (runStart) fillBlocks(r0, r1, runStart, c0 - 1, runColour);
      runStart = c0;
      runColour = colour;
    }
    if (runStart) fillBlocks(r0, r1, runStart, s_.cols, runColour);
  }
}

void ScenePainter::groundOverlays() {
  float gridW = std::max(1.0f, std::round(cellPx_ / 70.0f));
  double W = s_.cols * s_.cellSize, H = s_.rows * s_.cellSize;
  if (!oblique_) {
    for (const SceneObstacle& o : s_.obstacles) {
      if (!detailed() && o.shape == ObstacleShape::Cell) continue;   // in the blocks

      std::vector<Point2> outline = obstacleOutline(s_, o);
      fillGround(outline, kObstacle);
      if (o.shape != ObstacleShape::Cell)
        for (std::size_t i = 0; i < outline.size(); ++i)
          lineGround(outline[i], outline[(i + 1) % outline.size()], 1.5f, kObstacleEdge);
    }
  }
  float border = gridW + 1.0f;
  lineGround({0, 0}, {W, 0}, border, kBorder);
  lineGround({W, 0}, {W, H}, border, kBorder);
  lineGround({W, H}, {0, H}, border, kBorder);
  lineGround({0, H}, {0, 0}, border, kBorder);

  float outlineW = std::max(2.0f, cellPx_ / 24.0f);
  for (const SceneRegion& g : s_.regions) {
    if (!detailed() && g.cells.size() > kOutlineCells) continue;   // its fill shows it
    Rgba line = g.kind == RegionKind::Restricted ? kZoneLine
                : g.kind == RegionKind::Target   ? kTargetLine
                                                 : kRegionLine;
    outlineRegion(g, g.kind == RegionKind::Target ? outlineW * 1.5f : outlineW, line);
  }

  // What blocks a refused mission's failing leg, over everything else on
  // the ground.
  if (!s_.blocking.empty()) outlineRegion(SceneRegion{"", s_.blocking, RegionKind::Other}, outlineW * 2.0f, kBlockingLine);

  float trajW = std::max(2.0f, cellPx_ / 14.0f), planW = std::max(2.0f, cellPx_ / 20.0f);
  for (const SceneAgent& a : s_.agents) polyline(a.trajectory, trajW, kAgentTrajectory, true);
  for (const SceneRobot& r : s_.robots) polyline(r.trajectory, trajW, kTrajectory, false);
  for (const SceneRobot& r : s_.robots) {
    if (r.plannedPath.size() < 2) continue;
    polyline(r.plannedPath, planW, kPlanned, true);
    arrowHead(r.plannedPath, planW, kPlanned);
  }
  // The counter-strategy's losing run, ending in a cross where it breaks a
  // G conjunct.
  for (const SceneRobot& r : s_.robots) {
    if (r.counterPath.empty()) continue;
    if (r.counterPath.size() >= 2) {
      polyline(r.counterPath, planW, kCounter, true);
      arrowHead(r.counterPath, planW, kCounter);
    }
    if (r.counterBreaks) {
      const Point2 e = r.counterPath.back();
      const double d = s_.cellSize * 0.3;
      polyline({{e.x - d, e.y - d}, {e.x + d, e.y + d}}, planW * 1.5f, kCounter, false);
      polyline({{e.x - d, e.y + d}, {e.x + d, e.y - d}}, planW * 1.5f, kCounter, false);
    }
  }
}

void ScenePainter::solids() {
  double side = objectSide();
  auto objectSquare = [side](Point2 c) {
    double h = side / 2;
    return std::vector<Point2>{
        {c.x - h, c.y - h}, {c.x + h, c.y - h}, {c.x + h, c.y + h}, {c.x - h, c.y + h}};
  };
  if (oblique_) {
    out_.setDepth(DepthMode::Solid);
    for (const SceneObstacle& o : s_.obstacles)
      if (detailed() || o.shape != ObstacleShape::Cell)   // else drawn flat, in the blocks
        prism(obstacleOutline(s_, o), 0.0, obstacleHeight(o), kObstacleTop, kObstacle);
    for (const SceneRobot& r : s_.robots)
      prism(circle(r.pose, r.radius, 32), 0.0, robotHeight(r), kRobot, kRobot);
    for (const SceneAgent& a : s_.agents)
      prism(circle(a.pose, a.radius, 32), 0.0, 1.8 * a.radius, kAgent, kAgent);
    for (const SceneObject& o : s_.objects) {
      const SceneRobot* holder = o.held ? robotNamed(o.holder) : nullptr;
      double base = holder ? robotHeight(*holder) : 0.0;
      prism(objectSquare(objectCentre(o)), base, base + side, kObject, kObject);
    }
    return;
  }
  out_.setDepth(DepthMode::None);
  float edge = std::max(1.5f, cellPx_ / 30.0f);
  for (const SceneRobot& r : s_.robots) {
    ScreenPoint c = proj_.apply(r.pose);
    float radius = static_cast<float>(r.radius * proj_.scale());
    out_.disc(c, radius, 48, kRobotEdge);
    out_.disc(c, std::max(0.0f, radius - edge), 48, kRobot);
  }
  for (const SceneAgent& a : s_.agents) {
    ScreenPoint c = proj_.apply(a.pose);
    float radius = static_cast<float>(a.radius * proj_.scale());
    out_.disc(c, radius, 48, kAgentEdge);
    out_.disc(c, std::max(0.0f, radius - edge), 48, kAgent);
  }
  for (const SceneObject& o : s_.objects) {
    std::vector<Point2> sq = objectSquare(objectCentre(o));
    fillGround(sq, kObjectEdge);
    ScreenPoint a = proj_.apply(sq[3]), b = proj_.apply(sq[1]);  // NW and SE corners
    out_.rect(a.x + edge, a.y + edge, b.x - edge, b.y - edge, kObject);
  }
}

void ScenePainter::labels() {
  out_.setDepth(DepthMode::None);
  int ls = labelScale_;
  float lineH = float((kGlyphHeight + 3) * ls);
  // Winning-set layer numbers in the lower-right corner of each cell (top view
  // only: in 3-D they would hide under the walls).
  if (!s_.winningLayer.empty() && s_.winningLayered && !oblique_ && cellPx_ >= 30.0f) {
    for (int r = 1; r <= s_.rows; ++r) {
      for (int c = 1; c <= s_.cols; ++c) {
        std::int32_t layer = s_.winningLayer[s_.cellIndex({r, c})];
        if (layer < 0 || (!s_.blocked.empty() && s_.blocked[s_.cellIndex({r, c})])) continue;
        std::vector<Point2> q = cellSquare({r, c});
        ScreenPoint se = proj_.apply(q[1]);
        std::string text = std::to_string(layer);
        out_.text(std::floor(se.x - textWidth(text, 1) - 3 * ls), std::floor(se.y - 7 - 3 * ls),
                  text, 1, kLayerText);
      }
    }
  }
  // Region names in the top-left corner of their first cell; regions sharing
  // that cell stack downwards.
  std::map<std::pair<int, int>, int> stacked;
  for (const SceneRegion& g : s_.regions) {
    if (g.cells.empty()) continue;
    Cell first = *std::min_element(g.cells.begin(), g.cells.end(), [](Cell a, Cell b) {
      return std::pair(a.row, a.col) < std::pair(b.row, b.col);
    });
    int slot = stacked[{first.row, first.col}]++;
    std::vector<Point2> q = cellSquare(first);
    double inset = 0.06 * s_.cellSize;
    ScreenPoint nw = proj_.apply({q[3].x + inset, q[3].y - inset});
    Rgba colour = g.kind == RegionKind::Restricted ? kZoneLine
                  : g.kind == RegionKind::Target   ? kTargetLine
                                                   : kRegionLine;
    labelAt(nw.x + ls, nw.y + ls + slot * lineH, g.name, ls, colour);
  }
  for (const SceneObject& o : s_.objects) {
    if (o.held) continue;  // its robot's label says enough
    Point2 c = objectCentre(o);
    ScreenPoint below =
        oblique_ ? proj_.apply(c, objectSide() * 2.2) : proj_.apply({c.x, c.y - objectSide() / 2});
    float w = float(textWidth(o.name, ls));
    labelAt(below.x - w / 2, oblique_ ? below.y - lineH : below.y + 2 * ls, o.name, ls,
            kObjectEdge);
  }
  for (const SceneRobot& r : s_.robots) {
    std::string name = r.name;
    for (const SceneObject& o : s_.objects)
      if (o.held && o.holder == r.name) name += "+" + o.name;
    float w = float(textWidth(name, ls)), h = float(textHeight(ls));
    float radius = float(r.radius * proj_.scale());
    if (oblique_) {
      ScreenPoint top = proj_.apply(r.pose, robotHeight(r) + objectSide() * 1.5);
      labelAt(top.x - w / 2, top.y - h - 2 * ls, name, ls, kRobotEdge);
    } else if (w <= 1.5f * radius && h <= radius) {
      ScreenPoint c = proj_.apply(r.pose);
      out_.text(std::floor(c.x - w / 2), std::floor(c.y - h / 2), name, ls, kWhite);
    } else {
      ScreenPoint c = proj_.apply(r.pose);
      labelAt(c.x + radius + 2 * ls, c.y - h / 2, name, ls, kRobotEdge);
    }
  }
  for (const SceneAgent& a : s_.agents) {
    float w = float(textWidth(a.name, ls)), h = float(textHeight(ls));
    float radius = float(a.radius * proj_.scale());
    if (oblique_) {
      ScreenPoint top = proj_.apply(a.pose, 1.8 * a.radius + objectSide() * 1.5);
      labelAt(top.x - w / 2, top.y - h - 2 * ls, a.name, ls, kAgentEdge);
    } else if (w <= 1.5f * radius && h <= radius) {
      ScreenPoint c = proj_.apply(a.pose);
      out_.text(std::floor(c.x - w / 2), std::floor(c.y - h / 2), a.name, ls, kWhite);
    } else {
      ScreenPoint c = proj_.apply(a.pose);
      labelAt(c.x + radius + 2 * ls, c.y - h / 2, a.name, ls, kAgentEdge);
    }
  }
  if (!title_.empty()) out_.text(float(margin_), float(margin_), title_, titleScale_, kText);
}

void ScenePainter::legend() {
  if (!showLegend_) return;
  out_.setDepth(DepthMode::None);
  int ls = legendScale_;
  float pad = float(5 * ls), sw = float(8 * ls), lineH = float(11 * ls);
  float x0 = legendX0_, y0 = legendY0_;
  out_.rect(x0, y0, x0 + legendW_, y0 + legendH_, kLegendEdge);
  out_.rect(x0 + 1, y0 + 1, x0 + legendW_ - 1, y0 + legendH_ - 1, kLegendFill);
  for (const LegendBlock& e : blocks_) {
    float x = x0 + pad + e.column * (legendColumnW_ + legendColumnGap_);
    float y = y0 + pad + e.line * lineH;
    float tx = x + sw + float(4 * ls);
    float sx0 = x, sy0 = y + ls * 0.5f, sx1 = x + sw, sy1 = sy0 + sw;
    float cx = (sx0 + sx1) / 2, cy = (sy0 + sy1) / 2;
    switch (e.kind) {
      case LegendKind::Obstacle: out_.rect(sx0, sy0, sx1, sy1, kObstacle); break;
      case LegendKind::Blocked: out_.rect(sx0, sy0, sx1, sy1, kBlocked); break;
      case LegendKind::Slippery:
        out_.rect(sx0, sy0, sx1, sy1, kFreeCell);
        for (int i = 0; i < 4; ++i)
          out_.segment({sx0 + i * sw / 4, cy + (i % 2 ? -ls : ls), 0},
                       {sx0 + (i + 1) * sw / 4, cy + (i % 2 ? ls : -ls), 0}, float(ls), kSlippery);
        break;
      case LegendKind::Restricted:
        out_.rect(sx0, sy0, sx1, sy1, kZoneLine);
        out_.rect(sx0 + ls, sy0 + ls, sx1 - ls, sy1 - ls, lerp(kWhite, kZoneFill, 0.25));
        out_.segment({sx0 + ls, sy1 - ls, 0}, {sx1 - ls, sy0 + ls, 0}, float(ls), kZoneLine);
        break;
      case LegendKind::Target:
        out_.rect(sx0, sy0, sx1, sy1, kTargetLine);
        out_.rect(sx0 + ls, sy0 + ls, sx1 - ls, sy1 - ls, lerp(kWhite, kTargetFill, 0.45));
        break;
      case LegendKind::Region:
        out_.rect(sx0, sy0, sx1, sy1, kRegionLine);
        out_.rect(sx0 + ls, sy0 + ls, sx1 - ls, sy1 - ls, lerp(kWhite, kRegionFill, 0.3));
        break;
      case LegendKind::Object:
        out_.rect(sx0 + ls, sy0 + ls, sx1 - ls, sy1 - ls, kObjectEdge);
        out_.rect(sx0 + 2 * ls, sy0 + 2 * ls, sx1 - 2 * ls, sy1 - 2 * ls, kObject);
        break;
      case LegendKind::Robot:
        out_.disc({cx, cy, 0}, sw / 2, 24, kRobotEdge);
        out_.disc({cx, cy, 0}, sw / 2 - ls, 24, kRobot);
        break;
      case LegendKind::Agent:
        out_.disc({cx, cy, 0}, sw / 2, 24, kAgentEdge);
        out_.disc({cx, cy, 0}, sw / 2 - ls, 24, kAgent);
        break;
      case LegendKind::AgentTrajectory:
        out_.segment({sx0, cy, 0}, {sx0 + sw * 0.4f, cy, 0}, float(ls) * 2.0f, kAgentTrajectory);
        out_.segment({sx0 + sw * 0.65f, cy, 0}, {sx1, cy, 0}, float(ls) * 2.0f, kAgentTrajectory);
        break;
      case LegendKind::Planned:
        out_.segment({sx0, cy, 0}, {sx0 + sw * 0.4f, cy, 0}, float(ls) * 1.5f, kPlanned);
        out_.segment({sx0 + sw * 0.65f, cy, 0}, {sx1, cy, 0}, float(ls) * 1.5f, kPlanned);
        break;
      case LegendKind::Trajectory:
        out_.segment({sx0, cy, 0}, {sx1, cy, 0}, float(ls) * 2.0f, kTrajectory);
        break;
      case LegendKind::Blocking:
        out_.rect(sx0, sy0, sx1, sy1, kBlockingLine);
        out_.rect(sx0 + 2 * ls, sy0 + 2 * ls, sx1 - 2 * ls, sy1 - 2 * ls, kFreeCell);
        break;
      case LegendKind::Counter:
        out_.segment({sx0, cy, 0}, {sx0 + sw * 0.4f, cy, 0}, float(ls) * 1.5f, kCounter);
        out_.segment({sx0 + sw * 0.65f, cy, 0}, {sx1, cy, 0}, float(ls) * 1.5f, kCounter);
        break;
      case LegendKind::Winning: {
        out_.text(x, y + ls, e.label, ls, kText);
        y += lineH;
        // One box per layer, the same colours as the cells.
        int top = std::max(0, maxLayer());
        float barW = legendColumnW_;
        for (int layer = 0; layer <= top; ++layer) {
          float bx0 = x + barW * layer / (top + 1), bx1 = x + barW * (layer + 1) / (top + 1);
          out_.rect(std::floor(bx0), y + ls, std::floor(bx1), y + ls + sw, rampColour(layer, top));
        }
        y += lineH;
        std::string first = "\u03930", last = "\u0393" + std::to_string(top);
        if (s_.winningLayered) {
          out_.text(x, y + ls, first, ls, kText);
          out_.text(x + barW - float(textWidth(last, ls)), y + ls, last, ls, kText);
        }
        y += lineH;
        out_.rect(x, y + ls * 0.5f, x + sw, y + ls * 0.5f + sw, kLegendEdge);
        out_.rect(x + ls, y + ls * 1.5f, x + sw - ls, y + ls * 0.5f + sw - ls, kNotWinning);
        out_.text(tx, y + ls, "not in W", ls, kText);
        continue;
      }
    }
    out_.text(tx, y + ls, e.label, ls, kText);
  }
}

PaintLayout ScenePainter::layoutSummary() const {
  PaintLayout l;
  l.world = world_;
  l.pixelsPerMetre = proj_.scale();
  l.title = title_;
  l.legendShown = showLegend_;
  if (showLegend_) {
    l.legend = {legendX0_, legendY0_, legendX0_ + legendW_, legendY0_ + legendH_};
    for (const LegendBlock& b : blocks_) l.legendLabels.push_back(b.label);
  }
  return l;
}

DrawList ScenePainter::paint() {
  layout();
  ground();
  solids();
  labels();
  legend();
  return out_.take();
}

}  // namespace

std::string validateScene(const Scene& s) {
  auto grid = [&] { return std::to_string(s.rows) + "x" + std::to_string(s.cols) + " grid"; };
  if (s.rows < 1 || s.cols < 1)
    return "scene: the grid needs at least one row and one column, got " + grid();
  if (!(s.cellSize > 0.0)) return "scene: the cell size must be positive";
  if (s.width < kMinImageSide || s.height < kMinImageSide || s.width > kMaxImageSide ||
      s.height > kMaxImageSide)
    return "scene: image size " + std::to_string(s.width) + "x" + std::to_string(s.height) +
           " is outside " + std::to_string(kMinImageSide) + ".." + std::to_string(kMaxImageSide) +
           " pixels";
  std::size_t cells = static_cast<std::size_t>(s.rows) * s.cols;
  auto layerSize = [&](const char* name, std::size_t n) -> std::string {
    if (n == 0 || n == cells) return "";
    return std::string("scene: layer '") + name + "' has " + std::to_string(n) + " cells, the " +
           grid() + " has " + std::to_string(cells);
  };
  for (auto msg : {layerSize("blocked", s.blocked.size()), layerSize("slippery", s.slippery.size()),
                   layerSize("winning", s.winningLayer.size())})
    if (!msg.empty()) return msg;
  for (std::size_t i = 0; i < s.winningLayer.size(); ++i)
    if (s.winningLayer[i] < -1)
      return "scene: winning layer " + std::to_string(s.winningLayer[i]) + " at cell " +
             cellText({int(i / s.cols) + 1, int(i % s.cols) + 1}) + " (layers are -1 or more)";
  for (const SceneObstacle& o : s.obstacles) {
    if (o.shape == ObstacleShape::Cell && !inGrid(s, o.cell))
      return "scene: obstacle cell " + cellText(o.cell) + " is outside the " + grid();
    if (o.shape == ObstacleShape::Box && !(o.sizeX > 0 && o.sizeY > 0))
      return "scene: a box obstacle needs a positive size";
    if (o.shape == ObstacleShape::Cylinder && !(o.radius > 0))
      return "scene: a cylinder obstacle needs a positive radius";
  }
  for (Cell c : s.blocking)
    if (!inGrid(s, c)) return "scene: blocking cell " + cellText(c) + " is outside the " + grid();
  for (const SceneRegion& g : s.regions)
    for (Cell c : g.cells)
      if (!inGrid(s, c))
        return "scene: region '" + g.name + "' cell " + cellText(c) + " is outside the " + grid();
  for (const SceneObject& o : s.objects) {
    if (o.held) {
      bool found = std::any_of(s.robots.begin(), s.robots.end(),
                               [&](const SceneRobot& r) { return r.name == o.holder; });
      if (!found)
        return "scene: object '" + o.name + "' is held by '" + o.holder + "', which is not a robot";
    } else if (!inGrid(s, o.cell)) {
      return "scene: object '" + o.name + "' cell " + cellText(o.cell) + " is outside the " +
             grid();
    }
  }
  for (const SceneRobot& r : s.robots)
    if (!(r.radius > 0)) return "scene: robot '" + r.name + "' needs a positive radius";
  return "";
}

PaintResult paintScene(const Scene& scene) {
  PaintResult result;
  result.error = validateScene(scene);
  if (!result.error.empty()) return result;
  ScenePainter painter(scene);
  result.drawList = painter.paint();
  result.layout = painter.layoutSummary();
  result.ok = true;
  return result;
}

}  // namespace btsynth::render
