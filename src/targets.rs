//! The paper's results, the targets the report checks, and the tolerances of the validation
//! tests: each named once, with why it is what it is. All are relative errors (1 = 100%)
//! unless a unit is given.

/// Paper: kappa R error of the static CSF droplet, 0.4% (docs/theory.md section 4).
pub const PAPER_CSF_KAPPA_ERROR: f64 = 0.004;
/// Paper: kappa R error of the static IIF droplet, about 3%.
pub const PAPER_IIF_KAPPA_ERROR: f64 = 0.03;
/// Paper: mode-2 period error of the oscillating droplet, about 0.5%.
pub const PAPER_PERIOD_ERROR: f64 = 0.005;
/// Paper: max |rho/rho0 - 1| over the first period, 0.6% (at t = 0.015 s).
pub const PAPER_DENSITY_DEVIATION: f64 = 0.006;

/// Beyond the paper: kappa R_c within 0.1% of 1, four times the paper's accuracy.
pub const KAPPA_ERROR: f64 = 0.001;
/// Beyond the paper: the mode-2 period within 0.2% at the finest resolution.
pub const PERIOD_ERROR_FINEST: f64 = 0.002;
/// Beyond the paper: the mode-2 damping rate within 10% of viscous theory.
pub const DAMPING_ERROR: f64 = 0.1;
/// Beyond the paper: spurious currents of the static droplet below a capillary number
/// mu |v|max / sigma of 1e-4.
pub const CAPILLARY_NUMBER: f64 = 1e-4;
/// The static droplet's interior pressure, averaged over the second half of a Laplace start,
/// within 1% of sigma/R_eq: the scenes' stated expectation, ten times the curvature target.
pub const LAPLACE_PRESSURE_ERROR: f64 = 0.01;

/// Spread (std) of kappa R_c over the static CSF surface below 2%: twice the measured 0.9%
/// at N = 331, so that an uneven surface force fails.
pub const KAPPA_SPREAD: f64 = 0.02;
/// Drift of the static droplet's R_c from R below a tenth of a spacing (in Δs).
pub const SURFACE_RADIUS_DRIFT: f64 = 0.1;
/// The IIF surface at least ten times as unevenly curved as CSF's (measured 30 times):
/// the paper's Figure 2 contrast.
pub const IIF_SPREAD_RATIO: f64 = 10.0;
/// The period of r_x within 1% of T(R_eq): its single maxima scatter by about 0.8% from
/// period to period (the extreme particle jitters), so it cannot be held to the paper's 0.5%.
pub const RX_PERIOD_ERROR: f64 = 0.01;
/// The paper's scene's mode-2 decay rate with the paper's numerics, measured 1.34 1/s against
/// 4 nu/R^2 = 1.0 1/s: +34% of numerical dissipation at N = 1261 (docs/validation.md).
pub const PAPER_SCENE_DAMPING_EXCESS: f64 = 0.34;
/// How far that excess may move: 5 points of 4 nu/R^2, more than run-to-run round-off
/// (none: runs are bit-identical) and less than a change of the viscous or surface operator
/// moves it (tens of points, docs/theory.md section 9).
pub const DAMPING_EXCESS_TOLERANCE: f64 = 0.05;
/// The demo's claim: the engine's default numerics damp the paper's drop within 10% of the
/// exact gamma(R_eq) at N = 1261 (measured +3.0% over three periods, +4.4% over twenty); the
/// bound is the liquids matrix's for Oh >= 5e-3, which the demo's N and Oh do not need relaxed.
pub const DEFAULT_NUMERICS_DAMPING_ERROR: f64 = 0.1;

/// The liquids matrix: the mode-2 damping of a liquid within 10% of the exact gamma(R_eq) at N = 4921
/// where Oh >= 5e-3, and within 25% below, where the numerical damping weighs more against a
/// weak viscous one.
pub const LIQUID_DAMPING_ERROR: f64 = 0.1;
pub const LIQUID_DAMPING_ERROR_LOW_OH: f64 = 0.25;
pub const LIQUID_LOW_OHNESORGE: f64 = 5e-3;
/// The liquids matrix: the mode-2 period of every small-amplitude liquid within 0.3% of the exact
/// T(R_eq) at N = 4921, tighter than the paper's 0.5%; checked at the release's amplitude.
pub const LIQUID_PERIOD_ERROR: f64 = 0.003;
/// The liquids matrix: with no viscosity all damping is numerical; at most 0.5% of the amplitude lost
/// per period at N = 4921 (about 13% over the 20 periods the drop must run).
pub const INVISCID_LOSS_PER_PERIOD: f64 = 0.005;

/// The bodies: a merged or relaxed drop's final r_eq within 0.5% of the r_eq of the particles'
/// area at the start (the lattice fills each body's shape to within its edge's half row).
pub const BODY_RADIUS: f64 = 0.005;
/// The bodies: the joint area of coalescing drops constant to 0.5%, as the final r_eq.
pub const BODY_AREA: f64 = 0.005;
/// The bodies: a merged drop's interior pressure within 2% of sigma / r_eq.
pub const BODY_LAPLACE: f64 = 0.02;
/// The bodies: a mode's period within 2% of the exact once its amplitude is below 0.05.
pub const BODY_PERIOD: f64 = 0.02;
/// The bodies: its decay rate within 25% of the exact where Oh >= 0.02 (below, the numerical
/// damping weighs more against a weak viscous one).
pub const BODY_DAMPING: f64 = 0.25;
pub const BODY_DAMPING_OHNESORGE: f64 = 0.02;
/// Viscous coalescence: the neck within 10% of Hopper's from tau = 0.2 to 2.
pub const HOPPER_NECK: f64 = 0.1;
pub const HOPPER_FROM: f64 = 0.2;
/// Collisions: the total momentum's drift within 1% of one drop's, the angular momentum within
/// 2% of its start.
pub const COLLISION_MOMENTUM: f64 = 0.01;
pub const COLLISION_ANGULAR: f64 = 0.02;
/// The sheet's ends within 5% of the Taylor-Culick speed once each has travelled 5 h.
pub const SHEET_SPEED: f64 = 0.05;
/// The sheet's half: its momentum within 1% of 2 sigma t while its middle is at rest, the
/// balance that makes the Taylor-Culick speed exact (T32), which holds for any rim; 1% is four
/// times the flux rho u^2 h of the middle moving at u = 5% of V, the most it moves then.
pub const SHEET_MOMENTUM: f64 = 0.01;
/// Free fall: the centroid's acceleration within 0.1% of g.
pub const FREE_FALL: f64 = 0.001;
/// The tank: the walls' force within 1% of the weight, the pressure's gradient within 3% of
/// rho g and its value at the floor within 1% of rho g H, the largest speed after settling below
/// 1e-3 sqrt(g H).
pub const WALL_WEIGHT: f64 = 0.01;
pub const HYDROSTATIC_GRADIENT: f64 = 0.03;
pub const HYDROSTATIC_PRESSURE: f64 = 0.01;
pub const SPURIOUS_SPEED: f64 = 1e-3;
/// A drop at rest on a wall: its measured contact angle within 3 degrees of the wall's (the
/// advancing and receding drops' within 2 degrees of each other); without gravity its height
/// and base within 2% of the exact cap's (the base within 5% above 135 degrees, a short chord),
/// under gravity within 3% of the exact Young-Laplace drop's; the walls' force within 2% of its
/// exact value, and with the surface force the weight within 1% of the larger of the weight and
/// 2 sigma sin theta.
pub const CONTACT_ANGLE: f64 = 3.0;
pub const ANGLE_GAP: f64 = 2.0;
pub const CAP_SHAPE: f64 = 0.02;
pub const CAP_SHORT_BASE: f64 = 0.05;
pub const GRAVITY_HEIGHT: f64 = 0.03;
pub const WALL_FORCE: f64 = 0.02;
pub const FORCE_BALANCE: f64 = 0.01;
