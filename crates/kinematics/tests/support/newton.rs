//! An independent numerical pose solver for a double-wishbone corner, used as the reference
//! the closed-form library solver is tested against.
//!
//! It deliberately shares nothing with `hardpoint_kinematics::solver` (not even nalgebra):
//! plain `[f64; 3]` arithmetic, its own Gaussian elimination, its own way of carrying the
//! upright and its own contact-patch search.
//!
//! * **Joints.** The nine unknowns are the coordinates of LCA3, UCA3 and TR2. The nine
//!   equations are the eight link lengths (LCA3–LCA1, LCA3–LCA2, UCA3–UCA1, UCA3–UCA2,
//!   UCA3–LCA3, TR2–TR1', TR2–LCA3, TR2–UCA3, with TR1' the rack-displaced TR1) and the
//!   height of LCA3. They are solved by Newton's method with the analytic Jacobian and a dense
//!   9×9 elimination with partial pivoting, by continuation from the reference position in
//!   steps of at most [`MAX_STEP`] mm (halved on failure), so the solution stays on the
//!   assembly branch continuous with the reference. Each step converges to a residual below
//!   [`RESIDUAL_TOL`] mm, and is accepted only if two half steps reach the same solution: a
//!   step must not jump over a gap where the corner does not assemble (past a fold, onto
//!   the other branch).
//! * **Upright.** WCN and SPN are carried as coordinates in the (non-orthogonal) basis
//!   (UCA3 − TR2, LCA3 − TR2, their cross product) about the centroid of the joint triangle.
//! * **Wheel-centre travel.** A scan in LCA3 travel brackets the requested wheel-centre
//!   height, then bisection refines it until the wheel centre is within [`WC_TOL`] mm.
//! * **Contact patch.** The lowest point (corner-frame z) of the wheel circle, found by a
//!   coarse scan of the circle's angle and a 1-D Newton iteration on dz/dφ = 0.
//!
//! Everything is in the corner frame (x forward, y outboard, z up). Internally the origin is
//! moved to the centroid of the ten hardpoints so that the coordinates are small and the
//! residuals can be driven to ~1e-13 mm.
#![allow(dead_code)]

/// Largest continuation step (mm of LCA3 travel or rack).
pub const MAX_STEP: f64 = 2.0;
/// Smallest continuation step before giving up (mm).
pub const MIN_STEP: f64 = 1e-4;
/// Convergence tolerance of every Newton solve (max |equation residual|, mm).
pub const RESIDUAL_TOL: f64 = 1e-12;
/// Tolerance of the wheel-centre travel root find (mm of wheel-centre height).
pub const WC_TOL: f64 = 1e-11;
/// LCA3 travel (mm) over which the wheel-centre root find reads the height's slope.
const SLOPE_PROBE: f64 = 1e-4;
/// Largest joint movement accepted from one Newton step (mm): guards against jumping to the
/// other assembly branch.
const MAX_MOVE: f64 = 12.0;
const MAX_ITER: usize = 40;

type V3 = [f64; 3];

fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn scale(a: V3, s: f64) -> V3 {
    [a[0] * s, a[1] * s, a[2] * s]
}
fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn norm(a: V3) -> f64 {
    dot(a, a).sqrt()
}
fn dist(a: V3, b: V3) -> f64 {
    norm(sub(a, b))
}

/// Solves `a x = b` for a small dense system by Gaussian elimination with partial pivoting.
/// `None` if a pivot vanishes (relative to the largest entry) or the result is not finite.
fn solve_dense<const N: usize>(mut a: [[f64; N]; N], mut b: [f64; N]) -> Option<[f64; N]> {
    let big = a
        .iter()
        .flat_map(|r| r.iter())
        .fold(0.0f64, |m, v| m.max(v.abs()));
    if big.is_nan() || big <= 0.0 {
        return None;
    }
    for col in 0..N {
        let piv = (col..N).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        if a[piv][col].abs() <= big * 1e-14 {
            return None;
        }
        a.swap(col, piv);
        b.swap(col, piv);
        let pivot_row = a[col];
        let pivot_b = b[col];
        for row in col + 1..N {
            let f = a[row][col] / pivot_row[col];
            if f != 0.0 {
                for (v, p) in a[row][col..].iter_mut().zip(&pivot_row[col..]) {
                    *v -= f * p;
                }
                b[row] -= f * pivot_b;
            }
        }
    }
    let mut x = [0.0; N];
    for row in (0..N).rev() {
        let s = (row + 1..N).fold(b[row], |s, k| s - a[row][k] * x[k]);
        x[row] = s / a[row][row];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

/// Index of the hardpoints in `[[f64; 3]; 10]` (LCA1, LCA2, LCA3, UCA1, UCA2, UCA3, TR1, TR2,
/// WCN, SPN).
const LCA1: usize = 0;
const LCA2: usize = 1;
const LCA3: usize = 2;
const UCA1: usize = 3;
const UCA2: usize = 4;
const UCA3: usize = 5;
const TR1: usize = 6;
const TR2: usize = 7;
const WCN: usize = 8;
const SPN: usize = 9;

/// A converged configuration: the joints for an LCA3 travel and a corner-frame rack
/// displacement, in the solver's shifted frame.
#[derive(Clone, Copy, Debug)]
pub struct State {
    /// LCA3 travel (mm, up positive).
    pub t: f64,
    /// Rack displacement, corner frame (mm, outboard positive).
    pub rack: f64,
    x: [f64; 9],
}

/// The Newton solver for one corner.
#[derive(Clone, Debug)]
pub struct NewtonCorner {
    origin: V3,
    /// The ten hardpoints relative to `origin`.
    p: [V3; 10],
    /// Reference lengths: L–A1, L–A2, U–B1, U–B2, U–L, T–R1, T–L, T–U.
    len: [f64; 8],
    /// WCN and SPN in the basis of the joint triangle.
    wcn_coef: V3,
    spn_coef: V3,
    wheel_radius: f64,
}

impl NewtonCorner {
    /// `hp` in the corner frame, in hardpoint order.
    pub fn new(hp: &[[f64; 3]; 10], wheel_radius: f64) -> NewtonCorner {
        let mut origin = [0.0; 3];
        for q in hp {
            origin = add(origin, scale(*q, 0.1));
        }
        let p = hp.map(|q| sub(q, origin));
        let len = [
            dist(p[LCA3], p[LCA1]),
            dist(p[LCA3], p[LCA2]),
            dist(p[UCA3], p[UCA1]),
            dist(p[UCA3], p[UCA2]),
            dist(p[UCA3], p[LCA3]),
            dist(p[TR2], p[TR1]),
            dist(p[TR2], p[LCA3]),
            dist(p[TR2], p[UCA3]),
        ];
        let (l, u, t) = (p[LCA3], p[UCA3], p[TR2]);
        let coef = |q: V3| upright_coefficients(l, u, t, q);
        NewtonCorner {
            origin,
            p,
            len,
            wcn_coef: coef(p[WCN]),
            spn_coef: coef(p[SPN]),
            wheel_radius,
        }
    }

    /// The reference configuration (travel 0, rack 0).
    pub fn reference_state(&self) -> State {
        let (l, u, t) = (self.p[LCA3], self.p[UCA3], self.p[TR2]);
        State {
            t: 0.0,
            rack: 0.0,
            x: [l[0], l[1], l[2], u[0], u[1], u[2], t[0], t[1], t[2]],
        }
    }

    fn tr1(&self, rack: f64) -> V3 {
        let r = self.p[TR1];
        [r[0], r[1] + rack, r[2]]
    }

    /// The nine equation residuals (mm) and, if asked, the Jacobian.
    fn equations(&self, x: &[f64; 9], t: f64, rack: f64) -> ([f64; 9], [[f64; 9]; 9]) {
        let l = [x[0], x[1], x[2]];
        let u = [x[3], x[4], x[5]];
        let r = [x[6], x[7], x[8]];
        let p = &self.p;
        let tr1 = self.tr1(rack);
        let mut f = [0.0; 9];
        let mut j = [[0.0; 9]; 9];
        // (row, moving point block, moving point, other point, other block if it moves, length)
        let links: [(usize, usize, V3, V3, Option<usize>, f64); 8] = [
            (0, 0, l, p[LCA1], None, self.len[0]),
            (1, 0, l, p[LCA2], None, self.len[1]),
            (3, 3, u, p[UCA1], None, self.len[2]),
            (4, 3, u, p[UCA2], None, self.len[3]),
            (5, 3, u, l, Some(0), self.len[4]),
            (6, 6, r, tr1, None, self.len[5]),
            (7, 6, r, l, Some(0), self.len[6]),
            (8, 6, r, u, Some(3), self.len[7]),
        ];
        for (row, blk, a, b, other, d) in links {
            let diff = sub(a, b);
            let n = norm(diff);
            f[row] = n - d;
            for k in 0..3 {
                let g = diff[k] / n;
                j[row][blk + k] += g;
                if let Some(o) = other {
                    j[row][o + k] -= g;
                }
            }
        }
        f[2] = l[2] - (p[LCA3][2] + t);
        j[2][2] = 1.0;
        (f, j)
    }

    /// Max |residual| of the nine equations at a state (mm).
    pub fn max_residual(&self, s: &State) -> f64 {
        let (f, _) = self.equations(&s.x, s.t, s.rack);
        f.iter().fold(0.0, |m, v| m.max(v.abs()))
    }

    /// Newton's method from `x0` for travel `t`, rack `rack`.
    fn newton(&self, x0: &[f64; 9], t: f64, rack: f64) -> Option<[f64; 9]> {
        let mut x = *x0;
        for _ in 0..MAX_ITER {
            let (f, j) = self.equations(&x, t, rack);
            let res = f.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            if !res.is_finite() {
                return None;
            }
            if res < RESIDUAL_TOL {
                let moved = (0..9).fold(0.0f64, |m, k| m.max((x[k] - x0[k]).abs()));
                return (moved <= MAX_MOVE).then_some(x);
            }
            let dx = solve_dense(j, f)?;
            if dx.iter().any(|v| v.abs() > MAX_MOVE) {
                return None;
            }
            for k in 0..9 {
                x[k] -= dx[k];
            }
        }
        None
    }

    /// Follows the assembly branch from `from` to travel `t`, rack `rack` along a straight line
    /// in (travel, rack), in steps of at most [`MAX_STEP`] mm, halving the step where Newton
    /// fails. `None` if the branch ends (no assembly) before the target.
    pub fn track(&self, from: &State, t: f64, rack: f64) -> Option<State> {
        if !(t.is_finite() && rack.is_finite()) {
            return None;
        }
        let (dt, dr) = (t - from.t, rack - from.rack);
        let span = dt.abs().max(dr.abs());
        if span == 0.0 {
            return Some(*from);
        }
        let mut cur = *from;
        let mut s = 0.0;
        let max_ds = (MAX_STEP / span).min(1.0);
        let mut ds = max_ds;
        while s < 1.0 {
            let s_next = (s + ds).min(1.0);
            let (tt, rr) = if s_next >= 1.0 {
                (t, rack)
            } else {
                (from.t + s_next * dt, from.rack + s_next * dr)
            };
            match self
                .newton(&cur.x, tt, rr)
                .filter(|x| self.continuous(&cur, x, tt, rr))
            {
                Some(x) => {
                    cur = State { t: tt, rack: rr, x };
                    s = s_next;
                    ds = (ds * 2.0).min(max_ds);
                }
                None => {
                    ds *= 0.5;
                    if ds * span < MIN_STEP {
                        return None;
                    }
                }
            }
        }
        Some(cur)
    }

    /// Whether the step from `from` to `x` (at travel `t`, rack `rack`) is also reached in two
    /// half steps: otherwise it jumped over a gap where the corner does not assemble, or to
    /// another root.
    fn continuous(&self, from: &State, x: &[f64; 9], t: f64, rack: f64) -> bool {
        let (tm, rm) = (0.5 * (from.t + t), 0.5 * (from.rack + rack));
        self.newton(&from.x, tm, rm)
            .and_then(|xm| self.newton(&xm, t, rack))
            .is_some_and(|x2| x2.iter().zip(x).all(|(a, b)| (a - b).abs() <= 1e-6))
    }

    /// The state at LCA3 travel `t` and rack `rack`, by continuation from the reference.
    pub fn solve(&self, t: f64, rack: f64) -> Option<State> {
        self.track(&self.reference_state(), t, rack)
    }

    fn wcn_shifted(&self, s: &State) -> V3 {
        let (l, u, t) = self.joints(s);
        upright_point(l, u, t, self.wcn_coef)
    }

    fn joints(&self, s: &State) -> (V3, V3, V3) {
        let x = &s.x;
        ([x[0], x[1], x[2]], [x[3], x[4], x[5]], [x[6], x[7], x[8]])
    }

    /// The state whose wheel centre is `travel` mm above its reference height at rack `rack`:
    /// continuation to the rack at LCA3 travel 0, a scan in LCA3 travel in [`MAX_STEP`] steps
    /// to bracket the height, then bisection to [`WC_TOL`].
    ///
    /// Near the top of the wheel centre's rise (the lower arm's arc turning over) a target just
    /// below the peak is met twice, a fraction of a millimetre apart, and a step of the scan can
    /// pass over both crossings without a sign change. So the scan also watches the slope: where
    /// the height stops moving towards the target within a step, it bisects on the slope's sign
    /// for the extremum and, if that reaches the target, brackets the first crossing before it.
    pub fn solve_wheel_centre(&self, travel: f64, rack: f64) -> Option<State> {
        if !travel.is_finite() {
            return None;
        }
        let z_ref = self.p[WCN][2];
        let g = |s: &State| self.wcn_shifted(s)[2] - z_ref - travel;
        let base = self.track(&self.reference_state(), 0.0, rack)?;
        let g0 = g(&base);
        if g0.abs() <= WC_TOL {
            return Some(base);
        }
        // Direction of LCA3 travel that moves the wheel centre towards the target, from the
        // local motion ratio.
        let probe = self
            .track(&base, 0.5, rack)
            .or_else(|| self.track(&base, -0.5, rack))?;
        let ratio = (g(&probe) - g0) / probe.t;
        if ratio.is_nan() || ratio.abs() <= 1e-6 {
            return None;
        }
        let dir = if -g0 / ratio > 0.0 { 1.0 } else { -1.0 };
        // Whether the height moves towards the target when the travel goes on in `dir` from
        // `s`: probed ahead, or behind at the end of the branch (`None` if neither assembles).
        let approaching = |s: &State, gs: f64| match self.track(s, s.t + dir * SLOPE_PROBE, rack) {
            Some(p) => Some(g(&p).abs() < gs.abs()),
            None => self
                .track(s, s.t - dir * SLOPE_PROBE, rack)
                .map(|p| g(&p).abs() > gs.abs()),
        };
        let (mut a, mut ga) = (base, g0);
        let mut a_approaching = approaching(&a, ga);
        let (mut b, mut gb);
        let mut step = MAX_STEP;
        let mut steps = 0;
        'scan: loop {
            steps += 1;
            if steps > 1000 {
                return None;
            }
            // Shorten the step near the end of the branch rather than give up at once.
            let Some(next) = self.track(&a, a.t + dir * step, rack) else {
                step *= 0.5;
                if step < MIN_STEP {
                    return None;
                }
                continue;
            };
            let gn = g(&next);
            if gn.abs() <= WC_TOL {
                return Some(next);
            }
            if gn.signum() != ga.signum() {
                b = next;
                gb = gn;
                break;
            }
            let next_approaching = approaching(&next, gn);
            if a_approaching == Some(true) && next_approaching == Some(false) {
                // An extremum of the height in (a, next): bisect on the slope's sign.
                let (mut lo, mut glo, mut hi) = (a, ga, next);
                for _ in 0..200 {
                    let tm = 0.5 * (lo.t + hi.t);
                    if tm == lo.t || tm == hi.t {
                        break;
                    }
                    let m = self.track(&lo, tm, rack)?;
                    let gm = g(&m);
                    if gm.abs() <= WC_TOL {
                        return Some(m);
                    }
                    if gm.signum() != ga.signum() {
                        // The first crossing lies in (lo, m): the height approached the target
                        // all the way from `a` to `lo`.
                        (a, ga, b, gb) = (lo, glo, m, gm);
                        break 'scan;
                    }
                    match approaching(&m, gm) {
                        Some(true) => (lo, glo) = (m, gm),
                        Some(false) => hi = m,
                        None => break,
                    }
                }
            }
            a = next;
            ga = gn;
            a_approaching = next_approaching;
        }
        // Bisection on the bracket [a, b]; each midpoint is reached from the nearer converged
        // end, which is less than MAX_STEP away.
        for _ in 0..200 {
            let tm = 0.5 * (a.t + b.t);
            if tm == a.t || tm == b.t {
                break;
            }
            let m = self.track(&a, tm, rack)?;
            let gm = g(&m);
            if gm.abs() <= WC_TOL {
                return Some(m);
            }
            if gm.signum() == ga.signum() {
                a = m;
                ga = gm;
            } else {
                b = m;
                gb = gm;
            }
        }
        let best = if ga.abs() <= gb.abs() {
            (a, ga)
        } else {
            (b, gb)
        };
        (best.1.abs() <= 1e-10).then_some(best.0)
    }

    /// LCA3, UCA3, TR2, WCN, SPN and the contact patch of a state, in the corner frame.
    pub fn pose(&self, s: &State) -> [[f64; 3]; 6] {
        let (l, u, t) = self.joints(s);
        let wcn = upright_point(l, u, t, self.wcn_coef);
        let spn = upright_point(l, u, t, self.spn_coef);
        let cp = lowest_point_of_circle(wcn, sub(wcn, spn), self.wheel_radius);
        [l, u, t, wcn, spn, cp].map(|q| add(q, self.origin))
    }
}

/// Coordinates of `q` in the basis (u − t, l − t, (u − t) × (l − t)) about the centroid of the
/// triangle (l, u, t).
fn upright_coefficients(l: V3, u: V3, t: V3, q: V3) -> V3 {
    let g = scale(add(add(l, u), t), 1.0 / 3.0);
    let e1 = sub(u, t);
    let e2 = sub(l, t);
    let e3 = cross(e1, e2);
    let a = [
        [e1[0], e2[0], e3[0]],
        [e1[1], e2[1], e3[1]],
        [e1[2], e2[2], e3[2]],
    ];
    solve_dense(a, sub(q, g)).expect("the upright triangle is degenerate")
}

/// The point with coordinates `c` (see [`upright_coefficients`]) in the triangle (l, u, t).
fn upright_point(l: V3, u: V3, t: V3, c: V3) -> V3 {
    let g = scale(add(add(l, u), t), 1.0 / 3.0);
    let e1 = sub(u, t);
    let e2 = sub(l, t);
    let e3 = cross(e1, e2);
    add(
        g,
        add(add(scale(e1, c[0]), scale(e2, c[1])), scale(e3, c[2])),
    )
}

/// The lowest point (minimum z) of the circle of radius `r` about `centre` in the plane normal
/// to `axis`: parametrise the circle by its angle, scan it coarsely, then Newton on dz/dφ = 0.
pub fn lowest_point_of_circle(centre: V3, axis: V3, r: f64) -> V3 {
    let a = scale(axis, 1.0 / norm(axis));
    // In-plane orthonormal pair, seeded from the coordinate axis least aligned with `a`.
    let seed = if a[0].abs() <= a[1].abs() && a[0].abs() <= a[2].abs() {
        [1.0, 0.0, 0.0]
    } else if a[1].abs() <= a[2].abs() {
        [0.0, 1.0, 0.0]
    } else {
        [0.0, 0.0, 1.0]
    };
    let u = cross(a, seed);
    let u = scale(u, 1.0 / norm(u));
    let v = cross(a, u);
    // z(φ) = centre.z + r (u_z cos φ + v_z sin φ)
    let z = |phi: f64| u[2] * phi.cos() + v[2] * phi.sin();
    let n = 72;
    let mut phi = (0..n)
        .map(|k| k as f64 * std::f64::consts::TAU / n as f64)
        .min_by(|&p, &q| z(p).total_cmp(&z(q)))
        .unwrap();
    for _ in 0..60 {
        let d1 = -u[2] * phi.sin() + v[2] * phi.cos();
        let d2 = -u[2] * phi.cos() - v[2] * phi.sin();
        if d2 <= 0.0 {
            break; // a flat circle (horizontal wheel): no unique lowest point
        }
        let step = d1 / d2;
        phi -= step;
        if step.abs() < 1e-16 {
            break;
        }
    }
    add(
        centre,
        add(scale(u, r * phi.cos()), scale(v, r * phi.sin())),
    )
}

/// LCA3, UCA3, TR2, WCN, SPN and the contact patch (corner frame) at LCA3 travel
/// `lca3_travel` (mm, up) and corner-frame rack displacement `rack_outboard` (mm, outboard),
/// by Newton continuation from the reference `hp` (corner frame). `None` if the corner does
/// not assemble along the way.
pub fn newton_pose(
    hp: &[[f64; 3]; 10],
    wheel_radius: f64,
    lca3_travel: f64,
    rack_outboard: f64,
) -> Option<[[f64; 3]; 6]> {
    let c = NewtonCorner::new(hp, wheel_radius);
    c.solve(lca3_travel, rack_outboard).map(|s| c.pose(&s))
}

/// Like [`newton_pose`] with the travel measured at the wheel centre; also returns the LCA3
/// travel found.
pub fn newton_pose_wheel_centre(
    hp: &[[f64; 3]; 10],
    wheel_radius: f64,
    wc_travel: f64,
    rack_outboard: f64,
) -> Option<([[f64; 3]; 6], f64)> {
    let c = NewtonCorner::new(hp, wheel_radius);
    c.solve_wheel_centre(wc_travel, rack_outboard)
        .map(|s| (c.pose(&s), s.t))
}

/// The nine equation residuals (mm) of a pose (LCA3, UCA3, TR2 first) against the reference
/// `hp`, evaluated directly in the corner frame: a check independent of the solver's internals.
pub fn link_residuals(
    hp: &[[f64; 3]; 10],
    pose: &[[f64; 3]; 6],
    lca3_travel: f64,
    rack_outboard: f64,
) -> [f64; 9] {
    let (l, u, t) = (pose[0], pose[1], pose[2]);
    let tr1 = [hp[TR1][0], hp[TR1][1] + rack_outboard, hp[TR1][2]];
    [
        dist(l, hp[LCA1]) - dist(hp[LCA3], hp[LCA1]),
        dist(l, hp[LCA2]) - dist(hp[LCA3], hp[LCA2]),
        l[2] - (hp[LCA3][2] + lca3_travel),
        dist(u, hp[UCA1]) - dist(hp[UCA3], hp[UCA1]),
        dist(u, hp[UCA2]) - dist(hp[UCA3], hp[UCA2]),
        dist(u, l) - dist(hp[UCA3], hp[LCA3]),
        dist(t, tr1) - dist(hp[TR2], hp[TR1]),
        dist(t, l) - dist(hp[TR2], hp[LCA3]),
        dist(t, u) - dist(hp[TR2], hp[UCA3]),
    ]
}

#[cfg(test)]
mod self_check {
    use super::*;

    /// VulpesR rear left in the corner frame (x forward, y outboard, z up).
    const VULPES: [[f64; 3]; 10] = [
        [-2038.67, 411.71, 132.32],
        [-2241.15, 408.20, 126.21],
        [-2135.0, 600.0, 140.0],
        [-2040.56, 416.25, 275.20],
        [-2241.48, 417.31, 270.74],
        [-2153.0, 578.0, 315.0],
        [-2234.8, 411.45, 194.6],
        [-2225.0, 582.0, 220.0],
        [-2143.6, 620.5, 220.07],
        [-2143.6, 595.5, 219.34],
    ];

    fn max_abs(v: &[f64]) -> f64 {
        v.iter().fold(0.0, |m, x| m.max(x.abs()))
    }

    #[test]
    fn newton_residuals_are_tiny() {
        let c = NewtonCorner::new(&VULPES, 210.0);
        assert_eq!(c.max_residual(&c.reference_state()), 0.0);
        for (t, rack) in [
            (30.0, 0.0),
            (-30.0, 0.0),
            (40.0, -15.0),
            (-40.0, 15.0),
            (3.3, 7.7),
        ] {
            let s = c.solve(t, rack).expect("VulpesR assembles");
            assert!(c.max_residual(&s) < RESIDUAL_TOL, "{t} {rack}");
            let pose = c.pose(&s);
            let r = link_residuals(&VULPES, &pose, t, rack);
            assert!(max_abs(&r) < 1e-11, "{t} {rack}: {r:?}");
            // The upright is carried rigidly.
            let refs = [
                VULPES[LCA3],
                VULPES[UCA3],
                VULPES[TR2],
                VULPES[WCN],
                VULPES[SPN],
            ];
            for i in 0..5 {
                for j in i + 1..5 {
                    let d = dist(pose[i], pose[j]) - dist(refs[i], refs[j]);
                    assert!(d.abs() < 1e-11, "{t} {rack}: pair {i} {j}: {d}");
                }
            }
        }
    }

    #[test]
    fn wheel_centre_travel_is_met() {
        let c = NewtonCorner::new(&VULPES, 210.0);
        for (travel, rack) in [(30.0, 0.0), (-30.0, 0.0), (25.0, 10.0), (-1e-3, -3.0)] {
            let s = c.solve_wheel_centre(travel, rack).expect("reachable");
            let pose = c.pose(&s);
            assert!((pose[3][2] - VULPES[WCN][2] - travel).abs() < 1e-10);
            assert!(c.max_residual(&s) < RESIDUAL_TOL);
        }
    }

    #[test]
    fn contact_patch_is_the_lowest_point_of_the_wheel() {
        let c = NewtonCorner::new(&VULPES, 210.0);
        let s = c.solve(20.0, 5.0).unwrap();
        let [_, _, _, w, sp, cp] = c.pose(&s);
        let a = sub(w, sp);
        let a = scale(a, 1.0 / norm(a));
        assert!((dist(cp, w) - 210.0).abs() < 1e-10);
        assert!(dot(sub(cp, w), a).abs() < 1e-10);
        // No point of a fine sampling of the circle is lower.
        let u = {
            let u = cross(a, [0.0, 0.0, 1.0]);
            scale(u, 1.0 / norm(u))
        };
        let v = cross(a, u);
        for k in 0..3600 {
            let phi = k as f64 * std::f64::consts::TAU / 3600.0;
            let q = add(
                w,
                add(scale(u, 210.0 * phi.cos()), scale(v, 210.0 * phi.sin())),
            );
            assert!(q[2] >= cp[2] - 1e-12);
        }
    }

    #[test]
    fn dense_solve() {
        let a = [[0.0, 2.0, 1.0], [1.0, 1.0, 0.0], [3.0, 0.0, 1.0]];
        let x = solve_dense(a, [5.0, 3.0, 4.0]).unwrap();
        for (i, want) in [1.0, 2.0, 1.0].into_iter().enumerate() {
            assert!((x[i] - want).abs() < 1e-14);
        }
        assert!(solve_dense([[1.0, 2.0], [2.0, 4.0]], [1.0, 2.0]).is_none());
    }
}
