#![no_main]
//! The scene loader (TOML parsing, `[scenario]` expansion, validation) on arbitrary text: a scene or an error.

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = granular::config::Scene::parse(text, "fuzz", &[]);
    }
});
