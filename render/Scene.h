// SPDX-License-Identifier: GPL-3.0-or-later
// What a snapshot shows, as plain data. The interpreter fills a Scene from the
// world, the robots and a winning set; the painter never looks further, so this
// header depends on no other folder of the project.
//
// Frames (LANGUAGE.md, "World"): cells are (row, col), 1-based, row 1 at the
// top. World coordinates are metres with the origin at the outer corner of cell
// (rows, 1), x along the columns, y towards row 1, z up; the centre of cell
// (r, c) is ((c - 0.5) s, (rows - r + 0.5) s) for cell side s.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace btsynth::render {

struct Cell {
  int row = 1;
  int col = 1;
  friend bool operator==(const Cell&, const Cell&) = default;
};

struct Point2 {
  double x = 0.0;
  double y = 0.0;
  friend bool operator==(const Point2&, const Point2&) = default;
};

enum class ObstacleShape { Cell, Box, Cylinder };

// One obstacle's real collision geometry, so that free-form boxes and cylinders
// are drawn as they are, not as the cells they block.
struct SceneObstacle {
  ObstacleShape shape = ObstacleShape::Cell;
  Cell cell;           // Cell: the whole cell
  Point2 centre;       // Box, Cylinder: world metres
  double sizeX = 0.0;  // Box: extent along its own x before yaw
  double sizeY = 0.0;
  double yawDeg = 0.0;  // Box: counter-clockwise, seen from above
  double radius = 0.0;  // Cylinder
  double height = 0.0;  // extrusion in the 3-D view; 0 = 0.6 cell sides

  static SceneObstacle atCell(Cell c) {
    SceneObstacle o;
    o.cell = c;
    return o;
  }
  static SceneObstacle box(Point2 centre, double sizeX, double sizeY, double yawDeg = 0.0) {
    SceneObstacle o;
    o.shape = ObstacleShape::Box;
    o.centre = centre;
    o.sizeX = sizeX;
    o.sizeY = sizeY;
    o.yawDeg = yawDeg;
    return o;
  }
  static SceneObstacle cylinder(Point2 centre, double radius) {
    SceneObstacle o;
    o.shape = ObstacleShape::Cylinder;
    o.centre = centre;
    o.radius = radius;
    return o;
  }
};

// Restricted zones are drawn red and hatched (the mission keeps out of them);
// targets are outlined green (the mission goes there); others are waypoints.
enum class RegionKind { Restricted, Target, Other };

struct SceneRegion {
  std::string name;
  std::vector<Cell> cells;
  RegionKind kind = RegionKind::Other;
};

struct SceneObject {
  std::string name;
  bool held = false;  // held objects ride on the robot named by holder
  std::string holder;
  Cell cell;  // where it lies when not held
};

// A robot with the planned path ahead of it and the trajectory walked so far,
// both polylines in world metres. There may be several robots in one world.
struct SceneRobot {
  std::string name;
  Point2 pose;
  double radius = 0.3;
  std::vector<Point2> plannedPath;
  std::vector<Point2> trajectory;
  // A refused mission's counter-strategy (snapshot ... with winning NAME):
  // the losing run from its start, slides included; `counterBreaks`: it
  // ends where a G conjunct fails (marked), else it repeats for ever.
  std::vector<Point2> counterPath;
  bool counterBreaks = false;
};

// An agent the environment moves (issue 12): its footprint where it is now
// and the cells it walked, a polyline in world metres.
struct SceneAgent {
  std::string name;
  Point2 pose;
  double radius = 0.3;
  std::vector<Point2> trajectory;
};

// `top` is the plan view; `oblique` is the 3-D view (snapshot ... view 3d) with
// obstacles extruded, seen from the south-west, above.
enum class View { Top, Oblique };

struct Scene {
  int rows = 0;
  int cols = 0;
  double cellSize = 1.0;  // metres

  // Per-cell layers, row-major: cell (r, c) is element (r-1)*cols + (c-1).
  // An empty vector means the layer is absent (nothing blocked, nothing
  // slippery, no winning set drawn).
  std::vector<bool> blocked;  // the footprint at the centre collides
  std::vector<bool> slippery;
  std::vector<std::int32_t> winningLayer;  // Γ layer of the cell; -1 = not in W
  std::string winningName;                 // e.g. "phi1", shown in the legend
  bool winningLayered = true;              // false: W only (one shade, no layer numbers)
  // A refused mission's failing leg: the cells its reason blames (the
  // zone cells that cut its way, the ice that slides it off), outlined.
  std::vector<Cell> blocking;

  std::vector<SceneObstacle> obstacles;
  std::vector<SceneRegion> regions;
  std::vector<SceneObject> objects;
  std::vector<SceneRobot> robots;
  std::vector<SceneAgent> agents;

  std::string title;
  View view = View::Top;
  int width = 800;  // image size in pixels
  int height = 600;
  bool showLegend = true;

  std::size_t cellIndex(Cell c) const {
    return static_cast<std::size_t>(c.row - 1) * static_cast<std::size_t>(cols) +
           static_cast<std::size_t>(c.col - 1);
  }
  // Centre of a cell in world metres (the formula of LANGUAGE.md).
  Point2 cellCentre(Cell c) const {
    return {(c.col - 0.5) * cellSize, (rows - c.row + 0.5) * cellSize};
  }
};

}  // namespace btsynth::render
