//! Several designs of one corner at once: [`DesignBatch`].

use super::{
    Characteristics, Context, Groups, Opposite, PlaneLanes, ReferenceLanes, Shared, WheelLanes,
};
use hardpoint_kinematics::{
    Axle, Corner, CornerLanes, GeometryError, Hardpoints, Mode, PoseError, PoseLanes, Side,
    TravelAt, Vehicle,
};
use hardpoint_simd as simd;
use hardpoint_simd::lanes::{FourLanes, Lane, Lane4, V3};

/// Why a design of a [`DesignBatch`] has no characteristics.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum DesignError {
    /// The hardpoints do not form a working corner ([`Corner::new`]).
    #[error(transparent)]
    Geometry(#[from] GeometryError),
    /// A position does not assemble, or a characteristic is undefined there
    /// ([`Context::roll3`]).
    #[error(transparent)]
    Pose(#[from] PoseError),
}

/// Candidate designs of one corner of one car — the same side, wheel radius, axle and vehicle,
/// different hardpoints — evaluated several at once: what an optimiser's finite differences,
/// a design-of-experiments study or a tolerance analysis asks for.
///
/// [`DesignBatch::roll3`] gives each design exactly (bit for bit) what [`Corner::new`],
/// [`Context::new`] and [`Context::roll3`] give it alone. Four designs share each
/// instruction: one per lane of [`CornerLanes`] and of the characteristics (one AVX2
/// register where the processor has it, two SSE2 pairs elsewhere). A group of four with a
/// design that does not prepare, solve or evaluate cleanly is evaluated one by one, so that
/// the error is the one that design gets alone.
///
/// ```
/// use hardpoint_characteristics::{Context, DesignBatch};
/// use hardpoint_kinematics::{Corner, Hardpoint, Suspension, TravelAt};
/// let susp = Suspension::load("../../examples/vulpes-r/suspension.toml")?;
/// let (hp, side, radius) = (susp.corner_hardpoints()?, susp.side()?, susp.wheel.radius);
/// // Four variants of the upper ball joint's height, and one whose lower arm has no axis.
/// let mut designs: Vec<_> = [0.0, 2.0, 4.0, 6.0]
///     .iter()
///     .map(|dz| {
///         let mut d = hp;
///         d[Hardpoint::Uca3].z += dz;
///         d
///     })
///     .collect();
/// let mut broken = hp;
/// broken[Hardpoint::Lca2] = broken[Hardpoint::Lca1];
/// designs.push(broken);
/// let batch = DesignBatch::new(side, radius, susp.axle, &susp.vehicle);
/// let out = batch.roll3_all(&designs, 30.0, TravelAt::Lca3);
/// let corner = Corner::new(&designs[2], side, radius)?;
/// let alone = Context::new(&corner, susp.axle, &susp.vehicle).roll3(&corner, 30.0, TravelAt::Lca3)?;
/// assert_eq!(out[2].as_ref().unwrap(), &alone);
/// assert!(out[4].is_err());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DesignBatch {
    side: Side,
    wheel_radius: f64,
    axle: Axle,
    vehicle: Vehicle,
    shared: Shared,
}

/// The result of one design: its characteristics at down, reference and up, or why there are
/// none.
pub type DesignResult = Result<[Characteristics; 3], DesignError>;

impl DesignBatch {
    /// Designs of the corner on `side` with wheel radius `wheel_radius` (mm) on `axle` of
    /// `vehicle`.
    pub fn new(side: Side, wheel_radius: f64, axle: Axle, vehicle: &Vehicle) -> Self {
        DesignBatch {
            side,
            wheel_radius,
            axle,
            vehicle: *vehicle,
            shared: Shared::new(axle, vehicle),
        }
    }

    /// One design alone: [`Corner::new`], [`Context::new`], [`Context::roll3`].
    #[inline(always)]
    pub fn roll3_one(&self, hp: &Hardpoints, travel: f64, at: TravelAt) -> DesignResult {
        let corner = Corner::new(hp, self.side, self.wheel_radius)?;
        let ctx = Context::new(&corner, self.axle, &self.vehicle);
        Ok(ctx.roll3(&corner, travel, at)?)
    }

    /// [`Context::roll3`] of every design (corner-frame hardpoints): `out[i]` for
    /// `designs[i]`, for the first `min(designs.len(), out.len())` of them (the rest of the
    /// longer slice is left as it is).
    pub fn roll3(
        &self,
        designs: &[Hardpoints],
        travel: f64,
        at: TravelAt,
        out: &mut [DesignResult],
    ) {
        let n = designs.len().min(out.len());
        let (designs, out) = (&designs[..n], &mut out[..n]);
        let mut chunks = designs.chunks_exact(4).zip(out.chunks_exact_mut(4));
        for (d, o) in &mut chunks {
            if !self.roll3_four(d, travel, at, o) {
                for (hp, r) in d.iter().zip(o) {
                    *r = self.roll3_one(hp, travel, at);
                }
            }
        }
        let done = n - n % 4;
        for (hp, r) in designs[done..].iter().zip(&mut out[done..]) {
            *r = self.roll3_one(hp, travel, at);
        }
    }

    /// [`DesignBatch::roll3`] into a new vector.
    pub fn roll3_all(
        &self,
        designs: &[Hardpoints],
        travel: f64,
        at: TravelAt,
    ) -> Vec<DesignResult> {
        let mut out = vec![
            Err(DesignError::Pose(PoseError::NotFinite {
                travel,
                steer: 0.0
            }));
            designs.len()
        ];
        self.roll3(designs, travel, at, &mut out);
        out
    }

    /// Four designs in four lanes ([`Isa::four_lanes`](hardpoint_simd::Isa::four_lanes));
    /// `false` (nothing written) where the travel is not one the lanes solve like single poses
    /// (travel 0, where the reference is the input itself, or not finite, or at the wheel
    /// centre), or some design does not prepare, assemble or evaluate cleanly.
    /// Internal to the hardpoint crates (the optimiser's batched evaluation and the tests of
    /// this path); [`DesignBatch::roll3`] is the public way to it.
    #[doc(hidden)]
    #[inline(always)]
    pub fn roll3_four(
        &self,
        designs: &[Hardpoints],
        travel: f64,
        at: TravelAt,
        out: &mut [DesignResult],
    ) -> bool {
        if designs.len() < 4 || out.len() < 4 {
            return false;
        }
        if at != TravelAt::Lca3 || travel == 0.0 || !travel.is_finite() {
            return false;
        }
        /// The four designs in the lanes of `Q`.
        struct Four<'a> {
            batch: &'a DesignBatch,
            designs: &'a [Hardpoints],
            travel: f64,
            out: &'a mut [DesignResult],
        }
        impl FourLanes for Four<'_> {
            type Output = bool;
            #[inline(always)]
            fn run<Q: Lane4>(self) -> bool {
                let Four {
                    batch,
                    designs,
                    travel,
                    out,
                } = self;
                batch.four::<Q>(designs, travel, out)
            }
        }
        simd::dispatch(
            #[inline(always)]
            |isa| {
                isa.four_lanes(Four {
                    batch: self,
                    designs,
                    travel,
                    out,
                })
            },
        )
    }

    /// The body of [`DesignBatch::roll3_four`] in the lanes of `Q`.
    #[inline(always)]
    fn four<Q: Lane4>(
        &self,
        designs: &[Hardpoints],
        travel: f64,
        out: &mut [DesignResult],
    ) -> bool {
        let Some(corner) = CornerLanes::<Q>::new(designs, self.wheel_radius) else {
            return false;
        };
        let (t, zero) = (Q::splat(travel), Q::splat(0.0));
        let (Ok(down), Ok(up)) = (corner.solve_lca3(-t, zero), corner.solve_lca3(t, zero)) else {
            return false;
        };
        if !(down.all_finite() && up.all_finite()) {
            return false;
        }
        // What `Context::new` computes of each design, in the lanes.
        let r = corner.reference();
        let (cp, axis) = (*corner.reference_cp(), *corner.reference_axis());
        let ReferenceLanes {
            pivots,
            refs,
            free,
            depth,
        } = ReferenceLanes::new(r, &cp, &axis);
        let (lca3, uca3, wcn) = (r[2], r[5], r[8]);
        #[inline(always)]
        fn wheel<Q: Lane>(pivots: &[V3<Q>; 4], p: &PoseLanes<Q>) -> WheelLanes<Q> {
            WheelLanes {
                lca3: p.lca3,
                uca3: p.uca3,
                wcn: p.wcn,
                cp: p.cp,
                axis: p.axis,
                planes: PlaneLanes::of_lanes(pivots, &p.lca3, &p.uca3),
            }
        }
        let (wd, wu) = (wheel(&pivots, &down), wheel(&pivots, &up));
        let wr = WheelLanes {
            lca3,
            uca3,
            wcn,
            cp,
            axis,
            planes: PlaneLanes::of_lanes(&pivots, &lca3, &uca3),
        };
        let s = &self.shared;
        let rd = s.eval(&refs, Mode::Roll, &wd, Opposite::Other(&wu), Groups::ALL);
        let ru = s.eval(&refs, Mode::Roll, &wu, Opposite::Other(&wd), Groups::ALL);
        let rr = s.eval(&refs, Mode::Roll, &wr, Opposite::Same, Groups::ALL);
        if !(rd.all_finite() && ru.all_finite() && rr.all_finite()) {
            return false;
        }
        // Lane by lane with constant indices (a loop read the lanes through memory).
        macro_rules! lane {
            ($k:literal) => {{
                let free = free.map(|v| v.get($k));
                let depth = depth.map(|v| v.get($k));
                out[$k] = Ok([
                    s.finish(&rd, $k, &free, &depth),
                    s.finish(&rr, $k, &free, &depth),
                    s.finish(&ru, $k, &free, &depth),
                ]);
            }};
        }
        lane!(0);
        lane!(1);
        lane!(2);
        lane!(3);
        true
    }
}
