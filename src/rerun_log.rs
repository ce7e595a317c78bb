//! Rerun logging (the `rerun` feature), as an ECS system of the application: at every output
//! sample ([`droplet_systems::Simulation::sample`] runs it after the surface probe) the particles, the surface
//! normals, the droplet outline and the scalar series go to a `.rrd` file or a running
//! viewer, on a `sim_time` timeline (s) and a `step` sequence; the scene and the run's
//! summary go as text documents. The system only reads the simulation: Position,
//! SurfaceFlag, Normal, Curvature, Density, the Diagnostics, SimClock and Neighbours
//! resources, and the logger resource that holds the recording stream; a frame's error goes
//! into a resource that the run loop checks after each sample ([`take_error`]).
//!
//! Entity paths:
//! - `droplet/particles`: points at radius Δs/2; surface particles coloured by kappa R
//!   (viridis over [0.5, 1.5]), interior ones by rho/rho0 - 1 (blue through white to red
//!   over ±1%), both fixed scales so that colours compare across frames and runs;
//! - `droplet/normals`: the inward normals of the surface particles as arrows of length Δs;
//! - `droplet/outline`: a closed line per drop (the drops of drops.csv, found again at the
//!   sample), through its surface particles ordered by angle about the drop's centroid;
//! - `series/<name>`: r_x, r_y (m), kinetic_energy (J/m), max_density_deviation, dt (s),
//!   surface_count;
//! - `scene` (YAML of the scene as run) and `summary` (summary.json), static.

#[cfg(feature = "rerun")]
pub use with_sdk::{Logger, finish, take_error};
#[cfg(not(feature = "rerun"))]
pub use without_sdk::{Logger, finish, take_error};

#[cfg(feature = "rerun")]
mod with_sdk {
    use crate::scene::{RerunSink, Scene};
    use anyhow::{Context, Result};
    use bevy_ecs::prelude::{Query, Res, ResMut, Resource};
    use droplet_systems::Simulation;
    use droplet_systems::diagnostics::Diagnostics;
    use droplet_systems::integrate::SimClock;
    use droplet_systems::pairs::neighbours::Neighbours;
    use droplet_systems::particles::components::{Curvature, Density, Normal, Position, SurfaceFlag};
    use droplet_systems::particles::drops::{Drops, LINK_SPACINGS};
    use droplet_systems::walls::Walls;
    use glam::DVec2;
    use plotters::style::colors::colormaps::ViridisRGB;
    use rerun::{
        Arrows2D, Color, LineStrips2D, Points2D, RecordingStream, Scalars, SeriesLines, TextDocument,
    };
    use std::time::Duration;

    /// Range of kappa R (R the scene's radius) that the surface colours span; a circle is 1.
    const KAPPA_R_SCALE: (f64, f64) = (0.5, 1.5);

    /// Largest |rho/rho0 - 1| the interior colours tell apart (1%, beyond the paper's worst
    /// 0.6%).
    const DENSITY_DEVIATION_SCALE: f64 = 0.01;

    const PARTICLES: &str = "droplet/particles";
    const NORMALS: &str = "droplet/normals";
    const OUTLINE: &str = "droplet/outline";
    const SCENE: &str = "scene";
    const SUMMARY: &str = "summary";
    /// The scalar series, each under `series/`, with its unit for the plot legend.
    const SERIES: [(&str, &str); 6] = [
        ("r_x", "m"),
        ("r_y", "m"),
        ("kinetic_energy", "J/m"),
        ("max_density_deviation", "1"),
        ("dt", "s"),
        ("surface_count", "particles"),
    ];

    /// Bounds the wait for the last data at the end of a run, so that a viewer that stopped
    /// reading fails the run's end instead of hanging it.
    const FLUSH_TIMEOUT: Duration = Duration::from_secs(60);

    /// The recording stream and the scales its frames use: a resource once attached.
    #[derive(Resource)]
    pub struct Logger {
        rec: RecordingStream,
        /// Where the data goes, for error messages.
        target: String,
        /// R (m), for kappa R.
        radius: f64,
        /// Δs (m): particle diameter and normal length.
        spacing: f64,
        /// rho0 (kg/m^3).
        rest_density: f64,
    }

    /// The first error a frame met, for the run loop to report.
    #[derive(Resource, Default)]
    struct FrameError(Option<anyhow::Error>);

    impl Logger {
        /// Opens the sink (creating the file's directory) and logs the scene.
        pub fn open(sink: &RerunSink, scene: &Scene) -> Result<Self> {
            let builder = rerun::RecordingStreamBuilder::new("droplet");
            let (rec, target) = match sink {
                RerunSink::Save { path } => {
                    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
                        std::fs::create_dir_all(dir)
                            .with_context(|| format!("cannot create directory {}", dir.display()))?;
                    }
                    let rec = builder
                        .save(path)
                        .with_context(|| format!("cannot create Rerun recording {}", path.display()))?;
                    (rec, path.display().to_string())
                }
                RerunSink::Connect { url } => {
                    let rec = match url {
                        Some(url) => builder.connect_grpc_opts(url.clone()),
                        None => builder.connect_grpc(),
                    };
                    let target = url.clone().unwrap_or_else(|| "the default Rerun viewer".into());
                    (rec.with_context(|| format!("cannot stream to {target}"))?, target)
                }
            };
            let text = serde_yaml::to_string(scene).context("cannot write the scene as YAML")?;
            rec.log_static(SCENE, &TextDocument::new(text))?;
            for (name, unit) in SERIES {
                rec.log_static(
                    format!("series/{name}"),
                    &SeriesLines::new().with_names([format!("{name} ({unit})")]),
                )?;
            }
            let g = &scene.geometry;
            Ok(Self {
                rec,
                target,
                radius: g.length_scale(),
                spacing: g.spacing(),
                rest_density: scene.fluid.density,
            })
        }

        /// Makes the logger a sample system of `sim`: every [`Simulation::sample`] logs a frame.
        pub fn attach(self, sim: &mut Simulation) {
            sim.world.insert_resource(self);
            sim.world.insert_resource(FrameError::default());
            sim.add_sample_systems(log_frame);
        }

        /// Logs the state of the first `liquid` particles (the walls after them) at the current
        /// sample (after the free surface was probed).
        fn frame(
            &self,
            clock: SimClock,
            d: &Diagnostics,
            neighbours: &Neighbours,
            particles: &Query<(&Position, &Density, &SurfaceFlag, &Normal, &Curvature)>,
            liquid: usize,
        ) -> Result<()> {
            let mut points = Vec::new();
            let mut colours = Vec::new();
            let (mut origins, mut normals) = (Vec::new(), Vec::new());
            let (mut x, mut surface) = (Vec::new(), Vec::new());
            for (p, rho, s, n, kappa) in particles.iter().take(liquid) {
                points.push(f32x2(p.0));
                x.push(p.0);
                surface.push(s.0);
                if s.0 {
                    colours.push(kappa_colour(kappa.0 * self.radius));
                    origins.push(f32x2(p.0));
                    normals.push(f32x2(n.0 * self.spacing));
                } else {
                    colours.push(density_colour(rho.0 / self.rest_density - 1.0));
                }
            }
            let strips = outlines(&x, &surface, neighbours, self.spacing);
            let surface_count = normals.len();

            let rec = &self.rec;
            rec.set_duration_secs("sim_time", clock.time);
            rec.set_time_sequence("step", i64::try_from(clock.step).context("step count beyond i64")?);
            rec.log(
                PARTICLES,
                &Points2D::new(points).with_radii([(0.5 * self.spacing) as f32]).with_colors(colours),
            )?;
            rec.log(
                NORMALS,
                &Arrows2D::from_vectors(normals)
                    .with_origins(origins)
                    .with_colors([Color::from_rgb(230, 230, 230)]),
            )?;
            rec.log(OUTLINE, &LineStrips2D::new(strips).with_colors([Color::from_rgb(255, 140, 0)]))?;
            // The engine's max_density_error is the application's max_density_deviation.
            let values =
                [d.r_x, d.r_y, d.kinetic_energy, d.max_density_error, clock.dt, surface_count as f64];
            for ((name, _), value) in SERIES.iter().zip(values) {
                rec.log(format!("series/{name}"), &Scalars::single(value))?;
            }
            Ok(())
        }
    }

    /// A closed line per drop of the particles at `x` (the engine's drops, linked below
    /// [`LINK_SPACINGS`] Δs, from the probe's neighbour lists): its surface particles ordered by
    /// angle about the centroid of all its particles, the last segment back to the first.
    fn outlines(x: &[DVec2], surface: &[bool], neighbours: &Neighbours, spacing: f64) -> Vec<Vec<[f32; 2]>> {
        let mut drops = Drops::default();
        drops.find(x.len(), |i| x[i], |i| neighbours.of(i), LINK_SPACINGS * spacing);
        let mut centroid = vec![DVec2::ZERO; drops.particles.len()];
        for (p, &label) in x.iter().zip(&drops.label) {
            centroid[label as usize] += *p / f64::from(drops.particles[label as usize]);
        }
        let mut rings: Vec<Vec<(f64, [f32; 2])>> = vec![Vec::new(); centroid.len()];
        for ((p, &label), _) in x.iter().zip(&drops.label).zip(surface).filter(|(_, s)| **s) {
            let r = *p - centroid[label as usize];
            rings[label as usize].push((r.y.atan2(r.x), f32x2(*p)));
        }
        rings
            .into_iter()
            .filter(|ring| !ring.is_empty())
            .map(|mut ring| {
                ring.sort_by(|a, b| a.0.total_cmp(&b.0));
                let mut strip: Vec<[f32; 2]> = ring.into_iter().map(|(_, p)| p).collect();
                strip.push(strip[0]);
                strip
            })
            .collect()
    }

    /// The sample system: one frame of the probed state; its error is kept for the run loop.
    fn log_frame(
        logger: Res<Logger>,
        clock: Res<SimClock>,
        diagnostics: Res<Diagnostics>,
        neighbours: Res<Neighbours>,
        particles: Query<(&Position, &Density, &SurfaceFlag, &Normal, &Curvature)>,
        walls: Res<Walls>,
        mut error: ResMut<FrameError>,
    ) {
        if error.0.is_none() {
            error.0 = logger.frame(*clock, &diagnostics, &neighbours, &particles, walls.fluid).err();
        }
    }

    /// The error of the last frames, if one failed.
    pub fn take_error(sim: &mut Simulation) -> Result<()> {
        match sim.world.get_resource_mut::<FrameError>().and_then(|mut e| e.0.take()) {
            Some(e) => Err(e.context("cannot log a frame to Rerun")),
            None => Ok(()),
        }
    }

    /// Logs the summary and waits until everything has reached the file or the viewer;
    /// nothing when no logger is attached.
    pub fn finish(sim: &mut Simulation, summary: &impl serde::Serialize) -> Result<()> {
        let Some(logger) = sim.world.remove_resource::<Logger>() else { return Ok(()) };
        let json = serde_json::to_string_pretty(summary)?;
        logger.rec.log_static(SUMMARY, &TextDocument::new(json))?;
        logger
            .rec
            .flush_with_timeout(FLUSH_TIMEOUT)
            .with_context(|| format!("the Rerun recording did not reach {}", logger.target))
    }

    fn f32x2(v: DVec2) -> [f32; 2] {
        [v.x as f32, v.y as f32]
    }

    /// Viridis over [`KAPPA_R_SCALE`], clamped.
    fn kappa_colour(kappa_r: f64) -> Color {
        let (lo, hi) = KAPPA_R_SCALE;
        let c = ViridisRGB::get_color_normalized(kappa_r.clamp(lo, hi), lo, hi);
        Color::from_rgb(c.0, c.1, c.2)
    }

    /// Blue (rho below rho0) through white to red (above), saturating at
    /// ±[`DENSITY_DEVIATION_SCALE`].
    fn density_colour(deviation: f64) -> Color {
        let s = (deviation / DENSITY_DEVIATION_SCALE).clamp(-1.0, 1.0);
        let fade = |c: u8| (255.0 - s.abs() * (255.0 - f64::from(c))).round() as u8;
        let (r, g, b) = if s < 0.0 { (40, 90, 230) } else { (220, 40, 40) };
        Color::from_rgb(fade(r), fade(g), fade(b))
    }
}

/// Without the SDK: the logger cannot be made, and asking for one says how to get it.
#[cfg(not(feature = "rerun"))]
mod without_sdk {
    use crate::scene::{RerunSink, Scene};
    use anyhow::Result;
    use droplet_systems::Simulation;

    /// Uninhabited: [`Logger::open`] always fails.
    pub struct Logger(std::convert::Infallible);

    impl Logger {
        pub fn open(_: &RerunSink, _: &Scene) -> Result<Self> {
            anyhow::bail!("built without the `rerun` feature; rebuild with `--features rerun`")
        }

        pub fn attach(self, _: &mut Simulation) {
            match self.0 {}
        }
    }

    /// No logger, no frame errors.
    pub fn take_error(_: &mut Simulation) -> Result<()> {
        Ok(())
    }

    /// No logger, nothing to finish.
    pub fn finish(_: &mut Simulation, _: &impl serde::Serialize) -> Result<()> {
        Ok(())
    }
}
