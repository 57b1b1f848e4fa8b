// SPDX-License-Identifier: GPL-3.0-or-later
#include "world/CollisionScene.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>

#include <Eigen/Geometry>
#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

namespace btsynth::world {

namespace {

// Obstacles are prisms through z in [-1, 1]. The footprint cylinder and the
// move capsule lie at z = 0 and their z = 0 slices (the disk, the stadium) are
// their widest, so a prism is touched exactly when its 2-D shape is: the 3-D
// test is the 2-D one, whatever the heights (world/README.md).
constexpr double kPrismHeight = 2.0;
constexpr double kFootprintHeight = 1.0;

double pointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

fcl::Transform3d planarTransform(const Eigen::Vector2d& at, double yawRad) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  if (yawRad != 0) tf.linear() = Eigen::AngleAxisd(yawRad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  tf.translation() = Eigen::Vector3d(at.x(), at.y(), 0);
  return tf;
}

}  // namespace

struct CollisionScene::Impl {
  struct Entry {
    std::shared_ptr<fcl::CollisionGeometryd> geometry;
    std::unique_ptr<fcl::CollisionObjectd> object;   // in the manager while live
    Aabb2 bounds;
    Eigen::Vector2d circleCentre{0, 0};
    double circleRadius = 0;
  };

  // The footprint at a point (a == b, the cylinder) or swept from a to b (the
  // capsule), posed once and then tested against any number of obstacles.
  struct Query {
    Eigen::Vector2d a{0, 0}, b{0, 0};
    Aabb2 bounds;
    std::shared_ptr<fcl::CollisionGeometryd> geometry;
    fcl::Transform3d tf = fcl::Transform3d::Identity();
  };

  struct Search {
    const Impl* self = nullptr;
    const Query* query = nullptr;
    const fcl::CollisionObjectd* queryObject = nullptr;
    bool wantLowest = false;               // else stop at the first contact
    std::optional<ObstacleId> hit;
  };

  double radius_;
  double tolerance_;
  double cellSize_;
  double slack_;     // the bounding-circle filter rejects only clear misses
  std::shared_ptr<fcl::CollisionGeometryd> footprint_;
  std::shared_ptr<fcl::CollisionGeometryd> capsuleStraight_, capsuleDiagonal_;
  std::vector<Entry> entries_;           // by id; dead ones hold no FCL object
  size_t live_ = 0;
  fcl::DynamicAABBTreeCollisionManagerd manager_;
  mutable uint64_t queries_ = 0;

  Impl(double radius, double tolerance, double cellSize)
      : radius_(radius),
        tolerance_(tolerance),
        cellSize_(cellSize),
        slack_(1e-9 * cellSize),
        footprint_(std::make_shared<fcl::Cylinderd>(radius, kFootprintHeight)),
        capsuleStraight_(std::make_shared<fcl::Capsuled>(radius, cellSize)),
        capsuleDiagonal_(std::make_shared<fcl::Capsuled>(radius, cellSize * std::sqrt(2.0))) {}

  Entry& makeEntry(ObstacleId id, const ObstacleShape& shape) {
    if (entries_.size() <= id) entries_.resize(size_t(id) + 1);
    Entry& e = entries_[id];
    assert(!e.object && "obstacle id inserted twice");
    if (shape.kind == ObstacleShape::Kind::Disk) {
      e.geometry = std::make_shared<fcl::Cylinderd>(shape.radius, kPrismHeight);
    } else {
      e.geometry = std::make_shared<fcl::Boxd>(2 * shape.halfExtent.x(), 2 * shape.halfExtent.y(), kPrismHeight);
    }
    e.object = std::make_unique<fcl::CollisionObjectd>(e.geometry, planarTransform(shape.centre, shape.yawRad));
    e.object->setUserData(reinterpret_cast<void*>(uintptr_t(id)));
    e.bounds = shapeBounds(shape);
    e.circleCentre = shape.centre;
    e.circleRadius = shapeBoundingRadius(shape);
    ++live_;
    return e;
  }

  Query disk(const Eigen::Vector2d& c) const {
    Query q;
    q.a = q.b = c;
    q.bounds = Aabb2{c, c}.inflated(radius_);
    q.geometry = footprint_;
    q.tf = planarTransform(c, 0);
    return q;
  }

  Query capsule(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
    const Eigen::Vector2d d = b - a;
    const double len = d.norm();
    if (len == 0) return disk(a);
    Query q;
    q.a = a;
    q.b = b;
    q.bounds = Aabb2{a.cwiseMin(b), a.cwiseMax(b)}.inflated(radius_);
    // Grid moves come in two lengths; share their geometry. A centre far from
    // the origin carries rounding of a few ulps of its coordinates, so match
    // lengths to that and no looser: other segments get their own capsule.
    const double tol = 1e-15 * (a.lpNorm<Eigen::Infinity>() + b.lpNorm<Eigen::Infinity>() + cellSize_);
    if (std::abs(len - cellSize_) <= tol) {
      q.geometry = capsuleStraight_;
    } else if (std::abs(len - cellSize_ * std::sqrt(2.0)) <= tol) {
      q.geometry = capsuleDiagonal_;
    } else {
      q.geometry = std::make_shared<fcl::Capsuled>(radius_, len);
    }
    // FCL's capsule lies along its own z axis: send that along the move and
    // its y up, so the capsule stays centred on the plane z = 0.
    const Eigen::Vector3d u(d.x() / len, d.y() / len, 0), up(0, 0, 1);
    q.tf.linear().col(0) = up.cross(u);
    q.tf.linear().col(1) = up;
    q.tf.linear().col(2) = u;
    const Eigen::Vector2d mid = 0.5 * (a + b);
    q.tf.translation() = Eigen::Vector3d(mid.x(), mid.y(), 0);
    return q;
  }

  // The one pair test. Two cheap exact filters first (bounding boxes, then the
  // obstacle's bounding circle against the query segment), so a pair FCL
  // could only answer "no" never reaches the narrow phase.
  bool touches(const Query& q, const Entry& e) const {
    if (!q.bounds.overlaps(e.bounds)) return false;
    if (pointSegmentDistance(e.circleCentre, q.a, q.b) > radius_ + e.circleRadius + slack_) return false;
    ++queries_;
    fcl::CollisionRequestd request;
    // The default (1e-6) would miss the touching epsilon's overlap.
    request.gjk_tolerance = tolerance_;
    fcl::CollisionResultd result;
    fcl::collide(q.geometry.get(), q.tf, e.geometry.get(), e.object->getTransform(), request, result);
    return result.isCollision();
  }

  static bool onCandidate(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data) {
    auto* s = static_cast<Search*>(data);
    const fcl::CollisionObjectd* other = o1 == s->queryObject ? o2 : o1;
    const auto id = ObstacleId(reinterpret_cast<uintptr_t>(other->getUserData()));
    if (s->hit && id >= *s->hit) return false;
    if (!s->self->touches(*s->query, s->self->entries_[id])) return false;
    s->hit = id;
    return !s->wantLowest;
  }

  std::optional<ObstacleId> search(const Query& q, bool wantLowest) const {
    if (live_ == 0) return std::nullopt;
    fcl::CollisionObjectd object(q.geometry, q.tf);
    Search s{this, &q, &object, wantLowest, std::nullopt};
    manager_.collide(&object, &s, &Impl::onCandidate);
    return s.hit;
  }
};

CollisionScene::CollisionScene(double footprintRadius, double contactTolerance, double cellSize)
    : impl_(std::make_unique<Impl>(footprintRadius, contactTolerance, cellSize)) {}
CollisionScene::~CollisionScene() = default;
CollisionScene::CollisionScene(CollisionScene&&) noexcept = default;
CollisionScene& CollisionScene::operator=(CollisionScene&&) noexcept = default;

void CollisionScene::insert(ObstacleId id, const ObstacleShape& shape) {
  Impl::Entry& e = impl_->makeEntry(id, shape);
  impl_->manager_.registerObject(e.object.get());
  impl_->manager_.setup();
}

void CollisionScene::insertMany(ObstacleId firstId, const std::vector<ObstacleShape>& shapes) {
  std::vector<fcl::CollisionObjectd*> objects;
  objects.reserve(shapes.size());
  for (size_t i = 0; i < shapes.size(); ++i) {
    objects.push_back(impl_->makeEntry(ObstacleId(firstId + i), shapes[i]).object.get());
  }
  // Into an empty manager registerObjects builds the tree top-down in one
  // go. A batch at least as large as what is there is built the same way,
  // with everything else: inserted one by one (and setup()'s rebalancing)
  // the tree degrades, and a wall of 7*10^5 cells took 187 s and 1.7 GB.
  // Batches that double the scene cost O(n log n) in all.
  const size_t before = impl_->live_ - shapes.size();
  if (before > 0 && shapes.size() >= before) {
    impl_->manager_.clear();
    for (size_t id = 0; id < firstId; ++id)
      if (impl_->entries_[id].object) objects.push_back(impl_->entries_[id].object.get());
  }
  impl_->manager_.registerObjects(objects);
  impl_->manager_.setup();
}

void CollisionScene::erase(ObstacleId id) {
  assert(id < impl_->entries_.size() && impl_->entries_[id].object && "erasing a dead obstacle");
  Impl::Entry& e = impl_->entries_[id];
  impl_->manager_.unregisterObject(e.object.get());
  e.object.reset();
  e.geometry.reset();
  --impl_->live_;
}

bool CollisionScene::diskTouches(ObstacleId id, const Eigen::Vector2d& centre) const {
  return impl_->touches(impl_->disk(centre), impl_->entries_[id]);
}

bool CollisionScene::capsuleTouches(ObstacleId id, const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  return impl_->touches(impl_->capsule(a, b), impl_->entries_[id]);
}

std::optional<ObstacleId> CollisionScene::firstDiskContact(const Eigen::Vector2d& centre) const {
  return impl_->search(impl_->disk(centre), /*wantLowest=*/true);
}

bool CollisionScene::anyDiskContact(const Eigen::Vector2d& centre) const {
  return impl_->search(impl_->disk(centre), /*wantLowest=*/false).has_value();
}

bool CollisionScene::anyCapsuleContact(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  return impl_->search(impl_->capsule(a, b), /*wantLowest=*/false).has_value();
}

uint64_t CollisionScene::narrowPhaseQueries() const { return impl_->queries_; }
size_t CollisionScene::liveObstacles() const { return impl_->live_; }

bool footprintsTouch(const Eigen::Vector2d& a, double ra, const Eigen::Vector2d& b, double rb) {
  const fcl::Cylinderd ca(ra, kFootprintHeight), cb(rb, kFootprintHeight);
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(&ca, planarTransform(a, 0), &cb, planarTransform(b, 0), request, result);
  return result.isCollision();
}

}  // namespace btsynth::world
