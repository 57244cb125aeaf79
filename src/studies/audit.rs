//! `granular audit FILE.xyz [--scene SCENE.toml]`: overlaps and discs outside walls in a snapshot.

use super::Print;
use granular::config::Scene;
use granular::driver::RunError;
use granular::output::xyz;
use granular::types::ConfigError;
use granular::types::OVERLAP_TOLERANCE;
use std::collections::HashMap;
use std::path::Path;

/// Audit a snapshot; with a scene, pairs use its periodic images and discs are checked against its boundaries at
/// the snapshot's `Time=`. Prints a report; an error if anything is beyond [`OVERLAP_TOLERANCE`] or not finite.
pub fn audit(file: &Path, scene_path: Option<&Path>, print: Print) -> Result<(), RunError> {
    let frame = xyz::read(file).map_err(|e| ConfigError::invalid("FILE", file.display(), e.to_string()))?;
    let time = frame.time.unwrap_or(0.0);
    let n = frame.pos.len();
    let radius = |i: usize| frame.radius.as_ref().map_or(0.5, |r| r[i]);
    let scene = scene_path.map(|p| Scene::load(p, &[])).transpose()?;
    let (length, periodic) =
        scene.as_ref().map_or(([0.0; 2], [false; 2]), |s| (s.domain.size, s.domain.periodic_axes()));
    let image = |a: usize, d: f64| granular::types::minimum_image(d, length[a], periodic[a]);
    let finite = frame.pos.iter().flatten().chain(frame.vel.iter().flatten().flatten()).all(|x| x.is_finite());
    // Pairs: a hash grid of cells one largest diameter wide (periodic images by the minimum-image rule).
    let cell = (0..n).map(radius).fold(0.0, f64::max) * 2.0;
    let key = |p: [f64; 2]| ((p[0] / cell).floor() as i64, (p[1] / cell).floor() as i64);
    let mut grid: HashMap<(i64, i64), Vec<usize>> = HashMap::new();
    if finite && cell > 0.0 {
        for (i, p) in frame.pos.iter().enumerate() {
            grid.entry(key(*p)).or_default().push(i);
        }
    }
    let wrap = |a: usize, k: i64| -> Vec<i64> {
        if periodic[a] {
            let m = (length[a] / cell).floor().max(1.0) as i64;
            vec![k.rem_euclid(m), (k + m).rem_euclid(m), (k - m).rem_euclid(m)]
        } else {
            vec![k]
        }
    };
    let mut overlaps: Vec<(f64, usize, usize)> = vec![];
    for (i, p) in frame.pos.iter().enumerate() {
        if !finite || cell <= 0.0 {
            break;
        }
        let (cx, cy) = key(*p);
        let mut seen = std::collections::HashSet::new();
        for dx in -1..=1 {
            for dy in -1..=1 {
                for kx in wrap(0, cx + dx) {
                    for ky in wrap(1, cy + dy) {
                        for &j in grid.get(&(kx, ky)).map_or(&[][..], |v| v.as_slice()) {
                            if j <= i || !seen.insert(j) {
                                continue;
                            }
                            let d = [image(0, p[0] - frame.pos[j][0]), image(1, p[1] - frame.pos[j][1])];
                            let depth = radius(i) + radius(j) - d[0].hypot(d[1]);
                            if depth > OVERLAP_TOLERANCE {
                                overlaps.push((depth, i, j));
                            }
                        }
                    }
                }
            }
        }
    }
    overlaps.sort_by(|a, b| b.0.total_cmp(&a.0));
    let mut outside: Vec<(f64, usize, String)> = vec![];
    if let Some(scene) = &scene {
        let (_, mut boundaries) = granular::scene::plugins(scene);
        let info = scene.domain_info();
        for b in &mut boundaries {
            b.prepare(&info);
        }
        for (i, p) in frame.pos.iter().enumerate() {
            for b in &boundaries {
                let c = b.clearance(*p, radius(i), time);
                if c < -OVERLAP_TOLERANCE {
                    outside.push((-c, i, b.label()));
                }
            }
        }
        outside.sort_by(|a, b| b.0.total_cmp(&a.0));
    }
    print(&format!("{}: {n} discs at t = {time}", file.display()));
    print(&format!("  non-finite values: {}", if finite { "none" } else { "YES" }));
    print(&format!("  overlapping pairs beyond {OVERLAP_TOLERANCE:e} σ: {}", overlaps.len()));
    for (d, i, j) in overlaps.iter().take(5) {
        print(&format!("    discs {i} and {j} overlap by {d:.3e} σ"));
    }
    match &scene {
        Some(_) => {
            print(&format!("  discs outside a wall beyond {OVERLAP_TOLERANCE:e} σ: {}", outside.len()));
            for (d, i, b) in outside.iter().take(5) {
                print(&format!("    disc {i} is {d:.3e} σ beyond {b}"));
            }
        }
        None => print("  walls: not checked (give --scene SCENE.toml)"),
    }
    if !finite || !overlaps.is_empty() || !outside.is_empty() {
        return Err(RunError::CheckFailed(format!(
            "audit of {} failed: {} overlap(s), {} disc(s) outside walls{}",
            file.display(),
            overlaps.len(),
            outside.len(),
            if finite { "" } else { ", non-finite values" }
        )));
    }
    Ok(())
}
