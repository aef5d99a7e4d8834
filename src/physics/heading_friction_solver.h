#pragma once
/// Bullet's multibody constraint solver with each contact's two friction rows laid along the
/// robot's heading and across it, instead of along the world's axes.
///
/// Bullet's multibody solver sets every contact's friction directions from the contact normal
/// alone (btPlaneSpace1): on a level ground they are the world's x and y, whatever the robot's
/// heading, and it overwrites directions set beforehand, so Bullet's own friction-direction
/// caching cannot turn them. Its implicit friction cone then clips the two rows' impulses
/// together, but each row is updated with its own effective mass, so where a paw slips the
/// friction it finds depends on how the rows lie against the leg's effective mass: the
/// simulated robot walked differently at different headings, and a walk without steering
/// turned until it ran along a diagonal of the world's axes (docs/physics.md, "Friction rows").
/// Rows that turn with the robot make a trial the same at every heading.

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>

namespace wearlab::physics {

/// A btMultiBodyConstraintSolver whose contact rows are Bullet's, but whose friction rows lie
/// along the heading of the multibody in the contact (its base's x axis projected onto the
/// contact plane) and across it; the warm start's friction impulse is carried from the rows of
/// the step before to the new ones. Rolling and spinning friction rows are not built: wearlab
/// gives no collider a rolling or spinning friction coefficient.
class HeadingFrictionSolver final : public btMultiBodyConstraintSolver {
 protected:
  void convertContacts(btPersistentManifold** manifolds, int count,
                       const btContactSolverInfo& info) override;

 private:
  void convert_manifold(btPersistentManifold* manifold, const btContactSolverInfo& info);
};

}  // namespace wearlab::physics
