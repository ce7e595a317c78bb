//! The stages of a step, declared once: the enum, their order and their names. Below every
//! module that names a stage (the schedule in the crate root, the stage timings of
//! [`crate::diagnostics`]).

use bevy_ecs::prelude::SystemSet;

/// Declares the stages once: the enum, their order (the chain) and their names.
macro_rules! stages {
    ($($(#[$doc:meta])* $stage:ident => $name:literal,)*) => {
        /// The stages of one step, in order. Each names what it reads and writes.
        #[derive(SystemSet, Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum SphSystems {
            $($(#[$doc])* $stage,)*
        }

        impl SphSystems {
            /// Every stage, in the order a step runs them.
            pub const ALL: [SphSystems; [$(Self::$stage),*].len()] = [$(Self::$stage),*];

            pub fn name(self) -> &'static str {
                match self {
                    $(Self::$stage => $name,)*
                }
            }
        }
    };
}

stages! {
    /// Reads Position; writes the [`Neighbours`](crate::pairs::neighbours::Neighbours) resource (searched again when stale).
    NeighbourGrid => "neighbour_grid",
    /// The sums that read positions only ([`density`](crate::integrate::density)): reads Position, DensityOffset; writes,
    /// for Verlet, Density and Volume, and with shifting ShiftSums.
    Density => "density",
    /// The fluid pass (group 1, [`terms::fluid`](crate::terms::fluid)): reads Position, Velocity, Density, Volume,
    /// ShiftSums; writes PressureTerm (Eq. 3), DensityRate (Eq. 14 for the leapfrog), Acceleration without the surface
    /// force (Eq. 15 and for IIF Eq. 35), NearestNeighbour, for CSF or shifting
    /// PositionDivergence, SurfaceFlag and Normal (Eqs. 27, 28), and with shifting ShiftDirection.
    Interactions => "interactions",
    /// The model's surface pass (group 2, [`terms::surface`](crate::terms::surface)): reads Position, Volume,
    /// Density, SurfaceFlag, Normal; writes Curvature (Eq. 29) and adds the CSF force to
    /// Acceleration (Eq. 25); for the tangent delta, the line tension alone
    /// ([`surface_polygon`](crate::surface_tension::surface_polygon)), from Position and PositionDivergence.
    SurfaceTension => "surface_tension",
    /// Reads Acceleration, DensityRate; writes Position, Velocity and the [`SimClock`](crate::integrate::SimClock), and
    /// for the leapfrog Density, the previous values and Volume (Eqs. 16-24), for Verlet
    /// DensityOffset; with shifting, then moves Position by ShiftDirection
    /// ([`terms::shifting`](crate::terms::shifting)).
    Integrate => "integrate",
    /// Reads Position, Velocity, Density, NearestNeighbour; writes [`Diagnostics`](crate::diagnostics::Diagnostics).
    Diagnostics => "diagnostics",
}
