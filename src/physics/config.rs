//! Aircraft configuration: the data of one aircraft, read from a TOML file.
//!
//! All quantities are SI (kg, m, s, rad, N). Positions are in body axes
//! (x forward, y right, z down) relative to the centre of gravity.
//! The model holds a *list* of main rotors, so a tandem or side-by-side
//! configuration is a data change, not a code change.

use serde::Deserialize;

/// A complete aircraft.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AircraftConfig {
    /// Short identifier, e.g. "bo105".
    pub name: String,
    /// Free text shown in reports.
    #[serde(default)]
    pub description: String,
    pub mass: MassConfig,
    /// One or more main rotors with individually flapping blades.
    pub main_rotor: Vec<MainRotorConfig>,
    /// Optional anti-torque rotor (absent on a tandem).
    #[serde(default)]
    pub tail_rotor: Option<TailRotorConfig>,
    #[serde(default)]
    pub horizontal_stabilizer: Option<SurfaceConfig>,
    #[serde(default)]
    pub vertical_stabilizer: Option<SurfaceConfig>,
    pub fuselage: FuselageConfig,
}

/// Rigid-body mass properties about the centre of gravity, body axes.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MassConfig {
    /// Total mass, kg.
    pub mass: f64,
    /// Moments of inertia, kg m^2.
    pub ixx: f64,
    pub iyy: f64,
    pub izz: f64,
    /// Product of inertia Ixz = integral of x z dm, kg m^2 (positive for a nose-down principal axis).
    pub ixz: f64,
}

/// Direction of rotor rotation seen from above (looking along +z_h).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Rotation {
    Counterclockwise,
    Clockwise,
}

/// A main rotor with rigid, individually flapping blades.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MainRotorConfig {
    /// Name used as prefix of the rotor's state names, e.g. "main".
    pub name: String,
    /// Number of blades N (>= 2).
    pub blades: usize,
    /// Tip radius R, m.
    pub radius: f64,
    /// Rotor speed Omega, rad/s (constant: ideal governor).
    pub omega: f64,
    /// Blade chord at the root cutout, m.
    pub chord: f64,
    /// Blade chord at the tip, m (defaults to `chord`: untapered).
    #[serde(default)]
    pub chord_tip: Option<f64>,
    /// Linear twist theta_tw, rad (theta = theta0 + theta_tw r/R).
    pub twist: f64,
    /// Section lift-curve slope a0, 1/rad.
    pub lift_slope: f64,
    /// Maximum section lift coefficient magnitude (stall cap).
    pub cl_max: f64,
    /// Profile drag C_d = d0 + d1 |alpha| + d2 alpha^2.
    pub drag_d0: f64,
    pub drag_d1: f64,
    pub drag_d2: f64,
    /// Flap moment of inertia about the hinge, kg m^2.
    pub flap_inertia: f64,
    /// Flap hinge offset from the shaft, m.
    pub hinge_offset: f64,
    /// Flap hinge spring, N m/rad.
    pub flap_spring: f64,
    /// Root cutout as a fraction of R (0 <= cutout < 1).
    pub root_cutout: f64,
    /// Tip-loss factor B (lift only inboard of B R); 1 = no tip loss.
    pub tip_loss: f64,
    /// Forward shaft tilt gamma_s, rad (rotation of hub axes about body y; positive tilts thrust forward).
    pub shaft_tilt_forward: f64,
    /// Lateral shaft tilt, rad (rotation about body x; positive tilts thrust to starboard).
    #[serde(default)]
    pub shaft_tilt_lateral: f64,
    /// Hub centre in body axes relative to the CG, m.
    pub position: [f64; 3],
    pub rotation: Rotation,
    /// Number of Gauss-Legendre radial stations per blade (default 10).
    #[serde(default = "default_stations")]
    pub radial_stations: usize,
}

fn default_stations() -> usize {
    10
}

/// Anti-torque rotor: actuator disc with blade-element thrust and uniform momentum inflow.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TailRotorConfig {
    pub blades: usize,
    /// m
    pub radius: f64,
    /// m
    pub chord: f64,
    /// rad/s
    pub omega: f64,
    /// 1/rad
    pub lift_slope: f64,
    /// Mean profile drag coefficient.
    pub drag_d0: f64,
    /// Hub position in body axes relative to the CG, m.
    pub position: [f64; 3],
    /// Unit thrust direction in body axes for positive collective (+y for a counterclockwise main rotor).
    pub thrust_axis: [f64; 3],
}

/// A lifting surface (tailplane or fin): flat plate with linear lift up to a stall cap.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SurfaceConfig {
    /// m^2
    pub area: f64,
    /// 1/rad
    pub lift_slope: f64,
    /// Incidence, rad. Tailplane: nose-up positive. Fin: positive gives side force to starboard at zero sideslip.
    pub incidence: f64,
    /// Aerodynamic centre in body axes relative to the CG, m.
    pub position: [f64; 3],
    /// Maximum lift coefficient magnitude (default 1.0).
    #[serde(default = "default_surface_cl_max")]
    pub cl_max: f64,
}

fn default_surface_cl_max() -> f64 {
    1.0
}

/// Fuselage aerodynamics as cubic polynomials in alpha and beta (rad), measured at a
/// reference speed and density and scaled with dynamic pressure. Coefficients are
/// [c0, c1, c2, c3] of c0 + c1 a + c2 a^2 + c3 a^3; forces in N, moments in N m, body axes.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FuselageConfig {
    /// m/s
    pub reference_speed: f64,
    /// kg/m^3
    pub reference_density: f64,
    /// Multiplies all forces and moments.
    #[serde(default = "default_scale")]
    pub scale: f64,
    /// Largest |alpha|, |beta| the polynomials are valid for, rad; inputs are clamped to it.
    pub valid_angle: f64,
    pub x_alpha: [f64; 4],
    pub z_alpha: [f64; 4],
    pub m_alpha: [f64; 4],
    pub y_beta: [f64; 4],
    pub n_beta: [f64; 4],
}

fn default_scale() -> f64 {
    1.0
}

/// A configuration problem: which file, which key, what is wrong.
#[derive(Debug, Clone, PartialEq)]
pub struct ConfigError {
    /// File name (or built-in aircraft name) the configuration came from.
    pub file: String,
    /// Dotted key path, e.g. `main_rotor[0].radius` (empty if the whole file is at fault).
    pub key: String,
    /// What is wrong, in one line.
    pub problem: String,
}

impl std::fmt::Display for ConfigError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.key.is_empty() {
            write!(f, "{}: {}", self.file, self.problem)
        } else {
            write!(f, "{}: {}: {}", self.file, self.key, self.problem)
        }
    }
}

impl std::error::Error for ConfigError {}
