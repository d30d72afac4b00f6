//! Stage 2: kinematics of the sting-mounted wing.
//!
//! The angle of attack $\alpha$ is fixed (a sting); the wing rolls by $\phi$ about the body $x$
//! axis through the moment reference, positive right wing down, as on a free-to-roll rig. In the
//! wing-fixed geometry axes ($x$ aft, $y$ right, $z$ up) the fluid then arrives with
//!
//! $$\vec V_b = V_\infty\,(\cos\alpha,\ -\sin\alpha\sin\phi,\ \sin\alpha\cos\phi),$$
//!
//! i.e. a sideslip $\sin\beta = \sin\alpha\sin\phi$ (the kinematic coupling $\beta\approx\phi\sin\alpha$
//! of Hsu & Lan's Eq. 1), and a point $\vec r$ of the wing moves with $\vec\omega\times(\vec r-\vec r_{ref})$,
//! $\vec\omega = (-p, 0, 0)$ in these axes. At fixed $(\alpha,\beta)$ without roll the fluid
//! arrives with $V_\infty(\cos\alpha\cos\beta, -\sin\beta, \sin\alpha\cos\beta)$.
//!
//! Time is $t' = tV_\infty/c_r$ and the roll rate $p' = d\phi/dt' = p\,c_r/V_\infty$ (so that
//! $\bar p = pb/2V = p'\,b/2c_r$).

use crate::error::{UnsteadyError, finite_in, positive};
use serde::Serialize;

/// A prescribed motion, or the free-to-roll coupling.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "motion", rename_all = "kebab-case")]
pub enum Motion {
    /// Impulsive start at fixed $\alpha$ and sideslip $\beta$ (rad), no roll.
    Impulsive {
        /// Sideslip $\beta$, rad.
        beta: f64,
    },
    /// $\phi = \phi_0$ until `hold`, then $\phi = \phi_0 + A\sin\Omega'(t'-t'_{hold})$.
    ForcedRoll(ForcedRoll),
    /// $\phi = \phi_0$ until `hold`, then $\phi$ grows at `rate` (rad per $c_r/V$) up to `phi_end`.
    Ramp {
        /// Start angle, rad.
        phi0: f64,
        /// Rate $d\phi/dt'$, rad per $c_r/V$.
        rate: f64,
        /// End angle, rad.
        phi_end: f64,
        /// Hold before the ramp, $c_r/V$.
        hold: f64,
    },
    /// A table of $(t', \phi)$ interpolated linearly ($\phi$ held at the ends).
    Table {
        /// Times $t'$, strictly increasing.
        time: Vec<f64>,
        /// Roll angles, rad.
        phi: Vec<f64>,
    },
    /// Free to roll: $\phi'' = C_1 C_l - C_2\phi'$, released from $(\phi_0, p'_0)$ at `hold`.
    FreeRoll(FreeRoll),
}

/// A sinusoidal forced roll.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ForcedRoll {
    /// Mean roll angle $\phi_0$, rad.
    pub phi0: f64,
    /// Amplitude $A$, rad.
    pub amplitude: f64,
    /// Reduced frequency $k = \Omega b/2V_\infty$.
    pub reduced_frequency: f64,
    /// Hold at $\phi_0$ after the impulsive start before the oscillation begins, $c_r/V$.
    pub hold: f64,
}

/// The free-to-roll rig: $I_{xx}\ddot\phi = \bar q S b\,C_l - c_f\dot\phi$, nondimensional.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FreeRoll {
    /// Initial roll angle at release, rad.
    pub phi0: f64,
    /// Initial roll rate at release, $p' = p c_r/V$.
    pub p0: f64,
    /// $C_1 = \rho S b c_r^2/2I_{xx}$ (see [`RollInertia`]).
    pub c1: f64,
    /// $C_2 = c_f c_r / I_{xx} V$.
    pub c2: f64,
    /// Time held at $\phi_0$ after the impulsive start before release, $c_r/V$.
    pub hold: f64,
    /// Time budget after release, $c_r/V$: a run that has not settled by then is `unsettled`.
    pub max_time: f64,
    /// Relative change of amplitude and period per cycle below which a cycle counts as settled.
    pub settle_tolerance: f64,
    /// Settled cycles needed in a row.
    pub settle_cycles: usize,
    /// Amplitude (rad) below which the motion has decayed.
    pub decay_floor: f64,
}

/// The nondimensional inertia and bearing damping of the roll equation from dimensional data.
///
/// With $t' = tV/c_r$: $\phi'' = C_1 C_l - C_2\phi'$,
/// $$C_1 = \frac{\rho S b\,c_r^2}{2 I_{xx}},\qquad C_2 = \frac{c_f\,c_r}{I_{xx}V}.$$
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RollInertia {
    /// $C_1$.
    pub c1: f64,
    /// $C_2$.
    pub c2: f64,
}

impl RollInertia {
    /// From density $\rho$, speed $V$, roll inertia $I_{xx}$, bearing friction $c_f$ (torque per
    /// rad/s), reference area $S$, span $b$ and root chord $c_r$, in one consistent unit system.
    pub fn from_dimensional(
        density: f64,
        speed: f64,
        ixx: f64,
        friction: f64,
        area: f64,
        span: f64,
        root_chord: f64,
    ) -> Result<Self, UnsteadyError> {
        let rho = positive("density", density, "a positive density")?;
        let v = positive("speed", speed, "a positive speed")?;
        let i = positive("Ixx", ixx, "a positive roll inertia")?;
        let cf = finite_in(
            "bearing_friction",
            friction,
            0.0,
            f64::MAX,
            "a friction coefficient >= 0",
        )?;
        let c1 = rho * area * span * root_chord * root_chord / (2.0 * i);
        let c2 = cf * root_chord / (i * v);
        if !(c1.is_finite() && c1 > 0.0 && c2.is_finite()) {
            return Err(UnsteadyError::InvalidInput {
                field: "Ixx",
                value: ixx,
                expected: "a roll inertia giving a finite rho S b c_r^2 / (2 Ixx)",
            });
        }
        Ok(Self { c1, c2 })
    }
}

impl FreeRoll {
    /// A release from `phi0` (rad) with the given inertia, and the default hold (5 $c_r/V$, about
    /// the time the starting vortex takes to leave the lattice's influence), budget (3000 $c_r/V$),
    /// and settling rules (0.5 % per cycle, three cycles, floor 0.05°).
    pub fn new(phi0: f64, inertia: RollInertia) -> Self {
        Self {
            phi0,
            p0: 0.0,
            c1: inertia.c1,
            c2: inertia.c2,
            hold: 5.0,
            max_time: 3000.0,
            settle_tolerance: 0.005,
            settle_cycles: 3,
            decay_floor: 0.05f64.to_radians(),
        }
    }
}

impl Motion {
    /// Check every parameter, naming its case key.
    pub fn validate(&self) -> Result<(), UnsteadyError> {
        let half_pi = std::f64::consts::FRAC_PI_2;
        match self {
            Motion::Impulsive { beta } => {
                finite_in(
                    "beta_deg",
                    beta.to_degrees(),
                    -89.0,
                    89.0,
                    "a sideslip in degrees within (-90, 90)",
                )?;
            }
            Motion::ForcedRoll(f) => {
                finite_in(
                    "phi0_deg",
                    f.phi0.to_degrees(),
                    -90.0,
                    90.0,
                    "a roll angle in degrees within [-90, 90]",
                )?;
                finite_in(
                    "amplitude_deg",
                    f.amplitude.to_degrees(),
                    0.0,
                    90.0,
                    "an amplitude in degrees within [0, 90]",
                )?;
                if (f.phi0.abs() + f.amplitude) > half_pi + 1e-12 {
                    return Err(UnsteadyError::InvalidInput {
                        field: "amplitude_deg",
                        value: f.amplitude.to_degrees(),
                        expected: "|phi0_deg| + amplitude_deg <= 90",
                    });
                }
                positive(
                    "reduced_frequency",
                    f.reduced_frequency,
                    "a positive reduced frequency k = Omega b / 2V",
                )?;
                finite_in(
                    "reduced_frequency",
                    f.reduced_frequency,
                    0.0,
                    10.0,
                    "a reduced frequency k <= 10",
                )?;
                finite_in("hold", f.hold, 0.0, 1e4, "a hold time in c_r/V within [0, 1e4]")?;
            }
            Motion::Ramp {
                phi0,
                rate,
                phi_end,
                hold,
            } => {
                finite_in(
                    "phi0_deg",
                    phi0.to_degrees(),
                    -90.0,
                    90.0,
                    "a roll angle in degrees within [-90, 90]",
                )?;
                finite_in(
                    "phi_end_deg",
                    phi_end.to_degrees(),
                    -90.0,
                    90.0,
                    "a roll angle in degrees within [-90, 90]",
                )?;
                finite_in(
                    "rate",
                    *rate,
                    -10.0,
                    10.0,
                    "a roll rate in rad per c_r/V within [-10, 10]",
                )?;
                finite_in("hold", *hold, 0.0, 1e4, "a hold time in c_r/V within [0, 1e4]")?;
            }
            Motion::Table { time, phi } => {
                if time.len() != phi.len() || time.len() < 2 {
                    return Err(UnsteadyError::BadTable {
                        row: 0,
                        reason: "time and phi need the same length, at least 2",
                    });
                }
                for (k, (&t, &f)) in time.iter().zip(phi).enumerate() {
                    if !t.is_finite() || !f.is_finite() || f.abs() > half_pi {
                        return Err(UnsteadyError::BadTable {
                            row: k,
                            reason: "time must be finite and |phi| <= 90 deg",
                        });
                    }
                    if k > 0 && t <= time[k - 1] {
                        return Err(UnsteadyError::BadTable {
                            row: k,
                            reason: "time must increase strictly",
                        });
                    }
                }
            }
            Motion::FreeRoll(f) => {
                finite_in(
                    "phi0_deg",
                    f.phi0.to_degrees(),
                    -90.0,
                    90.0,
                    "a roll angle in degrees within [-90, 90]",
                )?;
                finite_in("p0", f.p0, -10.0, 10.0, "a roll rate p c_r / V within [-10, 10]")?;
                positive("C1", f.c1, "a positive nondimensional inertia rho S b c_r^2 / 2 Ixx")?;
                finite_in("C2", f.c2, 0.0, 1e6, "a bearing damping >= 0")?;
                finite_in("hold", f.hold, 0.0, 1e4, "a hold time in c_r/V within [0, 1e4]")?;
                positive("max_time", f.max_time, "a positive time budget in c_r/V")?;
                positive("settle_tolerance", f.settle_tolerance, "a positive relative tolerance")?;
                positive("decay_floor", f.decay_floor, "a positive amplitude floor")?;
                if f.phi0 == 0.0 && f.p0 == 0.0 {
                    return Err(UnsteadyError::InvalidInput {
                        field: "phi0_deg",
                        value: 0.0,
                        expected: "a non-zero initial disturbance (phi0_deg or p0)",
                    });
                }
            }
        }
        Ok(())
    }

    /// Prescribed $(\phi, p')$ at time $t'$ (not for free roll, which returns its release state).
    pub fn prescribed(&self, t: f64, ref_span: f64) -> (f64, f64) {
        match self {
            Motion::Impulsive { .. } => (0.0, 0.0),
            Motion::ForcedRoll(f) => {
                if t < f.hold {
                    (f.phi0, 0.0)
                } else {
                    let w = 2.0 * f.reduced_frequency / ref_span;
                    let s = w * (t - f.hold);
                    (f.phi0 + f.amplitude * s.sin(), f.amplitude * w * s.cos())
                }
            }
            Motion::Ramp {
                phi0,
                rate,
                phi_end,
                hold,
            } => {
                if t < *hold {
                    (*phi0, 0.0)
                } else {
                    let phi = phi0 + rate * (t - hold);
                    let past = if *rate >= 0.0 { phi >= *phi_end } else { phi <= *phi_end };
                    if past { (*phi_end, 0.0) } else { (phi, *rate) }
                }
            }
            Motion::Table { time, phi } => {
                let n = time.len();
                if t <= time[0] {
                    return (phi[0], 0.0);
                }
                if t >= time[n - 1] {
                    return (phi[n - 1], 0.0);
                }
                let k = time.partition_point(|&x| x <= t).max(1);
                let slope = (phi[k] - phi[k - 1]) / (time[k] - time[k - 1]);
                (phi[k - 1] + slope * (t - time[k - 1]), slope)
            }
            Motion::FreeRoll(f) => (f.phi0, if t < f.hold { 0.0 } else { f.p0 }),
        }
    }

    /// Sideslip of the impulsive start (0 otherwise).
    pub(crate) fn beta(&self) -> f64 {
        match self {
            Motion::Impulsive { beta } => *beta,
            _ => 0.0,
        }
    }

    /// Name of the motion as in the case file.
    pub fn name(&self) -> &'static str {
        match self {
            Motion::Impulsive { .. } => "impulsive",
            Motion::ForcedRoll(_) => "forced-roll",
            Motion::Ramp { .. } => "ramp",
            Motion::Table { .. } => "table",
            Motion::FreeRoll(_) => "free-roll",
        }
    }
}

/// Fluid velocity in wing-fixed geometry axes at angle of attack `alpha`, roll `phi` and sideslip
/// `beta` (all rad), per unit $V_\infty$. With $\beta = 0$ the rolled form; with $\phi = 0$ the
/// sideslipped form (the module's two formulas, composed).
pub fn body_freestream(alpha: f64, phi: f64, beta: f64) -> [f64; 3] {
    let (sa, ca) = alpha.sin_cos();
    let (sb, cb) = beta.sin_cos();
    let (sp, cp) = phi.sin_cos();
    // at phi = 0: (ca cb, -sb, sa cb); rolling rotates (y, z) by phi about x
    let (y0, z0) = (-sb, sa * cb);
    [ca * cb, y0 * cp - z0 * sp, y0 * sp + z0 * cp]
}
