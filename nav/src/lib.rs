//! # schuler-nav — earth model and navigation frames
//!
//! Pure functions and plain types: it must not know FMI, files or the command line.
//!
//! Shared geodesy and kinematics for the Schuler truth and strapdown-INS
//! FMUs: WGS-84 constants ([`wgs84`]), radii of curvature ([`radii`]),
//! gravity ([`gravity`]), frame rates ([`rates`]), a pole-safe position
//! representation ([`position`]), geodetic/ECEF conversion ([`ecef`]),
//! attitude representations ([`attitude`]), the position error between
//! two positions ([`error`]), the IMU grades of the INS ([`imu_grade`]), a GNSS receiver's
//! outage list ([`outages`]) and the
//! Allan variance of an IMU's output, with the lines IEEE Std 952 reads from it ([`allan`]).
//!
//! Every public function names the equation it implements: "seed eq. N"
//! refers to the seed report (Ramadani 2023, *Aircraft flight simulation*),
//! "Groves eq. N" to P. D. Groves, *Principles of GNSS, Inertial, and
//! Multisensor Integrated Navigation Systems*, 2nd ed. (2013). Where the seed
//! has a typo the standard form is implemented and the typo documented
//! (seed eqs. 2, 7, 11, 15, 20).
//!
//! ## Conventions (used throughout)
//!
//! **Units.** SI only: metres, seconds, radians, m/s, m/s², rad/s.
//!
//! **Frames.**
//!
//! | symbol | frame | axes |
//! |---|---|---|
//! | `i` | ECI (inertial) | coincides with `e` at `t = 0`, does not rotate |
//! | `e` | ECEF | `z` spin axis (north), `x` Greenwich/equator, `y` 90° E |
//! | `n` | local navigation, **NED** | north, east, down (down = −ellipsoid normal) |
//! | `w` | wander azimuth | NED rotated about down by wander angle `α` (see [`position`]) |
//! | `b` | body, **FRD** | forward (nose), right (starboard wing), down |
//!
//! **Geodetic coordinates.** Latitude `lat` = `L` (geodetic, the seed's
//! `λ`), longitude `lon` = `λ` (positive east, the seed's `φ_L`, wrapped to
//! (−π, π]), `h` height above the WGS-84 ellipsoid (positive up). See
//! [`ecef::Llh`].
//!
//! **Rotation matrices.** `c_ab` (Groves `C_b^a`) resolves a vector from
//! frame `b` into frame `a`: `x_a = c_ab · x_b`. Indices chain:
//! `c_ac = c_ab · c_bc`, and `c_ba = c_abᵀ`. So `c_nb` is body → NED
//! (the seed's `T_IB`, eq. 11), `c_ne` is ECEF → NED (Groves eq. 2.150),
//! `c_en` NED → ECEF, `c_ew` wander → ECEF.
//!
//! **Quaternions.** Hamilton algebra, scalar first `[w, x, y, z]`; `q_ab`
//! is the quaternion of `c_ab`: `x_a = q_ab ⊗ x_b ⊗ q_ab*`,
//! `q_ac = q_ab ⊗ q_bc`. Stored as [`nalgebra::UnitQuaternion`] (whose `*`
//! is this product and whose `q * v` this rotation).
//!
//! **Rotation vectors.** `ρ_ab` with `c_ab = exp([ρ_ab ×])`.
//!
//! **Angular rates.** `w_xy_z` = `ω_xy^z`: rate of frame `y` relative to frame
//! `x`, resolved in frame `z`. `w_ie_n` earth rate in NED, `w_en_n`
//! transport rate (NED w.r.t. ECEF) in NED, `w_in_n = w_ie_n + w_en_n`,
//! `w_ib_b` body rate w.r.t. inertial space in body axes (what gyros
//! measure), `w_nb_b = w_ib_b − c_nbᵀ w_in_n`. Kinematics:
//! `ċ_ab = c_ab [ω_ab^b ×]` (seed eq. 12).
//!
//! **Vectors.** `v_n` earth-referenced velocity resolved in NED
//! `[v_N, v_E, v_D]` (seed's `V_V` is `v_D`: `ḣ = −v_D`); `f_b` specific
//! force in body axes (what accelerometers measure); `g_n` gravity in NED,
//! *down positive* (gravity = gravitation + centrifugal, see [`gravity`]).
//! Frame-tagged newtypes were considered but not used: vectors are plain
//! `nalgebra::Vector3<f64>` and the frame is always the name suffix.
//!
//! **Euler angles.** Aerospace 3-2-1: yaw `ψ` about down, pitch `θ` about the
//! new `y`, roll `φ` about the new `x`; `c_nb = R_z(ψ) R_y(θ) R_x(φ)`
//! ([`attitude::Euler`]).
//!
//! ## Precision
//!
//! Closed forms are evaluated to a few ulp; the ECEF ↔ geodetic conversion
//! round-trips to ≈ 1e-9 m (one ulp of an ECEF coordinate); position
//! propagation with [`position::Position::advance`] is 4th order.

#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod allan;
pub mod attitude;
pub mod ecef;
pub mod error;
pub mod geodesic;
pub mod gravity;
pub mod imu_grade;
pub mod outages;
pub mod position;
pub mod radii;
pub mod rates;
pub mod strapdown;
pub mod wgs84;

/// The linear-algebra crate used in the public API (`Vector3`, `Matrix3`,
/// `UnitQuaternion`), re-exported so dependants use the same version.
pub use nalgebra;

pub use attitude::Euler;
pub use ecef::Llh;
pub use gravity::GravityModel;
pub use imu_grade::ImuGrade;
pub use position::Position;
