//! External forces and collisions (lecture 15, "Particle systems /
//! Physics": "motion may be controlled by external forces, e.g. gravity,
//! collision, vector field").
//!
//! A [`Force`] gives the acceleration of a (unit-mass) particle at a
//! position and velocity; forces add up as tuples, `(Gravity(g),
//! Drag(k))`. Collisions are not forces: a [`PlaneCollider`] moves a
//! particle that ended a step behind its plane back onto it and reflects
//! the velocity.

use super::Particle;
use crate::math::{Fx, Vec3};

/// An acceleration field acting on particles.
pub trait Force {
    /// The acceleration at position `p` with velocity `v` at time `t`.
    fn acceleration(&self, p: Vec3, v: Vec3, t: Fx) -> Vec3;
}

/// Uniform gravity: the constant acceleration `g` (e.g. `(0, -9.81, 0)`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Gravity(pub Vec3);

impl Force for Gravity {
    #[inline]
    fn acceleration(&self, _: Vec3, _: Vec3, _: Fx) -> Vec3 {
        self.0
    }
}

/// Linear air drag `a = -k v` (`k >= 0` per second): particles tend to the
/// still air's velocity; with gravity, to the terminal velocity `g / k`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Drag(pub Fx);

impl Force for Drag {
    #[inline]
    fn acceleration(&self, _: Vec3, v: Vec3, _: Fx) -> Vec3 {
        -(v * self.0)
    }
}

/// A vector field `a = f(p, t)`: wind, a vortex, turbulence. Any
/// `Fn(Vec3, Fx) -> Vec3` wrapped in it is a [`Force`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Field<F>(pub F);

impl<F: Fn(Vec3, Fx) -> Vec3> Force for Field<F> {
    #[inline]
    fn acceleration(&self, p: Vec3, _: Vec3, t: Fx) -> Vec3 {
        (self.0)(p, t)
    }
}

/// No force: particles move in straight lines.
impl Force for () {
    #[inline]
    fn acceleration(&self, _: Vec3, _: Vec3, _: Fx) -> Vec3 {
        Vec3::ZERO
    }
}

impl<A: Force, B: Force> Force for (A, B) {
    #[inline]
    fn acceleration(&self, p: Vec3, v: Vec3, t: Fx) -> Vec3 {
        self.0.acceleration(p, v, t) + self.1.acceleration(p, v, t)
    }
}

impl<A: Force, B: Force, C: Force> Force for (A, B, C) {
    #[inline]
    fn acceleration(&self, p: Vec3, v: Vec3, t: Fx) -> Vec3 {
        self.0.acceleration(p, v, t) + self.1.acceleration(p, v, t) + self.2.acceleration(p, v, t)
    }
}

/// A plane `n . p = offset` (unit normal `n` pointing to the free side)
/// that particles bounce off.
///
/// After a step, a particle with `n . p < offset` is moved back onto the
/// plane along `n`; if it is moving into the plane (`n . v < 0`) the normal
/// part of its velocity is reversed and scaled by `restitution` (0: it
/// stops, 1: a perfect bounce) and the tangential part scaled by
/// `1 - friction`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct PlaneCollider {
    /// Unit normal towards the free side.
    pub normal: Vec3,
    /// The plane's `n . p`.
    pub offset: Fx,
    /// Kept fraction of the normal speed, `[0, 1]`.
    pub restitution: Fx,
    /// Lost fraction of the tangential speed per bounce, `[0, 1]`.
    pub friction: Fx,
}

impl PlaneCollider {
    /// The horizontal ground `y = height` (normal `+y`).
    #[must_use]
    pub const fn ground(height: Fx, restitution: Fx, friction: Fx) -> Self {
        Self { normal: Vec3::Y, offset: height, restitution, friction }
    }

    /// Resolves a particle that went behind the plane; `true` if it did.
    pub fn collide(&self, p: &mut Particle) -> bool {
        let n = self.normal;
        let depth = self.offset.saturating_sub(n.dot(p.position));
        if depth <= Fx::ZERO {
            return false;
        }
        p.position += n * depth;
        let vn = n.dot(p.velocity);
        if vn < Fx::ZERO {
            let normal = n * vn;
            let tangent = p.velocity - normal;
            p.velocity = tangent * (Fx::ONE - self.friction.clamp(Fx::ZERO, Fx::ONE))
                - normal * self.restitution.clamp(Fx::ZERO, Fx::ONE);
        }
        true
    }
}
