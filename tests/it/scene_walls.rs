//! Walls in scenes: a tank's walls are the lattice points of their shapes within the kernel's
//! support of the boundary, none shared with the liquid that fills the tank, a point of two
//! walls once; and each bad wall is rejected naming its field and line. No physics runs.

use crate::scene_checks::{check_message, check_value, edit, rejection};
use droplet::scene::bodies::{PITCH, lattice_point};
use droplet::scene::{PAPER_SCENE, Scene};
use droplet_systems::walls::Slip;
use glam::DVec2;
use std::collections::HashSet;

/// A 3 mm x 1 mm pool of water filling a tank: a floor and two side walls, 0.5 mm thick,
/// overlapping at the floor's corners. Δs = 50 µm, h = Δs: the support 3h is 150 µm.
const TANK: &str = "\
geometry:
  spacing: 5.0e-5
  bodies:
    - rectangle: {center: [0.0, 5.0e-4], size: [3.0e-3, 1.0e-3]}
walls:
  - rectangle: {center: [0.0, -2.5e-4], size: [4.0e-3, 5.0e-4]}
    contact_angle: 90
  - rectangle: {center: [-1.75e-3, 1.0e-3], size: [5.0e-4, 2.5e-3]}
    contact_angle: 60
    slip: free_slip
  - rectangle: {center: [1.75e-3, 1.0e-3], size: [5.0e-4, 2.5e-3]}
    contact_angle: 120
    slip: free_slip
body_force: [0.0, -9.81]
fluid:
  density: 1000.0
  viscosity: 1.0e-3
  surface_tension: 0.0728
surface_tension:
  model: none
run:
  end_time: 0.01
";

/// The tank's walls as (center, half size, slip), in the scene's order.
const WALLS: [([f64; 2], [f64; 2], Slip); 3] = [
    ([0.0, -2.5e-4], [2.0e-3, 2.5e-4], Slip::NoSlip),
    ([-1.75e-3, 1.0e-3], [2.5e-4, 1.25e-3], Slip::FreeSlip),
    ([1.75e-3, 1.0e-3], [2.5e-4, 1.25e-3], Slip::FreeSlip),
];

#[test]
fn a_tank_of_walls_is_the_lattice_within_the_support_of_its_boundaries() {
    let scene = Scene::parse(TANK, &[]).unwrap();
    let (dx, support) = (5.0e-5, scene.kernel_support());
    assert!((support - 1.5e-4).abs() < 1e-18, "{support}");
    // Each wall's lattice points less deep than the support (an axis-aligned rectangle's
    // depth is its nearer side's distance), a point of two walls once, with the first's slip.
    let (mut expected, mut seen, mut deep, mut shared) = (Vec::new(), HashSet::new(), 0, Vec::new());
    for (wall, (center, half, slip)) in scene.walls.iter().zip(WALLS) {
        assert_eq!(wall.slip, slip);
        for ij in wall.shape().unwrap().lattice(dx) {
            let x = lattice_point(ij, dx);
            if (DVec2::from(half) - (x - DVec2::from(center)).abs()).min_element() >= support {
                deep += 1;
            } else if seen.insert(ij) {
                expected.push((x, slip));
            } else {
                shared.push(x);
            }
        }
    }
    let walls = scene.wall_particles();
    // Each particle carries its wall's angle in radians: the floor's between the side walls.
    let angles = [60.0, 90.0, 120.0].map(f64::to_radians);
    assert!(walls.iter().all(|w| angles.contains(&w.contact_angle)));
    assert!(walls.iter().filter(|w| w.position.x.abs() < 1.5e-3).all(|w| w.contact_angle == angles[1]));
    let particles: Vec<(DVec2, Slip)> = walls.iter().map(|w| (w.position, w.slip)).collect();
    assert_eq!(particles, expected);
    // The walls' middles lie deeper than the support; the points of the floor's corners
    // that it keeps are in the side walls too, and keep the floor's slip.
    assert!(deep > 250 && !shared.is_empty(), "{deep} deep, {} shared", shared.len());
    assert!(shared.iter().all(|x| particles.contains(&(*x, Slip::NoSlip))));
    let key = |x: DVec2| (x.x.to_bits(), x.y.to_bits());
    assert_eq!(particles.iter().map(|&(x, _)| key(x)).collect::<HashSet<_>>().len(), particles.len());
    assert!(particles.iter().any(|(x, slip)| *slip == Slip::FreeSlip && x.y > 0.0));
    // The liquid fills the tank to its walls, its nearest particle a lattice pitch from them,
    // but holds none of their points.
    let (liquid, _) = scene.geometry.particles_start();
    let pool = |x: DVec2| x.x.abs() < 1.5e-3 && x.y > 0.0 && x.y < 1.0e-3;
    assert!(liquid.iter().all(|&x| pool(x)));
    let liquid_points: HashSet<_> = liquid.iter().map(|&x| key(x)).collect();
    assert!(particles.iter().all(|&(x, _)| !pool(x) && !liquid_points.contains(&key(x))));
    let gap = |x: DVec2| particles.iter().map(|(w, _)| (*w - x).length()).fold(f64::INFINITY, f64::min);
    let nearest = liquid.iter().map(|&x| gap(x)).fold(f64::INFINITY, f64::min);
    assert!((nearest - PITCH * dx).abs() < 1e-15, "{nearest}");
    // The walls are written back with the scene.
    let written = serde_yaml::to_string(&scene).unwrap();
    assert_eq!(Scene::parse(&written, &[]).unwrap(), scene, "{written}");
}

/// `PAPER_SCENE`'s ring drop with no surface force and the walls `walls` (YAML list items).
fn ring_with(walls: &str) -> String {
    let none = edit(PAPER_SCENE, "model: csf\n  delta: surface_spacing", "model: none");
    edit(&none, "\nfluid:", &format!("\nwalls:\n{walls}fluid:"))
}

#[test]
fn walls_are_a_section_of_any_scene_and_absent_are_none() {
    assert!(Scene::parse(PAPER_SCENE, &[]).unwrap().walls.is_empty());
    assert!(Scene::parse(PAPER_SCENE, &[]).unwrap().wall_particles().is_empty());
    // Below the paper's drop (semi-axes 1.082 R and 0.924 R), on the lattice of its spacing.
    let floor = "  - rectangle: {center: [0.0, -2.5e-3], size: [1.0e-2, 8.0e-4]}\n    contact_angle: 90\n";
    let scene = Scene::parse(&ring_with(floor), &[]).unwrap();
    let (dx, support) = (1.0e-4, scene.kernel_support());
    assert!((support - 3.0e-4).abs() < 1e-18, "{support}");
    let shape = scene.walls[0].shape().unwrap();
    let on_lattice: Vec<DVec2> = shape.lattice(dx).into_iter().map(|ij| lattice_point(ij, dx)).collect();
    let particles: Vec<(DVec2, Slip)> = scene.wall_particles().iter().map(|w| (w.position, w.slip)).collect();
    assert!(!particles.is_empty() && particles.len() < on_lattice.len());
    for &(x, slip) in &particles {
        assert!(on_lattice.contains(&x) && shape.depth(x) < support && slip == Slip::NoSlip, "{x}");
    }
    let under = "  - rectangle: {center: [0.0, -2.0e-3], size: [1.0e-2, 8.0e-4]}\n    contact_angle: 90\n";
    check_message(
        &ring_with(under),
        "walls[0]",
        "- rectangle: {center: [0.0, -2.0e-3]",
        "overlaps the liquid",
    );
}

#[test]
fn bad_walls_are_rejected_with_their_field_and_line() {
    for (new, shown) in [("0", "0"), ("180", "180"), ("-30", "-30"), (".nan", "NaN"), (".inf", "inf")] {
        check_value(TANK, "contact_angle: 60", new, "walls[1].contact_angle", shown, "(0, 180) degrees");
    }
    let sticky = edit(TANK, "slip: free_slip", "slip: sticky");
    check_message(&sticky, "walls[1].slip", "slip: sticky", "unknown variant `sticky`");
    let moving = edit(TANK, "contact_angle: 90", "contact_angle: 90\n    velocity: [0.1, 0.0]");
    let e = rejection(&moving, &[]);
    assert!(e.field.starts_with("walls[0]") && e.to_string().contains("unknown field `velocity`"), "{e}");
    let floor = "- rectangle: {center: [0.0, -2.5e-4]";
    let two = edit(
        TANK,
        "contact_angle: 90",
        "contact_angle: 90\n    circle: {center: [0.0, -2.5e-4], radius: 1.0e-4}",
    );
    check_message(&two, "walls[0]", floor, "exactly one shape");
    let none = edit(TANK, "- rectangle: {center: [0.0, -2.5e-4], size: [4.0e-3, 5.0e-4]}\n    ", "- ");
    check_message(&none, "walls[0]", "- contact_angle: 90", "exactly one shape");
    let negative = edit(TANK, "size: [4.0e-3, 5.0e-4]", "size: [4.0e-3, -5.0e-4]");
    check_message(&negative, "walls[0].rectangle.size[1]", "size: [4.0e-3, -5.0e-4]", "(0, inf) m");
    let nan = edit(TANK, "center: [0.0, -2.5e-4]", "center: [.nan, -2.5e-4]");
    check_message(&nan, "walls[0].rectangle.center[0]", "center: [.nan", "finite number");
    let bow_tie = edit(
        TANK,
        "rectangle: {center: [1.75e-3, 1.0e-3], size: [5.0e-4, 2.5e-3]}",
        "polygon: {vertices: [[2.0e-3, 0.0], [3.0e-3, 0.0], [2.0e-3, 1.0e-3], [3.0e-3, 1.0e-3]]}",
    );
    check_message(
        &bow_tie,
        "walls[2].polygon.vertices",
        "polygon:",
        "edges from vertex 1 and from vertex 3 cross",
    );
    let huge = edit(TANK, "size: [4.0e-3, 5.0e-4]", "size: [1.0e+2, 1.0]");
    check_message(&huge, "geometry.spacing", "spacing: 5.0e-5", "walls' bounding boxes");
}

/// A floor 100 µm thick (2 A / P = 98 µm) is thinner than the support 3h = 150 µm; one of
/// 160 µm (2 A / P = 154 µm) holds.
#[test]
fn a_wall_thinner_than_the_support_is_rejected() {
    let floor = "{center: [0.0, -2.5e-4], size: [4.0e-3, 5.0e-4]}";
    let thin = edit(TANK, floor, "{center: [0.0, -5.0e-5], size: [4.0e-3, 1.0e-4]}");
    check_message(&thin, "walls[0]", "size: [4.0e-3, 1.0e-4]", "thinner than the kernel's support");
    check_message(&thin, "walls[0]", "size: [4.0e-3, 1.0e-4]", "at least the support 3h = 1.500e-4 m");
    assert!(
        Scene::parse(&edit(TANK, floor, "{center: [0.0, -8.0e-5], size: [4.0e-3, 1.6e-4]}"), &[]).is_ok()
    );
}

#[test]
fn a_wall_may_touch_the_liquid_but_not_overlap_it() {
    let inside = edit(TANK, "center: [1.75e-3, 1.0e-3]", "center: [1.7e-3, 1.0e-3]");
    check_message(&inside, "walls[2]", "center: [1.7e-3", "overlaps the liquid: the liquid's particle at");
    let sunk = edit(TANK, "center: [0.0, 5.0e-4]", "center: [0.0, 4.0e-4]");
    check_message(&sunk, "walls[0]", "- rectangle: {center: [0.0, -2.5e-4]", "overlaps the liquid");
}

#[test]
fn walls_take_csf_with_its_polygon_and_refuse_iif_until_it_is_calibrated() {
    assert!(Scene::parse(&edit(TANK, "model: none", "model: csf"), &[]).is_ok());
    let literal = edit(TANK, "model: none", "model: csf\n  delta: literal");
    check_message(&literal, "surface_tension.delta", "delta: literal", "walls need the CSF delta `tangents`");
    let iif = edit(TANK, "model: none", "model: iif\n  strength: 0.01");
    check_message(
        &iif,
        "surface_tension.model",
        "model: iif",
        "IIF's fluid-solid pair forces are not calibrated",
    );
}
