//! A wishbone's own statics: from the loads on the arm (its ball joint's and its mounts'), the
//! chassis's reactions at its two pivots, its legs' axial forces and, on an arm that carries a
//! mount, their bending moments (the model is in the [`crate::statics`] module docs).
//!
//! What depends only on the pose (the legs' directions and lengths, the normal equations of
//! the truss, the pivot axis, where each mount's foot sits on its leg) is prepared once per
//! pose by [`ArmPose::new`] and shared by every case at that pose.

use hardpoint_kinematics::Point;

/// Mounts an arm carries at most (the rod or a damper, and a drop link).
pub(crate) const MAX_MOUNTS: usize = 2;

fn unit(v: Point) -> Point {
    v / v.norm()
}

/// The component of `v` across the unit direction `e`.
fn across(v: Point, e: Point) -> Point {
    v - e * v.dot(&e)
}

/// An arm in one pose: its pivots, ball joint and mounts.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ArmPose {
    pivots: [Point; 2],
    joint: Point,
    /// Unit vectors from each pivot to the ball joint.
    legs: [Point; 2],
    /// The legs' lengths (mm).
    lengths: [f64; 2],
    /// The truss's normal equations: the legs' Gram matrix `[a, b, c]` and its determinant.
    gram: [f64; 4],
    /// The pivot axis `d = p2 − p1` and `|d|²`.
    d: Point,
    d2: f64,
    /// The unit pivot axis and its components across each leg, and their summed squares.
    axis: Point,
    axis_across: [Point; 2],
    axis_across2: f64,
    /// Each mount's point, the leg it acts on and its foot's distance from that leg's pivot.
    mounts: [(Point, usize, f64); MAX_MOUNTS],
    count: usize,
}

/// The chassis's reactions on an arm and its legs' forces in one case.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ArmForces {
    /// The reactions at the pivots (N).
    pub pivots: [Point; 2],
    /// The legs' axial forces (N, tension positive).
    pub axial: [f64; 2],
    /// The legs' largest bending moments (N·m) when the arm carries a mount.
    pub bending: Option<[f64; 2]>,
}

impl ArmPose {
    /// The arm with pivots `p1`, `p2`, ball joint `joint` and mounts at `mounts` (at most
    /// [`MAX_MOUNTS`]); each mount acts on the leg nearest it, at its foot on that leg.
    pub fn new(p1: &Point, p2: &Point, joint: &Point, mounts: &[Point]) -> ArmPose {
        let pivots = [*p1, *p2];
        let legs = pivots.map(|p| unit(joint - p));
        let lengths = pivots.map(|p| (joint - p).norm());
        let e = legs.map(|l| -l);
        let (a, b, c) = (e[0].dot(&e[0]), e[0].dot(&e[1]), e[1].dot(&e[1]));
        let d = p2 - p1;
        let d2 = d.norm_squared();
        let axis = d / d2.sqrt();
        let axis_across = [across(axis, legs[0]), across(axis, legs[1])];
        let mut placed = [(Point::zeros(), 0, 0.0); MAX_MOUNTS];
        for (slot, at) in placed.iter_mut().zip(mounts) {
            let on = |k: usize| {
                let d = joint - pivots[k];
                let s = ((at - pivots[k]).dot(&d) / d.norm_squared()).clamp(0.0, 1.0);
                ((pivots[k] + d * s - at).norm(), s * d.norm())
            };
            let (first, second) = (on(0), on(1));
            *slot = if first.0 <= second.0 {
                (*at, 0, first.1)
            } else {
                (*at, 1, second.1)
            };
        }
        ArmPose {
            pivots,
            joint: *joint,
            legs,
            lengths,
            gram: [a, b, c, a * c - b * b],
            d,
            d2,
            axis,
            axis_across,
            axis_across2: axis_across[0].dot(&axis_across[0]) + axis_across[1].dot(&axis_across[1]),
            mounts: placed,
            count: mounts.len().min(MAX_MOUNTS),
        }
    }

    /// The arm's statics with `joint_load` on it at the ball joint and `mount_forces` at its
    /// mounts (in the order of [`ArmPose::new`]'s `mounts`).
    ///
    /// With nothing mounted the legs are two-force members: the joint's load splits along
    /// them, exactly. Otherwise the reactions balance the arm with their split along the pivot
    /// axis closest to a truss, a leg's force is its reaction's component along it, and each
    /// leg's largest bending moment is reported.
    pub fn solve(&self, joint_load: Point, mount_forces: &[Point]) -> ArmForces {
        if self.count == 0 {
            // t1 e1 + t2 e2 = −(load on the joint), e the unit vectors from the joint to the
            // pivots: the normal equations of the 3 × 2 system (consistent: the arm's moment
            // balance put the load in the plane of its legs).
            let e = self.legs.map(|l| -l);
            let f = -joint_load;
            let [a, b, c, det] = self.gram;
            let (u, v) = (e[0].dot(&f), e[1].dot(&f));
            let t = [(c * u - b * v) / det, (a * v - b * u) / det];
            return ArmForces {
                pivots: [e[0] * t[0], e[1] * t[1]],
                axial: t,
                bending: None,
            };
        }
        let forces = &mount_forces[..self.count];
        let r = self.pivot_reactions(joint_load, forces);
        ArmForces {
            pivots: r,
            axial: [-r[0].dot(&self.legs[0]), -r[1].dot(&self.legs[1])],
            bending: Some(self.bending(&r, forces)),
        }
    }

    /// The pivots' reactions: force and moment balance, the split along the pivot axis the
    /// one closest to a truss.
    fn pivot_reactions(&self, joint_load: Point, forces: &[Point]) -> [Point; 2] {
        let p1 = self.pivots[0];
        let mut f = joint_load;
        let mut m = (self.joint - p1).cross(&joint_load);
        for (force, (at, _, _)) in forces.iter().zip(&self.mounts) {
            f += force;
            m += (at - p1).cross(force);
        }
        // R1 + R2 = −f; d × R2 = −m (moments about p1).
        let (d, d2) = (self.d, self.d2);
        let r2_perp = (d.cross(&-m)) * (-1.0 / d2);
        let r2_perp = r2_perp - d * (r2_perp.dot(&d) / d2);
        let axial = -f.dot(&d) / d2; // the total axial share, along d (per |d|²)
        let r2 = r2_perp + d * (0.5 * axial);
        let r1 = -f - r2;
        // Move t·d̂ of the axial share from pivot 2 to pivot 1 so that the reactions'
        // components across their legs are least: minimise |P1(r1 + t d̂)|² + |P2(r2 − t d̂)|²,
        // P the projection off a leg.
        let [a1, a2] = self.axis_across;
        let t = -(across(r1, self.legs[0]).dot(&a1) - across(r2, self.legs[1]).dot(&a2))
            / self.axis_across2;
        [r1 + self.axis * t, r2 - self.axis * t]
    }

    /// The largest bending moment (N·m) along each leg, its pivot reacting `r`: at a section,
    /// the moment of the pivot-side forces less its component along the leg (torsion).
    ///
    /// At distance `s` from the pivot `p` along the leg `e`, with the mounts (force `f` at
    /// `q`) whose feet lie before the section, the moment is `(p − x) × R + Σ (q − x) × f`,
    /// `x = p + e s`; off the leg it is `−s e × (R + Σ f) + Σ ((q − p) × f)⊥`, affine in `s`
    /// between feet. Its size is convex there (the norm of an affine function), so its largest
    /// value is at a foot (just before or after its mounts) or at the joint.
    fn bending(&self, r: &[Point; 2], forces: &[Point]) -> [f64; 2] {
        [0, 1].map(|k| {
            let (p, e) = (self.pivots[k], self.legs[k]);
            // This leg's loaded mounts, by their feet.
            let mut on = [(0.0, Point::zeros(), Point::zeros()); MAX_MOUNTS];
            let mut n = 0;
            for (f, (q, leg, foot)) in forces.iter().zip(&self.mounts) {
                if *leg == k && *f != Point::zeros() {
                    on[n] = (*foot, *f, across((q - p).cross(f), e));
                    n += 1;
                }
            }
            let on = &mut on[..n];
            on.sort_by(|a, b| a.0.total_cmp(&b.0));
            let squared = |s: f64, force: &Point, torque: &Point| {
                (torque - e.cross(force) * s).norm_squared()
            };
            let (mut force, mut torque) = (r[k], Point::zeros());
            let mut largest = 0.0_f64;
            for (i, (foot, f, h)) in on.iter().enumerate() {
                if i == 0 || on[i - 1].0 < *foot {
                    largest = largest.max(squared(*foot, &force, &torque));
                }
                force += f;
                torque += h;
                if on.get(i + 1).is_none_or(|next| next.0 > *foot) {
                    largest = largest.max(squared(*foot, &force, &torque));
                }
            }
            largest = largest.max(squared(self.lengths[k], &force, &torque));
            largest.sqrt() / 1000.0
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// With a load at the ball joint alone the arm is a truss: the split closest to one gives
    /// reactions along the legs, the two-force solution, to rounding, and the legs do not bend.
    #[test]
    fn the_mounted_split_of_a_joint_load_is_the_truss() {
        let (p1, p2) = (Point::new(100.0, 20.0, 5.0), Point::new(-110.0, 25.0, -8.0));
        let joint = Point::new(-5.0, 230.0, 12.0);
        // A mount that carries nothing makes the arm "mounted" without changing its loads.
        let mount = Point::new(-2.0, 180.0, 10.0);
        let truss_arm = ArmPose::new(&p1, &p2, &joint, &[]);
        let mounted_arm = ArmPose::new(&p1, &p2, &joint, &[mount]);
        for load in [
            Point::new(300.0, -1200.0, 40.0),
            Point::new(-800.0, 150.0, -60.0),
        ] {
            // In the legs' plane, as the arm's moment balance about its axis makes it.
            let n = unit((p1 - joint).cross(&(p2 - joint)));
            let load = load - n * load.dot(&n);
            let truss = truss_arm.solve(load, &[]);
            let split = mounted_arm.solve(load, &[Point::zeros()]);
            for k in 0..2 {
                assert!(
                    (split.pivots[k] - truss.pivots[k]).norm() < 1e-9 * load.norm(),
                    "{k}"
                );
                assert!((split.axial[k] - truss.axial[k]).abs() < 1e-9 * load.norm());
            }
            // N·m against the load times a leg's length (about 0.25 m).
            for m in split.bending.unwrap() {
                assert!(m < 1e-12 * load.norm() * 250.0, "{m}");
            }
        }
    }
}
