//! Any `--set` overrides (one per line) on the default scene are accepted or rejected with a
//! message: `Scene::parse` never panics.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let overrides: Vec<String> = text.lines().map(str::to_owned).collect();
        let _ = droplet::scene::Scene::parse(droplet::scene::DEFAULT_SCENE, &overrides);
    }
});
