//! The scene parser never panics: random bytes, mutated shipped scenes and random `--set`
//! overrides are accepted or rejected with a message. The same property as the cargo-fuzz
//! target in fuzz/, checked here on stable in every test run. And scenes the parser accepts,
//! with values drawn across (and just beyond) their allowed ranges, run without a panic.

use droplet::scene::{Scene, SceneError};
use proptest::prelude::*;

const SCENES: [&str; 4] = [
    include_str!("../../scenarios/paper/oscillating_csf_1261.yaml"),
    include_str!("../../scenarios/paper/static_csf_331.yaml"),
    include_str!("../../scenarios/paper/static_iif_331.yaml"),
    include_str!("../../scenarios/paper/oscillating_csf_literal_1261.yaml"),
];

/// Pieces of YAML that parsers trip on.
const TOKENS: [&str; 32] = [
    ":", "-", "- ", "[", "]", "{", "}", ",", "&a ", "*a", "<<: *a", "!!float ", "!!str ", ".nan", ".inf",
    "-.inf", "1e999", "-0", "0x10", "\n  ", "\n", "\t", "'", "\"", "#", "---\n", "? ", "|\n", ">\n", "~",
    "null", "\u{feff}",
];

/// Every field of the schema, and some that are not.
const FIELDS: [&str; 31] = [
    "geometry",
    "geometry.radius",
    "geometry.spacing",
    "geometry.stretch_theta",
    "geometry.laplace_start",
    "fluid",
    "fluid.density",
    "fluid.viscosity",
    "fluid.surface_tension",
    "fluid.sound_speed",
    "numerics",
    "numerics.h_over_dx",
    "numerics.surface_threshold",
    "numerics.dt_safety",
    "numerics.fixed_dt",
    "numerics.allow_unstable_dt",
    "numerics.euler_interval",
    "numerics.density_limit",
    "numerics.clump_fraction",
    "numerics.escape_radii",
    "surface_tension",
    "surface_tension.model",
    "surface_tension.strength",
    "run",
    "run.end_time",
    "run.steps",
    "output.sample_interval",
    "output.snapshot_times",
    "output.directory",
    "output.vtk",
    "nonsense.key",
];

const VALUES: [&str; 20] = [
    "0",
    "-1",
    "1e-300",
    "1e300",
    ".nan",
    "-.inf",
    "true",
    "abc",
    "",
    "[]",
    "[1, 2]",
    "{}",
    "{model: iif}",
    "{model: iif, strength: 0.01}",
    "{model: csf, delta: literal}",
    "{model: none}",
    "{steps: 3}",
    "{end_time: 1, steps: 2}",
    "18446744073709551616",
    "[0, -1, .nan]",
];

/// Parses, and on rejection checks that the error is a message, not a panic.
fn parse(text: &str, overrides: &[String]) {
    if let Err(e) = Scene::parse(text, overrides) {
        assert!(e.downcast_ref::<SceneError>().is_some(), "not a scene error: {e:#}");
        assert!(!e.to_string().is_empty());
    }
}

#[derive(Debug, Clone)]
enum Mutation {
    Delete { at: usize, len: usize },
    Insert { at: usize, token: usize },
    Number { at: usize, value: f64 },
    DuplicateLine { line: usize },
    SwapLines { a: usize, b: usize },
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (any::<usize>(), 1usize..40).prop_map(|(at, len)| Mutation::Delete { at, len }),
        (any::<usize>(), 0..TOKENS.len()).prop_map(|(at, token)| Mutation::Insert { at, token }),
        (any::<usize>(), any::<f64>()).prop_map(|(at, value)| Mutation::Number { at, value }),
        any::<usize>().prop_map(|line| Mutation::DuplicateLine { line }),
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Mutation::SwapLines { a, b }),
    ]
}

/// Applies `m` at byte positions rounded down to a character boundary.
fn mutate(text: &str, m: &Mutation) -> String {
    let boundary = |at: usize| {
        let mut at = at % (text.len() + 1);
        while !text.is_char_boundary(at) {
            at -= 1;
        }
        at
    };
    let lines: Vec<&str> = text.lines().collect();
    match *m {
        Mutation::Delete { at, len } => {
            let (a, b) = (boundary(at), boundary(at.saturating_add(len)));
            let (a, b) = (a.min(b), a.max(b));
            format!("{}{}", &text[..a], &text[b..])
        }
        Mutation::Insert { at, token } => {
            let a = boundary(at);
            format!("{}{}{}", &text[..a], TOKENS[token], &text[a..])
        }
        Mutation::Number { at, value } => {
            // Replaces the number (or word) that starts after the next ": ".
            let a = boundary(at);
            match text[a..].find(": ") {
                Some(k) => {
                    let start = a + k + 2;
                    let end = text[start..].find([' ', '\n']).map_or(text.len(), |e| start + e);
                    format!("{}{value:e}{}", &text[..start], &text[end..])
                }
                None => text.to_owned(),
            }
        }
        Mutation::DuplicateLine { line } => {
            let mut l = lines.clone();
            let k = line % l.len();
            l.insert(k, lines[k]);
            l.join("\n")
        }
        Mutation::SwapLines { a, b } => {
            let mut l = lines;
            let n = l.len();
            l.swap(a % n, b % n);
            l.join("\n")
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn random_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..400)) {
        parse(&String::from_utf8_lossy(&bytes), &[]);
    }

    #[test]
    fn mutated_scenes_never_panic(scene in 0..SCENES.len(), mutations in prop::collection::vec(mutation(), 1..6)) {
        let text = mutations.iter().fold(SCENES[scene].to_owned(), |t, m| mutate(&t, m));
        parse(&text, &[]);
    }

    #[test]
    fn random_overrides_never_panic(
        scene in 0..SCENES.len(),
        sets in prop::collection::vec((0..FIELDS.len(), 0..VALUES.len(), any::<f64>(), any::<bool>()), 1..4),
        raw in "[a-z._=\\[\\]{}: 0-9-]{0,20}",
    ) {
        let mut overrides: Vec<String> = sets
            .iter()
            .map(|&(f, v, x, number)| {
                if number { format!("{}={x:e}", FIELDS[f]) } else { format!("{}={}", FIELDS[f], VALUES[v]) }
            })
            .collect();
        overrides.push(raw);
        parse(SCENES[scene], &overrides);
    }
}

/// A value near the allowed range of a field: inside, at an end, or just beyond it.
fn around(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    prop_oneof![lo..hi, Just(lo), Just(hi), Just(lo - 1e-3 * (hi - lo)), Just(hi + 1e-3 * (hi - lo))]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn accepted_scenes_run_without_panic(
        rings in 2usize..8,
        theta in prop::option::of(around(0.3, 2.8)),
        h_over_dx in around(0.5, 3.0),
        threshold in around(0.0, 2.0),
        dt_safety in around(0.0, 1.0),
        escape in around(1.0, 10.0),
        viscosity in around(0.0, 0.1),
        sound_speed in around(0.0, 100.0),
        model in prop_oneof![
            Just("{model: none}".to_owned()),
            Just("{model: csf, delta: literal}".to_owned()),
            Just("{model: csf, delta: surface_spacing}".to_owned()),
            (0.0f64..0.1).prop_map(|s| format!("{{model: iif, strength: {s:e}}}")),
        ],
        steps in 1u64..4,
    ) {
        let mut overrides = vec![
            format!("geometry.spacing={:e}", 1.0e-3 / rings as f64),
            format!("numerics.h_over_dx={h_over_dx:e}"),
            format!("numerics.surface_threshold={threshold:e}"),
            format!("numerics.dt_safety={dt_safety:e}"),
            format!("numerics.escape_radii={escape:e}"),
            format!("fluid.viscosity={viscosity:e}"),
            format!("fluid.sound_speed={sound_speed:e}"),
            format!("surface_tension={model}"),
            format!("run={{steps: {steps}}}"),
        ];
        if let Some(theta) = theta {
            overrides.push(format!("geometry.stretch_theta={theta:e}"));
        }
        if let Ok(scene) = Scene::parse(SCENES[1], &overrides) {
            let out = tempfile::tempdir().unwrap();
            let summary = droplet::run::run(&scene, out.path()).unwrap().summary;
            prop_assert!(summary.steps <= steps);
        }
    }
}
