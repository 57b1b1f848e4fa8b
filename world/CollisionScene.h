// SPDX-License-Identifier: GPL-3.0-or-later
// The FCL side of the world: one fcl::CollisionObjectd per obstacle (a box or
// cylinder prism through z in [-1, 1]) in a dynamic AABB tree broad phase, and
// the robot's footprint as an FCL cylinder (at a point) or capsule (swept along
// a segment). This is the only place that includes FCL, so its templates are
// compiled once (world/CollisionScene.cpp) and GridWorld.h stays light.
//
// Every narrow-phase call goes through one pair test, in one argument order,
// so a cell answered obstacle by obstacle while building and one answered
// through the broad phase after a removal get bit-identical answers.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "world/Obstacle.h"

namespace btsynth::world {

// Two footprints (cylinders of radius ra at a and rb at b) in contact, as
// FCL's narrow phase answers it: the executor's test of the robot against
// an environment agent each tick.
bool footprintsTouch(const Eigen::Vector2d& a, double ra, const Eigen::Vector2d& b, double rb);

class CollisionScene {
 public:
  // `footprintRadius` is the robot radius already inflated by the touching
  // epsilon (world/README.md); `contactTolerance` is FCL's MPR tolerance and
  // must stay below that epsilon, or a footprint that overlaps an obstacle by
  // less than the tolerance reads as free. `cellSize` sizes the move capsules.
  CollisionScene(double footprintRadius, double contactTolerance, double cellSize);
  ~CollisionScene();
  CollisionScene(CollisionScene&&) noexcept;
  CollisionScene& operator=(CollisionScene&&) noexcept;

  // Obstacles, keyed by their id (dense, never reused).
  void insert(ObstacleId id, const ObstacleShape& shape);
  void insertMany(ObstacleId firstId, const std::vector<ObstacleShape>& shapes);   // one tree build
  void erase(ObstacleId id);

  // Against one obstacle: building only ever adds obstacles, and an added
  // obstacle can only block, so each cell needs testing against the new one.
  bool diskTouches(ObstacleId id, const Eigen::Vector2d& centre) const;
  bool capsuleTouches(ObstacleId id, const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;

  // Against every live obstacle, through the broad phase.
  std::optional<ObstacleId> firstDiskContact(const Eigen::Vector2d& centre) const;  // lowest id
  bool anyDiskContact(const Eigen::Vector2d& centre) const;
  bool anyCapsuleContact(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;

  uint64_t narrowPhaseQueries() const;
  size_t liveObstacles() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace btsynth::world
