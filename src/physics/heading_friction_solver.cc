#include "physics/heading_friction_solver.h"

#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

namespace wearlab::physics {
namespace {

// the heading of multibody `body` in the world: its base's x axis
btVector3 base_heading(const btMultiBody& body) {
  return quatRotate(body.getWorldToBaseRot().inverse(), btVector3(1, 0, 0));
}

// the friction rows of a contact with normal `n`: along `heading` projected onto the contact
// plane, and across it (Bullet's btPlaneSpace1 where the heading is normal to the plane)
void heading_rows(const btVector3& heading, const btVector3& n, btVector3& along,
                  btVector3& across) {
  along = heading - n * heading.dot(n);
  if (along.length2() < btScalar(1e-12)) {
    btPlaneSpace1(n, along, across);
    return;
  }
  along.normalize();
  across = n.cross(along);
}

}  // namespace

void HeadingFrictionSolver::convertContacts(btPersistentManifold** manifolds, int count,
                                            const btContactSolverInfo& info) {
  for (int i = 0; i < count; ++i) convert_manifold(manifolds[i], info);
  // the multibody constraints (joint limits, rotors, motors) as Bullet converts them
  btMultiBodyConstraintSolver::convertContacts(manifolds, 0, info);
}

void HeadingFrictionSolver::convert_manifold(btPersistentManifold* manifold,
                                             const btContactSolverInfo& info) {
  const btMultiBodyLinkCollider* link_a = btMultiBodyLinkCollider::upcast(manifold->getBody0());
  const btMultiBodyLinkCollider* link_b = btMultiBodyLinkCollider::upcast(manifold->getBody1());
  if (link_a == nullptr && link_b == nullptr) {
    convertContact(manifold, info);
    return;
  }
  btMultiBody* body_a = link_a != nullptr ? link_a->m_multiBody : nullptr;
  btMultiBody* body_b = link_b != nullptr ? link_b->m_multiBody : nullptr;
  auto* object_a = const_cast<btCollisionObject*>(manifold->getBody0());
  auto* object_b = const_cast<btCollisionObject*>(manifold->getBody1());
  const int solver_a = body_a != nullptr ? -1 : getOrInitSolverBody(*object_a, info.m_timeStep);
  const int solver_b = body_b != nullptr ? -1 : getOrInitSolverBody(*object_b, info.m_timeStep);
  // one heading for every point of the manifold: the base does not move within the conversion
  const btVector3 heading = base_heading(body_a != nullptr ? *body_a : *body_b);

  for (int p = 0; p < manifold->getNumContacts(); ++p) {
    btManifoldPoint& cp = manifold->getContactPoint(p);
    if (cp.getDistance() > manifold->getContactProcessingThreshold()) {
      // a point out of reach this step starts its next contact without a warm start
      cp.m_appliedImpulse = 0;
      cp.m_prevRHS = 0;
      continue;
    }
    // the normal row, as Bullet sets it up
    const int friction_index = m_multiBodyNormalContactConstraints.size();
    btMultiBodySolverConstraint& normal =
        m_multiBodyNormalContactConstraints.expandNonInitializing();
    normal.m_orgConstraint = nullptr;
    normal.m_orgDofIndex = -1;
    normal.m_solverBodyIdA = solver_a;
    normal.m_solverBodyIdB = solver_b;
    normal.m_multiBodyA = body_a;
    if (body_a != nullptr) normal.m_linkA = link_a->m_link;
    normal.m_multiBodyB = body_b;
    if (body_b != nullptr) normal.m_linkB = link_b->m_link;
    normal.m_originalContactPoint = &cp;
    btScalar relaxation = 0;
    setupMultiBodyContactConstraint(normal, cp.m_normalWorldOnB, cp.m_appliedImpulse, cp, info,
                                    relaxation, false);
    normal.m_frictionIndex = m_multiBodyFrictionContactConstraints.size();

    // the two friction rows along and across the heading, warm-started with last step's
    // friction impulse resolved onto them (a new point has none)
    btVector3 along, across;
    heading_rows(heading, cp.m_normalWorldOnB, along, across);
    const btVector3 lateral_n_s = cp.m_appliedImpulseLateral1 * cp.m_lateralFrictionDir1 +
                                  cp.m_appliedImpulseLateral2 * cp.m_lateralFrictionDir2;
    cp.m_lateralFrictionDir1 = along;
    cp.m_lateralFrictionDir2 = across;
    cp.m_appliedImpulseLateral1 = lateral_n_s.dot(along);
    cp.m_appliedImpulseLateral2 = lateral_n_s.dot(across);
    addMultiBodyFrictionConstraint(along, cp.m_appliedImpulseLateral1, manifold, friction_index, cp,
                                   object_a, object_b, relaxation, info);
    addMultiBodyFrictionConstraint(across, cp.m_appliedImpulseLateral2, manifold, friction_index,
                                   cp, object_a, object_b, relaxation, info);
  }
}

}  // namespace wearlab::physics
