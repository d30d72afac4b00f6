//! What to sweep: configurations × flight conditions × angles of attack, and how.
//!
//! Radians, seconds and the case's consistent units (ft–slug or m–kg) inside.

use crate::error::SweepError;
use crate::oracle::AeroSource;
use serde::Serialize;
use std::f64::consts::FRAC_PI_2;
use wingrock_dynamics::{FlightCondition, MassProperties};
use wingrock_solver::{Dof, OnsetOptions, OuterIterationOptions};

/// One configuration: a name, its aerodynamics and its mass properties.
#[derive(Debug, Clone)]
pub struct Configuration {
    /// Name for output.
    pub name: String,
    /// The aerodynamic model to build (once).
    pub aero: AeroSource,
    /// Mass properties (1-DOF: `ixx` only; 3-DOF: mass, I_xx, I_zz, I_xz).
    pub mass: MassProperties,
}

/// How the pitch attitude θ (the gravity term of the 3-DOF side-force equation) follows α.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Pitch {
    /// $\theta = \alpha + \gamma$: a fixed flight-path angle γ, rad (0: level flight, θ = α).
    FlightPath {
        /// γ, rad.
        gamma: f64,
    },
    /// A fixed pitch attitude θ, rad, whatever α (the onset search then holds
    /// $\gamma = \theta - \alpha$ of the first swept α fixed, an approximation).
    Fixed {
        /// θ, rad.
        theta: f64,
    },
}

/// One flight condition (speed, density, gravity, pitch attitude).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FlightPoint {
    /// Name for output (e.g. "V = 50").
    pub name: String,
    /// True airspeed V.
    pub speed: f64,
    /// Air density ρ.
    pub density: f64,
    /// Gravity g.
    pub gravity: f64,
    /// Pitch attitude.
    pub pitch: Pitch,
}

impl FlightPoint {
    /// The flight condition at α (rad).
    pub fn at(&self, alpha: f64) -> FlightCondition {
        FlightCondition {
            speed: self.speed,
            density: self.density,
            alpha_s: alpha,
            theta: match self.pitch {
                Pitch::FlightPath { gamma } => alpha + gamma,
                Pitch::Fixed { theta } => theta,
            },
            gravity: self.gravity,
        }
    }
}

/// Which points get a cycle detail (the C_l–φ loops, time history and phase portrait).
#[derive(Debug, Clone, PartialEq, Default)]
pub enum DetailSelection {
    /// None.
    #[default]
    None,
    /// For each configuration and flight, the α of the largest stable amplitude.
    AtMaxAmplitude,
    /// These α (rad), each matched to the nearest swept α within [`ALPHA_MATCH`].
    Alphas(Vec<f64>),
}

/// A requested detail α matches a swept α within this (rad): degree-to-radian rounding,
/// with a wide margin (1e-9 rad = 6e-8 deg).
pub const ALPHA_MATCH: f64 = 1e-9;

/// Options of the cycle details.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DetailOptions {
    /// Initial bank angle of the simulation, rad (≠ 0).
    pub phi0: f64,
    /// Samples along the theory loop (≥ 3).
    pub loop_points: usize,
    /// Largest number of samples of the whole time history.
    pub history_points: usize,
    /// Samples per period of the last simulated cycles (phase portrait and loop).
    pub points_per_period: usize,
    /// Number of last cycles sampled finely.
    pub last_cycles: usize,
}

impl Default for DetailOptions {
    /// 5° start (as `wingrock simulate`), 201 loop points, at most 12 000 history points (60
    /// per period), 200 points per period over the last 2 cycles.
    fn default() -> Self {
        Self {
            phi0: 5f64.to_radians(),
            loop_points: 201,
            history_points: 12_000,
            points_per_period: 200,
            last_cycles: 2,
        }
    }
}

/// Options of a sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepOptions {
    /// Memory budget of the aerodynamic models, bytes: [`SweepSpec::validate`] refuses a sweep
    /// whose [`SweepSpec::model_memory_estimate`] exceeds it, before anything is built.
    pub max_model_memory: u64,
    /// The outer iteration at each point (its `dof` is the sweep's).
    pub outer: OuterIterationOptions,
    /// The onset search (its `dof` is replaced by `outer.dof`).
    pub onset: OnsetOptions,
    /// Which points get a cycle detail.
    pub details: DetailSelection,
    /// How the details are computed.
    pub detail: DetailOptions,
}

impl Default for SweepOptions {
    fn default() -> Self {
        Self {
            outer: OuterIterationOptions::default(),
            onset: OnsetOptions::default(),
            details: DetailSelection::None,
            detail: DetailOptions::default(),
            max_model_memory: DEFAULT_MAX_MODEL_MEMORY,
        }
    }
}

/// A whole sweep: every configuration × every flight × every α, in this order.
#[derive(Debug, Clone)]
pub struct SweepSpec {
    /// Configurations (at least one).
    pub configurations: Vec<Configuration>,
    /// Flight conditions (at least one).
    pub flights: Vec<FlightPoint>,
    /// Angles of attack, rad, each in (0, π/2); kept in the given order (duplicates allowed).
    pub alphas: Vec<f64>,
    /// How.
    pub options: SweepOptions,
}

/// Largest number of points (configurations × flights × α) of one sweep: a bound on memory and
/// time (each point keeps its iteration history), far above any plot's need.
pub const MAX_POINTS: usize = 100_000;

/// Default [`SweepOptions::max_model_memory`]: 4 GiB. Every configuration's factored influence
/// matrix is kept for the whole sweep (the onset search reuses it), so the peak is their sum:
/// a symmetric lattice of n vortices holds two (n/2)² halves, 4n² bytes (268 MiB at the 8192
/// cap; 287 MB measured per configuration in issue 13), an asymmetric one 8n². 4 GiB admits 15
/// configurations at the vortex cap, or any number of the fixtures' lattices (≤ 2·10³ vortices,
/// 16 MB each), and stays below the memory of a small CI runner.
pub const DEFAULT_MAX_MODEL_MEMORY: u64 = 4 << 30;

fn invalid(field: &'static str, value: f64, expected: &'static str) -> SweepError {
    SweepError::InvalidInput { field, value, expected }
}

impl SweepSpec {
    /// Bytes the configurations' aerodynamic models will hold at once (their influence
    /// matrices; see [`DEFAULT_MAX_MODEL_MEMORY`]), from the lattices alone (nothing is
    /// factored). Derivative tables and prebuilt models count as 0.
    pub fn model_memory_estimate(&self) -> Result<u64, SweepError> {
        let mut total = 0u64;
        for c in &self.configurations {
            total = total.saturating_add(c.aero.memory_estimate().map_err(|source| SweepError::Build {
                configuration: c.name.clone(),
                source,
            })?);
        }
        Ok(total)
    }

    /// Check the spec before anything is built, including the memory estimate against
    /// [`SweepOptions::max_model_memory`].
    pub fn validate(&self) -> Result<(), SweepError> {
        if self.configurations.is_empty() {
            return Err(invalid("sweep.configurations", 0.0, "at least one configuration"));
        }
        if self.flights.is_empty() {
            return Err(invalid("sweep.flights", 0.0, "at least one flight condition"));
        }
        if self.alphas.is_empty() {
            return Err(invalid("sweep.alpha", 0.0, "at least one angle of attack"));
        }
        let n = self.configurations.len() * self.flights.len() * self.alphas.len();
        if n > MAX_POINTS {
            return Err(invalid("sweep points", n as f64, "at most 100000 points"));
        }
        for &a in &self.alphas {
            if !(a.is_finite() && a > 0.0 && a < FRAC_PI_2) {
                return Err(invalid("sweep.alpha", a, "an angle of attack in (0, pi/2) rad"));
            }
        }
        for f in &self.flights {
            f.at(self.alphas[0]).validate().map_err(|e| SweepError::Point {
                configuration: String::new(),
                flight: f.name.clone(),
                alpha_deg: crate::error::degrees(self.alphas[0]),
                source: e.into(),
            })?;
        }
        for c in &self.configurations {
            let check = match self.options.outer.dof {
                Dof::One => c.mass.validate_1dof(),
                Dof::Three => c.mass.validate_3dof(),
            };
            check.map_err(|e| SweepError::Point {
                configuration: c.name.clone(),
                flight: String::new(),
                alpha_deg: crate::error::degrees(self.alphas[0]),
                source: e.into(),
            })?;
        }
        let d = &self.options.detail;
        if !(d.phi0.is_finite() && d.phi0 != 0.0 && d.phi0.abs() < FRAC_PI_2) {
            return Err(invalid(
                "detail.phi0",
                d.phi0,
                "a nonzero bank angle in (-pi/2, pi/2) rad",
            ));
        }
        for (field, v, min) in [
            ("detail.loop_points", d.loop_points, 3),
            ("detail.history_points", d.history_points, 10),
            ("detail.points_per_period", d.points_per_period, 8),
            ("detail.last_cycles", d.last_cycles, 1),
        ] {
            if v < min {
                return Err(invalid(field, v as f64, "a larger count (see DetailOptions)"));
            }
        }
        let need = self.model_memory_estimate()?;
        if need > self.options.max_model_memory {
            return Err(SweepError::MemoryBudget {
                configurations: self.configurations.len(),
                estimate_mib: need.div_ceil(1 << 20),
                budget_mib: self.options.max_model_memory >> 20,
            });
        }
        if let DetailSelection::Alphas(list) = &self.options.details {
            for &a in list {
                if !self.alphas.iter().any(|&s| (s - a).abs() <= ALPHA_MATCH) {
                    return Err(invalid("detail alpha", a, "one of the swept angles of attack (rad)"));
                }
            }
        }
        Ok(())
    }
}
