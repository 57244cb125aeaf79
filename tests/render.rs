//! `granular render` and `granular phase-diagram` from the command line: every example scene's snapshot drawn with
//! every disc, to scale; PNG and PDF pictures and the movies (GIF, animated PNG), each decoded by a real decoder (the
//! `png` and `gif` crates'; each PDF checked for one page and an embedded font here, and rasterised by poppler's
//! pdftoppm in CI: tests/python/check_pictures.py); bad input refused with exit code 2 and the key named; the quick
//! phase diagram's files, and its PNG and PDF maps with `--format png,pdf`.

use std::path::{Path, PathBuf};
use std::process::Command;

fn granular(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_granular")).args(args).output().unwrap()
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("granular-render-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn root(rel: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(rel).display().to_string()
}

/// `granular ARGS`, which must succeed.
fn ok(args: &[&str]) -> std::process::Output {
    let o = granular(args);
    assert!(o.status.success(), "{args:?}: {}", String::from_utf8_lossy(&o.stderr));
    o
}

/// `granular run SCENE --out OUT` for `time` with a snapshot every `every` and no observers.
fn run(scene: &str, out: &Path, time: &str, every: &str) {
    let (time, every) = (format!("run.time={time}"), format!("run.snapshot_every={every}"));
    let args = ["run", scene, "--out", out.to_str().unwrap(), "--set", &time, "--set", &every];
    ok(&[&args[..], &["--set", "run.equilibrate=0", "--set", "run.observables=[]"]].concat());
}

/// The number in `name="…"` of the first tag that has it.
fn attribute(svg: &str, name: &str) -> f64 {
    let key = format!("{name}=\"");
    let at = svg.find(&key).unwrap() + key.len();
    svg[at..].split('"').next().unwrap().parse().unwrap()
}

#[test]
fn every_example_scene_renders_every_disc_to_scale() {
    for scene in [
        "examples/cooling.toml",
        "examples/equilibrium.toml",
        "examples/hopper.toml",
        "examples/thermal_walls.toml",
        "examples/vibrated_bed.toml",
        "scenes/paper.toml",
    ] {
        // (examples/custom_plugin/scene.toml names a base registered by its own crate, not by this binary.)
        let out = scratch(&scene.replace('/', "_"));
        run(&root(scene), &out, "2", "1");
        let snapshot = out.join("snapshots").join("snap_000002.xyz");
        let text = std::fs::read_to_string(&snapshot).unwrap();
        let n: usize = text.lines().next().unwrap().trim().parse().unwrap();
        let image = out.join("bed.svg");
        let scene_path = root(scene);
        ok(&["render", snapshot.to_str().unwrap(), "--scene", &scene_path, "--out", image.to_str().unwrap()]);
        let svg = std::fs::read_to_string(&image).unwrap();
        assert_eq!(svg.matches("<circle").count(), n, "{scene}: every disc is drawn");
        let (w, h) = (attribute(&svg, "width"), attribute(&svg, "height"));
        assert!(w > 100.0 && h > 50.0 && w <= 1600.0 + 300.0, "{scene}: {w} × {h}");
        // To scale: every disc of these single-size scenes has the same drawn radius, and the boundaries are drawn.
        let radii: Vec<&str> =
            svg.match_indices(" r=\"").map(|(k, _)| svg[k + 4..].split('"').next().unwrap()).collect();
        assert!(radii.iter().all(|r| *r == radii[0]), "{scene}");
        let walled = !scene.contains("cooling") && !scene.contains("equilibrium");
        assert_eq!(svg.contains("<line x1"), walled, "{scene}: boundaries drawn where the scene has them");
        let _ = std::fs::remove_dir_all(&out);
    }
}

/// A decoded 8-bit RGBA PNG: width, height, pixels per metre, bytes.
#[cfg(feature = "pictures")]
fn decode(path: &Path) -> (usize, usize, u32, Vec<u8>) {
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path).unwrap()));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!((info.color_type, info.bit_depth), (png::ColorType::Rgba, png::BitDepth::Eight), "{path:?}");
    let dims = reader.info().pixel_dims.expect("the resolution is recorded");
    assert_eq!(dims.unit, png::Unit::Meter);
    buf.truncate(info.buffer_size());
    (info.width as usize, info.height as usize, dims.xppu, buf)
}

#[test]
#[cfg(feature = "pictures")]
fn a_snapshot_renders_as_png_at_its_resolution_and_as_a_one_page_pdf_with_its_font() {
    let out = scratch("render");
    let scene = root("scenes/paper.toml");
    run(&scene, &out, "2", "2");
    let snap = out.join("snapshots").join("snap_000001.xyz");
    let draw = |file: &str, extra: &[&str]| {
        let target = out.join(file);
        let mut args =
            vec!["render", snap.to_str().unwrap(), "--scene", &scene, "--out", target.to_str().unwrap(), "--window"];
        args.extend(["0,100", "--top", "25"]);
        args.extend(extra);
        ok(&args);
        target
    };
    let svg = std::fs::read_to_string(draw("bed.svg", &[])).unwrap();
    let (sw, sh) = (attribute(&svg, "width"), attribute(&svg, "height"));
    // 192 dpi: two pixels per SVG unit, and 192 / 0.0254 = 7559 pixels per metre recorded.
    let (w, h, ppm, rgba) = decode(&draw("bed.png", &["--dpi", "192"]));
    assert_eq!((w, h), ((2.0 * sw).round() as usize, (2.0 * sh).round() as usize));
    assert_eq!(ppm, 7559);
    let px = |x: usize, y: usize| &rgba[4 * (y * w + x)..4 * (y * w + x) + 4];
    assert!(rgba.chunks(4).all(|p| p[3] == 255), "opaque");
    let coloured = (0..w * h).filter(|&k| px(k % w, k / w)[..3] != [255, 255, 255]).count();
    assert!(coloured > w * h / 50, "not blank: {coloured} of {} pixels coloured", w * h);
    // The colour bar right of the drawn area: yellow at its top, dark blue at its bottom.
    let bar = (w * 3 / 4..w).find(|&x| {
        let column: Vec<&[u8]> = (0..h).map(|y| px(x, y)).filter(|p| p[..3] != [255, 255, 255]).collect();
        let n = column.len();
        n > h / 2 && column[3][0] > 200 && column[3][2] < 80 && column[n - 4][0] < 100 && column[n - 4][2] > 60
    });
    assert!(bar.is_some(), "a colour bar");
    // The caption: dark glyphs (the embedded font's, whatever fonts the machine has) above the drawn area.
    let frame = svg.lines().find(|l| l.contains("stroke=\"#bbb\"")).unwrap();
    let band = (2.0 * attribute(frame, "y")) as usize;
    let dark = (0..band).flat_map(|y| (0..w / 2).map(move |x| (x, y))).filter(|&(x, y)| px(x, y)[0] < 80).count();
    assert!(dark > 500, "caption: {dark} dark pixels above the drawn area");
    // --width sets the width in pixels, the height follows.
    let (w2, h2, _, _) = decode(&draw("narrow.png", &["--width", "600"]));
    assert_eq!((w2, h2), (600, (600.0 * sh / sw).round() as usize));
    // The PDF: one page the picture's size at 96 units to the inch (72 pt per inch), its font embedded.
    let pdf = std::fs::read(draw("bed.pdf", &[])).unwrap();
    let text = String::from_utf8_lossy(&pdf);
    assert!(pdf.starts_with(b"%PDF-") && text.trim_end().ends_with("%%EOF"));
    assert_eq!(text.matches("/Type /Page\n").count() + text.matches("/Type /Page/").count(), 1, "one page");
    assert!(text.contains("/FontFile2") && text.contains("DejaVuSans"), "the font is embedded");
    let media = format!("/MediaBox [0 0 {} {}]", 0.75 * sw, 0.75 * sh);
    assert!(text.contains(&media), "{media}");
    // A folder of snapshots to FILE.png: an animated PNG, full colour, one frame per snapshot (t = 0 and 2), looping
    // forever, each frame shown for 1/fps seconds.
    let movie = out.join("movie.png");
    ok(&[
        "render",
        out.join("snapshots").to_str().unwrap(),
        "--scene",
        &scene,
        "--out",
        movie.to_str().unwrap(),
        "--fps",
        "4",
    ]);
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(&movie).unwrap()));
    let mut reader = decoder.read_info().unwrap();
    let control = reader.info().animation_control.expect("an animated PNG");
    assert_eq!((control.num_frames, control.num_plays), (2, 0));
    let mut buf = vec![0; reader.output_buffer_size()];
    for k in 0..2 {
        reader.next_frame(&mut buf).unwrap();
        let fc = reader.info().frame_control.expect("a frame control chunk");
        assert_eq!(f64::from(fc.delay_num) / f64::from(fc.delay_den), 0.25, "frame {k}: 4 frames per second");
        assert!(buf.chunks(4).filter(|p| p[..3] != [255, 255, 255]).count() > 1000, "frame {k} is drawn");
    }
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn a_window_shows_only_its_part_and_a_folder_gives_one_frame_per_snapshot_and_a_gif() {
    let out = scratch("window");
    let scene = root("scenes/paper.toml");
    run(&scene, &out, "4", "2");
    let snap = out.join("snapshots").join("snap_000002.xyz");
    let text = std::fs::read_to_string(&snap).unwrap();
    let inside =
        text.lines().skip(2).filter(|l| l.split_whitespace().nth(1).unwrap().parse::<f64>().unwrap() <= 100.0).count();
    let image = out.join("left.svg");
    ok(&["render", snap.to_str().unwrap(), "--scene", &scene, "--out", image.to_str().unwrap(), "--window", "0,100"]);
    let drawn = std::fs::read_to_string(&image).unwrap().matches("<circle").count();
    // The view is padded by 2% of its size: a disc or two beyond x = 100 may show.
    assert!(drawn >= inside && drawn <= inside + 8, "{drawn} drawn, {inside} with x ≤ 100");
    let movie = out.join("movie");
    ok(&["render", out.join("snapshots").to_str().unwrap(), "--out", movie.to_str().unwrap(), "--color", "height"]);
    let frames = std::fs::read_dir(&movie)
        .unwrap()
        .filter(|e| e.as_ref().unwrap().file_name().to_string_lossy().starts_with("frame_"))
        .count();
    assert_eq!(frames, 3, "snapshots at t = 0, 2, 4");
    let animation = std::fs::read_to_string(movie.join("movie.svg")).unwrap();
    assert_eq!(animation.matches("<animate").count(), 3);
    // The same snapshots as a GIF a slide plays: decoded by the gif crate's decoder, one frame per snapshot, the
    // discs and the colour bar drawn.
    let gif_path = out.join("movie.gif");
    ok(&[
        "render",
        out.join("snapshots").to_str().unwrap(),
        "--scene",
        &scene,
        "--out",
        gif_path.to_str().unwrap(),
        "--fps",
        "4",
        "--pixels",
        "400",
    ]);
    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::RGBA);
    let mut decoder = options.read_info(std::fs::File::open(&gif_path).unwrap()).unwrap();
    let (w, h) = (decoder.width() as usize, decoder.height() as usize);
    assert!((400..500).contains(&w) && h > 10, "{w} × {h}");
    let mut decoded = 0;
    while let Some(frame) = decoder.read_next_frame().unwrap() {
        assert_eq!(frame.delay, 25, "4 frames per second");
        let px = |x: usize, y: usize| &frame.buffer[4 * (y * w + x)..4 * (y * w + x) + 3];
        let coloured = (0..w * h).filter(|&k| px(k % w, k / w) != [255, 255, 255]).count();
        assert!(coloured > 100, "frame {decoded} is blank");
        // The colour bar: a column right of the drawn area running from the ramp's yellow at the top to its dark
        // blue at the bottom, as the GIF's 256-colour palette keeps them (the bar's anti-aliased ends skipped).
        let bar = (w * 3 / 4..w).find(|&x| {
            let column: Vec<&[u8]> = (0..h).map(|y| px(x, y)).filter(|p| *p != [255, 255, 255]).collect();
            let n = column.len();
            let (top, bottom) = (&column[..n / 4], &column[n - n / 4..]);
            n > h / 2 && top.iter().any(|p| p[0] > 180 && p[2] < 100) && bottom.iter().any(|p| p[0] < 100 && p[2] > 60)
        });
        assert!(bar.is_some(), "frame {decoded}: no colour bar");
        // The caption above the drawn area: dark text in the top band, left of the colour bar.
        let caption = (0..h / 6).flat_map(|y| (0..w / 2).map(move |x| (x, y))).filter(|&(x, y)| px(x, y)[0] < 100);
        assert!(caption.count() > 100, "frame {decoded}: no caption");
        decoded += 1;
    }
    assert_eq!(decoded, 3, "snapshots at t = 0, 2, 4");
}

#[test]
fn bad_render_and_phase_diagram_input_is_refused_naming_the_key() {
    let out = scratch("bad");
    std::fs::create_dir_all(&out).unwrap();
    let not_xyz = root("scenes/paper.toml");
    let good = out.join("one.xyz");
    std::fs::write(&good, "1\nProperties=pos:R:2:velo:R:2 Time=0\n5 5 0 0\n").unwrap();
    let at = |name: &str| out.join(name).display().to_string();
    let (dir, one, svg, png, gif) = (at(""), at("one.xyz"), at("x.svg"), at("x.png"), at("m.gif"));
    let (jpg, pdf, one_gif) = (at("x.jpg"), at("m.pdf"), at("x.gif"));
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["render", &not_xyz, "--out", &svg], "SNAPSHOT"),
        (vec!["render", &one, "--out", &svg, "--color", "pressure"], "--color"),
        (vec!["render", &one, "--scene", &not_xyz, "--out", &svg, "--window", "700,800"], "--window"),
        (vec!["render", &one, "--out", &svg, "--window", "9,1"], "--window"),
        (vec!["render", &one, "--out", &jpg], "--out"),
        (vec!["render", &dir, "--out", &pdf], "a folder (one SVG frame each), FILE.gif or FILE.png"),
        (vec!["render", &one, "--out", &png, "--dpi", "3"], "--dpi"),
        (vec!["render", &one, "--out", &png, "--width", "20000"], "--width"),
        (vec!["render", &one, "--out", &png, "--format", "pdf"], "--format"),
        (vec!["render", &one, "--out", &one_gif], "a .gif movie is made from a folder"),
        (vec!["render", &dir, "--out", &gif, "--fps", "0"], "--fps"),
        (vec!["render", &dir, "--out", &gif, "--pixels", "5"], "--pixels"),
        (vec!["phase-diagram", "--quick", "--format", "png,tiff", "--out", &dir], "--format"),
        (vec!["phase-diagram", "--quick", "--epsilon", "2", "--n-sigma", "1", "--out", &dir], "e²"),
        (vec!["phase-diagram", "--quick", "--reading", "peak", "--out", &dir], "--reading"),
    ];
    for (args, needle) in cases {
        let o = granular(&args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(needle) && !err.contains("panicked"), "{args:?}: {err}");
    }
}

#[test]
fn quick_phase_diagram_writes_its_table_maps_and_report() {
    let out = scratch("phase");
    ok(&["phase-diagram", "--quick", "--out", out.to_str().unwrap()]);
    let dir = out.join("amplitude");
    let csv = std::fs::read_to_string(dir.join("phase_diagram.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 9, "{csv}");
    assert!(csv.lines().skip(1).all(|l| ["separated", "convecting", "uniform"].iter().any(|p| l.ends_with(p))));
    let map = std::fs::read_to_string(dir.join("phase_diagram.svg")).unwrap();
    assert!(map.contains("separated fraction") && map.matches("<text").count() > 9);
    let report = std::fs::read_to_string(dir.join("report.md")).unwrap();
    assert!(report.contains("Transition line") && report.contains("Nσ ≤ 5"), "{report}");
    // The uniform corner: ε = 0.1 at Nσ = 1 hardly ever shows a dense region.
    let low = csv.lines().find(|l| l.starts_with("0.1,1,")).unwrap();
    assert!(low.ends_with("uniform"), "{low}");
    // A second launch finds every run done and only writes the report again, here with PNG and PDF pictures beside
    // the SVGs.
    let o = ok(&["phase-diagram", "--quick", "--format", "png,pdf", "--out", out.to_str().unwrap()]);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(stdout.contains("18 runs, 18 already done") && stdout.contains("as png and pdf"), "{stdout}");
    for name in ["phase_diagram", "transition"] {
        let png = std::fs::read(dir.join(format!("{name}.png"))).unwrap();
        assert!(png.starts_with(b"\x89PNG\r\n\x1a\n"), "{name}.png");
        let pdf = std::fs::read(dir.join(format!("{name}.pdf"))).unwrap();
        assert!(pdf.starts_with(b"%PDF-"), "{name}.pdf");
    }
}

/// The centres (cx, cy) of the coloured circles of a picture, in drawing order (a shaded sphere's overlay, which
/// repeats its centre, left out).
fn centres(svg: &str) -> Vec<(f64, f64)> {
    svg.lines()
        .filter(|l| l.starts_with("<circle") && !l.contains("url(#shade)"))
        .map(|l| (attribute(l, "cx"), attribute(l, "cy")))
        .collect()
}

#[test]
fn spheres_render_as_a_depth_sorted_shaded_projection() {
    let out = scratch("spheres");
    std::fs::create_dir_all(&out).unwrap();
    // Three spheres: A nearest along y, C farthest; along z, C highest.
    let snapshot = out.join("three.xyz");
    std::fs::write(
        &snapshot,
        "3\nProperties=id:I:1:pos:R:3:velo:R:3:radius:R:1 Time=1.5\n\
         0 2.0 1.0 2.0 1.0 0.0 0.0 0.5\n1 2.5 3.0 2.2 0.0 2.0 0.0 0.5\n2 5.0 8.0 4.0 0.0 0.0 3.0 0.5\n",
    )
    .unwrap();
    let picture = |colour: &str, extra: &[&str]| {
        let image = out.join("p.svg");
        let args = ["render", snapshot.to_str().unwrap(), "--out", image.to_str().unwrap(), "--color", colour];
        ok(&[&args[..], extra].concat());
        std::fs::read_to_string(&image).unwrap()
    };
    // The default side view (x across, z up, seen along y): drawn C, B, A — the farthest first — each shaded.
    let side = picture("id", &[]);
    let c = centres(&side);
    assert_eq!(c.len(), 3, "{side}");
    assert!(c[0].0 > c[1].0 && c[1].0 > c[2].0, "C (x = 5), B (2.5), A (2) in that order: {c:?}");
    assert!(c[0].1 < c[2].1, "C (z = 4) above A (z = 2): {c:?}");
    assert_eq!(side.matches("url(#shade)").count(), 3);
    assert!(side.contains("x from") && side.contains("z from") && side.contains("all 3 spheres"), "{side}");
    // As a PNG (decoded): the nearest sphere, A, is lit on its upper left and dark at its lower-right rim.
    #[cfg(feature = "pictures")]
    {
        let png = out.join("p.png");
        ok(&["render", snapshot.to_str().unwrap(), "--out", png.to_str().unwrap(), "--color", "id"]);
        let (w, _, _, bytes) = decode(&png);
        let s = w as f64 / attribute(&side, "width");
        let a = side.lines().filter(|l| l.starts_with("<circle") && !l.contains("url(#shade)")).nth(2).unwrap();
        let (x, y, r) = (attribute(a, "cx") * s, attribute(a, "cy") * s, attribute(a, "r") * s);
        let light = |dx: f64, dy: f64| {
            let k = 4 * (((y + dy * r) as usize) * w + (x + dx * r) as usize);
            bytes[k..k + 3].iter().map(|&b| f64::from(b)).sum::<f64>()
        };
        assert!(light(-0.3, -0.35) > light(0.6, 0.6) + 60.0, "{} vs {}", light(-0.3, -0.35), light(0.6, 0.6));
    }
    // Seen from above (x across, y up, seen along z): C (z = 4) first, A (z = 2) last; y sets the height.
    let above = picture("id", &["--axes", "xy"]);
    let c = centres(&above);
    assert!(c[0].0 > c[2].0 && c[0].1 < c[2].1, "C drawn first, above A in the picture: {c:?}");
    assert!(above.contains("sphere index"), "{above}");
    // A slab along y keeps A and B.
    let slab = picture("id", &["--slab", "0,4"]);
    assert_eq!(centres(&slab).len(), 2);
    assert!(slab.contains("2 of 3 spheres") && slab.contains("y from 0 to 4"), "{slab}");
    // Colour by speed: the full speed. B moves along y, the axis the side view is seen along: in-plane its speed
    // would be 0, the bottom of the ramp (rgb(68,1,84)); it is 2 of C's 3.
    let speed = picture("speed", &[]);
    let b = speed.lines().filter(|l| l.starts_with("<circle") && !l.contains("url(#shade)")).nth(1).unwrap();
    assert!(!b.contains("rgb(68,1,84)") && !b.contains("rgb(253,231,37)"), "B coloured by its speed 2: {b}");
    // A scene of spheres draws its box's walls; an example bed's snapshot draws every sphere.
    let bed = out.join("bed");
    run(&root("examples/vibrated_bed_3d.toml"), &bed, "4", "2");
    let shot = bed.join("snapshots").join("snap_000002.xyz");
    let n: usize = std::fs::read_to_string(&shot).unwrap().lines().next().unwrap().trim().parse().unwrap();
    let image = out.join("bed.svg");
    let scene = root("examples/vibrated_bed_3d.toml");
    ok(&["render", shot.to_str().unwrap(), "--scene", &scene, "--out", image.to_str().unwrap()]);
    let svg = std::fs::read_to_string(&image).unwrap();
    assert_eq!(centres(&svg).len(), n);
    assert!(svg.contains("<line x1"), "the walls and the base are drawn");
    // Bad input: an axis twice, a slab or axes for discs, a scene of the other dimension.
    let discs = out.join("discs");
    run(&root("examples/equilibrium.toml"), &discs, "1", "1");
    let disc_shot = discs.join("snapshots").join("snap_000001.xyz");
    let image = out.join("bad.svg");
    let (three, two) = (snapshot.to_str().unwrap(), disc_shot.to_str().unwrap());
    let equilibrium = root("examples/equilibrium.toml");
    for (args, key) in [
        (vec![three, "--axes", "xx"], "--axes"),
        (vec![three, "--axes", "xw"], "--axes"),
        (vec![three, "--slab", "4,1"], "--slab"),
        (vec![two, "--slab", "0,1"], "--slab"),
        (vec![two, "--axes", "xz"], "--axes"),
        (vec![three, "--scene", &equilibrium], "--scene"),
        (vec![two, "--scene", &scene], "--scene"),
    ] {
        let o = granular(&[&["render"][..], &args, &["--out", image.to_str().unwrap()]].concat());
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(key) && !err.contains("panicked"), "{args:?} names {key}: {err}");
    }
    let _ = std::fs::remove_dir_all(&out);
}
