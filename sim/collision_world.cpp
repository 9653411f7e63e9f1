#include "sim/collision_world.hpp"

#include <btBulletCollisionCommon.h>

#include <algorithm>

namespace ob::sim {
namespace {

btVector3 bt(const Eigen::Vector3d& v) {
  return btVector3(static_cast<btScalar>(v.x()), static_cast<btScalar>(v.y()), static_cast<btScalar>(v.z()));
}

//! Closest hit, but without ClosestRayResultCallback's hit point and normal bookkeeping.
struct ClosestHit : btCollisionWorld::RayResultCallback {
  btScalar addSingleResult(btCollisionWorld::LocalRayResult& r, bool /*normal_in_world*/) override {
    m_closestHitFraction = r.m_hitFraction;
    m_collisionObject = r.m_collisionObject;
    return r.m_hitFraction;
  }
  void reset(int mask) {
    m_closestHitFraction = 1;
    m_collisionObject = nullptr;
    m_collisionFilterGroup = -1;
    m_collisionFilterMask = mask;
  }
};

struct PenetrationCollector : btCollisionWorld::ContactResultCallback {
  const btCollisionObject* self = nullptr;
  std::vector<std::uint32_t> ids;
  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int, int,
                           const btCollisionObjectWrapper* b, int, int) override {
    if (cp.getDistance() >= 0) return 0;  // within the contact threshold, but not touching
    const btCollisionObject* other =
        a->getCollisionObject() == self ? b->getCollisionObject() : a->getCollisionObject();
    ids.push_back(static_cast<std::uint32_t>(other->getUserIndex()));
    return 0;
  }
};

}  // namespace

struct CollisionWorld::Impl {
  // Order matters for destruction: objects and shapes go before the world's machinery.
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &config};

  struct Body {
    std::vector<btScalar> vertices;  // xyz per vertex
    std::vector<int> indices;
    std::unique_ptr<btTriangleIndexVertexArray> mesh;
    std::unique_ptr<btBvhTriangleMeshShape> shape;
    std::unique_ptr<btCollisionObject> object;
  };
  std::vector<std::unique_ptr<Body>> bodies;
  std::size_t triangles = 0;

  ~Impl() {
    for (auto& b : bodies) world.removeCollisionObject(b->object.get());
  }
};

CollisionWorld::CollisionWorld(const Scene& scene, int groups) : impl_(std::make_unique<Impl>()) {
  for (const SceneObject& o : scene.objects()) {
    if (o.mesh.empty() || (o.info.group & groups) == 0) continue;
    auto body = std::make_unique<Impl::Body>();
    body->vertices.reserve(o.mesh.positions.size() * 3);
    for (const auto& p : o.mesh.positions) {
      body->vertices.push_back(p.x());
      body->vertices.push_back(p.y());
      body->vertices.push_back(p.z());
    }
    body->indices.assign(o.mesh.indices.begin(), o.mesh.indices.end());
    body->mesh = std::make_unique<btTriangleIndexVertexArray>(
        static_cast<int>(o.mesh.triangleCount()), body->indices.data(), 3 * static_cast<int>(sizeof(int)),
        static_cast<int>(o.mesh.vertexCount()), body->vertices.data(),
        3 * static_cast<int>(sizeof(btScalar)));
    body->shape =
        std::make_unique<btBvhTriangleMeshShape>(body->mesh.get(), /*useQuantizedAabbCompression=*/true);
    body->object = std::make_unique<btCollisionObject>();
    body->object->setCollisionShape(body->shape.get());
    body->object->setUserIndex(static_cast<int>(o.info.id));
    impl_->world.addCollisionObject(body->object.get(), o.info.group,
                                    kGroupRobot | kGroupSolid | kGroupVegetation | kGroupGround);
    impl_->triangles += o.mesh.triangleCount();
    impl_->bodies.push_back(std::move(body));
  }
  impl_->world.updateAabbs();
  // The broadphase's tree was grown one insertion at a time and nothing moves after this: a
  // top-down rebuild gives every ray a shallower walk (BM_Lms111ScanInGrass 231 -> 211 us). The
  // same objects are tested and the closest hit wins, so every distance is as before; only an
  // exact tie of two objects' hits could name the other object (the first one met wins).
  impl_->broadphase.optimize();
}

CollisionWorld::~CollisionWorld() = default;

RayHit CollisionWorld::castRay(const Ray& ray, int group_mask) const {
  ClosestHit cb;
  cb.reset(group_mask);
  impl_->world.rayTest(bt(ray.origin), bt(ray.origin + ray.direction * ray.max_range), cb);
  RayHit h;
  if (cb.hasHit()) {
    h.hit = true;
    h.distance = static_cast<double>(cb.m_closestHitFraction) * ray.max_range;
    h.object_id = static_cast<std::uint32_t>(cb.m_collisionObject->getUserIndex());
  }
  return h;
}

void CollisionWorld::castRays(const std::vector<Ray>& rays, int group_mask, std::vector<RayHit>& hits) const {
  hits.resize(rays.size());
  ClosestHit cb;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const Ray& ray = rays[i];
    cb.reset(group_mask);
    impl_->world.rayTest(bt(ray.origin), bt(ray.origin + ray.direction * ray.max_range), cb);
    RayHit& h = hits[i];
    h = RayHit{};
    if (cb.hasHit()) {
      h.hit = true;
      h.distance = static_cast<double>(cb.m_closestHitFraction) * ray.max_range;
      h.object_id = static_cast<std::uint32_t>(cb.m_collisionObject->getUserIndex());
    }
  }
}

std::vector<std::uint32_t> CollisionWorld::boxContacts(const Eigen::Isometry3d& pose,
                                                       const Eigen::Vector3d& half_extents,
                                                       int group_mask) const {
  btBoxShape box(bt(half_extents));
  box.setMargin(static_cast<btScalar>(0.001));  // btBoxShape keeps its outer extents; 1 mm rounded edges
  btCollisionObject probe;
  probe.setCollisionShape(&box);
  btTransform t;
  const Eigen::Matrix3d r = pose.rotation();
  t.setBasis(btMatrix3x3(
      static_cast<btScalar>(r(0, 0)), static_cast<btScalar>(r(0, 1)), static_cast<btScalar>(r(0, 2)),
      static_cast<btScalar>(r(1, 0)), static_cast<btScalar>(r(1, 1)), static_cast<btScalar>(r(1, 2)),
      static_cast<btScalar>(r(2, 0)), static_cast<btScalar>(r(2, 1)), static_cast<btScalar>(r(2, 2))));
  t.setOrigin(bt(pose.translation()));
  probe.setWorldTransform(t);
  PenetrationCollector cb;
  cb.self = &probe;
  cb.m_collisionFilterGroup = kGroupRobot;
  cb.m_collisionFilterMask = group_mask;
  impl_->world.contactTest(&probe, cb);
  std::sort(cb.ids.begin(), cb.ids.end());
  cb.ids.erase(std::unique(cb.ids.begin(), cb.ids.end()), cb.ids.end());
  return cb.ids;
}

std::size_t CollisionWorld::objectCount() const { return impl_->bodies.size(); }
std::size_t CollisionWorld::triangleCount() const { return impl_->triangles; }

}  // namespace ob::sim
