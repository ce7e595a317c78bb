//! Any text given as a scene is accepted or rejected with a message: `Scene::parse` never panics.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = droplet::scene::Scene::parse(text, &[]);
    }
});
