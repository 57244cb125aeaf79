//! A picture of the bed: discs to scale (equal scale along x and y), boundaries as line segments, discs coloured by
//! a value with a colour bar; plain SVG (PNG, PDF and GIF frames are made from it by [`super::picture`]). Its text
//! grows with the drawn width (up to twice its size for the full 1600-pixel width), so that a picture shrunk onto a
//! slide or into a GIF keeps a legible caption and colour-bar label.

use super::svg::escape;
use std::fmt::Write as _;

/// One disc to draw.
#[derive(Clone, Copy, Debug)]
pub struct Drawn {
    /// Centre.
    pub pos: [f64; 2],
    /// Radius.
    pub radius: f64,
    /// The value that sets its colour.
    pub value: f64,
}

/// The part of the plane drawn, in data units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    /// Lower-left corner.
    pub min: [f64; 2],
    /// Upper-right corner.
    pub max: [f64; 2],
}

/// Width in pixels of the drawn area (the height follows from the view's aspect ratio).
pub const WIDTH: f64 = 1600.0;
/// Tallest drawn area in pixels: a tall view keeps its aspect ratio and gets narrower.
const MAX_HEIGHT: f64 = 1200.0;
const MARGIN: f64 = 30.0;
const BAR: f64 = 100.0;

/// Pixels per data unit, and the drawn area's width and height, for `view`.
pub fn scale(view: &View) -> (f64, f64, f64) {
    let (w, h) = (view.max[0] - view.min[0], view.max[1] - view.min[1]);
    let s = (WIDTH / w).min(MAX_HEIGHT / h);
    (s, w * s, h * s)
}

/// The picture's layout for a drawn area `pw` × `ph` pixels: the text's scale factor (1 for a drawn width up to 800
/// pixels, growing to 2 at 1600), the total width and the total height.
pub fn layout(pw: f64, ph: f64) -> (f64, f64, f64) {
    let f = (pw / 800.0).clamp(1.0, 2.0);
    (f, pw + 2.0 * MARGIN + BAR * f, ph + 2.0 * MARGIN + 20.0 * f)
}

/// Viridis-like ramp from dark blue (0) through green to yellow (1).
pub(super) fn ramp(f: f64) -> (f64, f64, f64) {
    const STOPS: [(f64, f64, f64); 5] =
        [(68.0, 1.0, 84.0), (59.0, 82.0, 139.0), (33.0, 145.0, 140.0), (94.0, 201.0, 98.0), (253.0, 231.0, 37.0)];
    let f = if f.is_finite() { f.clamp(0.0, 1.0) } else { 0.0 };
    let x = f * (STOPS.len() - 1) as f64;
    let k = (x.floor() as usize).min(STOPS.len() - 2);
    let t = x - k as f64;
    let (a, b) = (STOPS[k], STOPS[k + 1]);
    (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1), a.2 + t * (b.2 - a.2))
}

/// The SVG of `discs` (those whose centre lies in the view) and boundary `segments` over `view`, coloured by value
/// over `range` with the colour bar labelled `label`, and `title` above.
pub fn svg(
    title: &str,
    view: &View,
    discs: &[Drawn],
    segments: &[[[f64; 2]; 2]],
    range: (f64, f64),
    label: &str,
) -> String {
    draw(title, view, discs, segments, (range, label), false)
}

/// [`svg`] for spheres seen along an axis: `spheres` in drawing order (the farthest first, so nearer ones cover
/// them), each shaded as a ball lit from the upper left — its colour, then one shared radial gradient over it that
/// lightens the lit side and darkens the rim.
pub fn spheres_svg(
    title: &str,
    view: &View,
    spheres: &[Drawn],
    segments: &[[[f64; 2]; 2]],
    range: (f64, f64),
    label: &str,
) -> String {
    draw(title, view, spheres, segments, (range, label), true)
}

/// [`svg`] and [`spheres_svg`]: `colour` is the colour bar's range and label.
fn draw(
    title: &str,
    view: &View,
    discs: &[Drawn],
    segments: &[[[f64; 2]; 2]],
    colour: ((f64, f64), &str),
    shaded: bool,
) -> String {
    let (range, label) = colour;
    let (s, pw, ph) = scale(view);
    let (f, width, height) = layout(pw, ph);
    let top = MARGIN + 20.0 * f;
    let px = |x: f64| MARGIN + (x - view.min[0]) * s;
    let py = |y: f64| top + ph - (y - view.min[1]) * s;
    let mut out = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width:.0}\" height=\"{height:.0}\" font-family=\"sans-serif\" \
         font-size=\"{:.1}\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n\
         <text x=\"{MARGIN}\" y=\"{:.1}\" font-size=\"{:.1}\">{}</text>\n\
         <rect x=\"{MARGIN}\" y=\"{top:.1}\" width=\"{pw:.1}\" height=\"{ph:.1}\" fill=\"none\" stroke=\"#bbb\"/>\n",
        12.0 * f,
        10.0 + 14.0 * f,
        14.0 * f,
        escape(title),
    );
    let span = if range.1 > range.0 { range.1 - range.0 } else { 1.0 };
    if shaded {
        out.push_str(
            "<defs><radialGradient id=\"shade\" cx=\"0.38\" cy=\"0.34\" r=\"0.66\">\
             <stop offset=\"0\" stop-color=\"white\" stop-opacity=\"0.6\"/>\
             <stop offset=\"0.45\" stop-color=\"white\" stop-opacity=\"0\"/>\
             <stop offset=\"0.75\" stop-color=\"black\" stop-opacity=\"0.1\"/>\
             <stop offset=\"1\" stop-color=\"black\" stop-opacity=\"0.55\"/></radialGradient></defs>\n",
        );
    }
    let _ = writeln!(out, "<g stroke=\"none\">");
    for d in discs {
        let inside = (0..2).all(|a| d.pos[a] >= view.min[a] && d.pos[a] <= view.max[a]);
        if !inside {
            continue;
        }
        let (r, g, b) = ramp((d.value - range.0) / span);
        let _ = writeln!(
            out,
            "<circle cx=\"{:.2}\" cy=\"{:.2}\" r=\"{:.2}\" fill=\"rgb({r:.0},{g:.0},{b:.0})\"/>",
            px(d.pos[0]),
            py(d.pos[1]),
            d.radius * s
        );
        if shaded {
            let (x, y, r) = (px(d.pos[0]), py(d.pos[1]), d.radius * s);
            let _ = writeln!(out, "<circle cx=\"{x:.2}\" cy=\"{y:.2}\" r=\"{r:.2}\" fill=\"url(#shade)\"/>");
        }
    }
    out.push_str("</g>\n<g stroke=\"black\" stroke-width=\"2\">\n");
    for seg in segments {
        let _ = writeln!(
            out,
            "<line x1=\"{:.1}\" y1=\"{:.1}\" x2=\"{:.1}\" y2=\"{:.1}\"/>",
            px(seg[0][0]),
            py(seg[0][1]),
            px(seg[1][0]),
            py(seg[1][1])
        );
    }
    out.push_str("</g>\n");
    colour_bar(&mut out, (range, label), [f, top, pw, ph]);
    out.push_str("</svg>\n");
    out
}

/// The colour bar beside a drawn area `pw` × `ph` whose top is at `top`, its text scaled by `f`.
fn colour_bar(out: &mut String, (range, label): ((f64, f64), &str), [f, top, pw, ph]: [f64; 4]) {
    let span = if range.1 > range.0 { range.1 - range.0 } else { 1.0 };
    let (bx, bh) = (MARGIN + pw + 16.0 * f, ph.max(60.0));
    const STEPS: usize = 32;
    for k in 0..STEPS {
        let (r, g, b) = ramp((k as f64 + 0.5) / STEPS as f64);
        let _ = writeln!(
            out,
            "<rect x=\"{bx:.1}\" y=\"{:.2}\" width=\"{:.1}\" height=\"{:.2}\" fill=\"rgb({r:.0},{g:.0},{b:.0})\"/>",
            top + bh - (k + 1) as f64 / STEPS as f64 * bh,
            14.0 * f,
            bh / STEPS as f64 + 0.3
        );
    }
    for (v, text) in super::svg::ticks(range, super::svg::Scale::Linear) {
        let y = top + bh - (v - range.0) / span * bh;
        let _ = writeln!(out, "<text x=\"{:.1}\" y=\"{:.1}\">{text}</text>", bx + 18.0 * f, y + 4.0 * f);
    }
    let lx = bx + 78.0 * f;
    let _ = writeln!(
        out,
        "<text x=\"{lx:.1}\" y=\"{:.1}\" text-anchor=\"middle\" transform=\"rotate(-90 {lx:.1} {:.1})\">{}</text>",
        top + bh / 2.0,
        top + bh / 2.0,
        escape(label)
    );
}

/// An animated SVG of equally sized `frames` (each a document from [`svg`]), one after the other for `seconds` each,
/// looping: every frame is a group shown only during its slot (SMIL `animate` on `display`, which browsers play).
pub fn animated(frames: &[String], seconds: f64) -> String {
    let Some(first) = frames.first() else { return String::new() };
    let header = first.lines().next().unwrap_or_default();
    let n = frames.len();
    let total = seconds * n as f64;
    let mut out = format!("{header}\n");
    for (k, frame) in frames.iter().enumerate() {
        let body: Vec<&str> = frame.lines().skip(1).filter(|l| *l != "</svg>").collect();
        let (on, off) = (k as f64 / n as f64, (k + 1) as f64 / n as f64);
        let _ = writeln!(
            out,
            "<g display=\"none\"><animate attributeName=\"display\" values=\"none;inline;none\" \
             keyTimes=\"0;{on:.6};{off:.6}\" calcMode=\"discrete\" dur=\"{total}s\" repeatCount=\"indefinite\"/>"
        );
        for line in body {
            out.push_str(line);
            out.push('\n');
        }
        out.push_str("</g>\n");
    }
    out.push_str("</svg>\n");
    out
}

/// Where the zero level of `f` crosses a grid over `view` (marching squares, `n` cells along x, square cells):
/// line segments, with the crossing on each cell edge interpolated linearly.
pub fn zero_contour(view: &View, n: usize, f: impl Fn([f64; 2]) -> f64) -> Vec<[[f64; 2]; 2]> {
    let h = (view.max[0] - view.min[0]) / n.max(1) as f64;
    let m = ((view.max[1] - view.min[1]) / h).ceil().max(1.0) as usize;
    let at = |i: usize, k: usize| [view.min[0] + i as f64 * h, view.min[1] + k as f64 * h];
    let values: Vec<Vec<f64>> = (0..=m).map(|k| (0..=n).map(|i| f(at(i, k))).collect()).collect();
    let mut segments = vec![];
    for k in 0..m {
        for i in 0..n {
            // Corners counter-clockwise from the lower left, and the edges between them.
            let corners = [(i, k), (i + 1, k), (i + 1, k + 1), (i, k + 1)];
            let mut points = vec![];
            for e in 0..4 {
                let (a, b) = (corners[e], corners[(e + 1) % 4]);
                let (fa, fb) = (values[a.1][a.0], values[b.1][b.0]);
                if (fa < 0.0) != (fb < 0.0) && fa.is_finite() && fb.is_finite() {
                    let t = fa / (fa - fb);
                    let (pa, pb) = (at(a.0, a.1), at(b.0, b.1));
                    points.push([pa[0] + t * (pb[0] - pa[0]), pa[1] + t * (pb[1] - pa[1])]);
                }
            }
            for pair in points.chunks_exact(2) {
                segments.push([pair[0], pair[1]]);
            }
        }
    }
    segments
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn discs_in_the_view_are_drawn_to_scale() {
        let view = View { min: [0.0, 0.0], max: [100.0, 25.0] };
        let discs: Vec<Drawn> =
            (0..10).map(|k| Drawn { pos: [10.0 * k as f64 + 5.0, 2.0], radius: 0.5, value: k as f64 }).collect();
        let text = svg("t", &view, &discs, &[], (0.0, 9.0), "id");
        assert_eq!(text.matches("<circle").count(), 10);
        // 16 px per unit: a disc of radius 0.5 has r = 8 px.
        assert!(text.contains("r=\"8.00\""), "{text}");
        let narrow = View { min: [0.0, 0.0], max: [50.0, 25.0] };
        assert_eq!(svg("t", &narrow, &discs, &[], (0.0, 9.0), "id").matches("<circle").count(), 5);
    }

    #[test]
    fn spheres_are_shaded_in_the_order_given() {
        let view = View { min: [0.0, 0.0], max: [10.0, 10.0] };
        let balls =
            [Drawn { pos: [5.0, 5.0], radius: 1.0, value: 0.0 }, Drawn { pos: [5.5, 5.0], radius: 1.0, value: 1.0 }];
        let text = spheres_svg("t", &view, &balls, &[], (0.0, 1.0), "v");
        assert_eq!(text.matches("fill=\"url(#shade)\"").count(), 2);
        assert_eq!(text.matches("<radialGradient").count(), 1);
        // The second sphere (nearer) is drawn after the first: its colour circle follows the first's shading.
        let first_shade = text.find("url(#shade)").unwrap();
        assert!(text[first_shade..].contains("rgb(253,231,37)"), "{text}");
        assert!(!svg("t", &view, &balls, &[], (0.0, 1.0), "v").contains("shade"));
    }

    #[test]
    fn an_animation_holds_every_frame_once() {
        let view = View { min: [0.0, 0.0], max: [10.0, 10.0] };
        let frame = |x: f64| svg("f", &view, &[Drawn { pos: [x, 5.0], radius: 0.5, value: 0.0 }], &[], (0.0, 1.0), "v");
        let movie = animated(&[frame(2.0), frame(4.0), frame(6.0)], 0.5);
        assert_eq!(movie.matches("<circle").count(), 3);
        assert_eq!(movie.matches("<animate").count(), 3);
        assert_eq!(movie.matches("<svg").count(), 1);
        assert!(movie.contains("keyTimes=\"0;0.333333;0.666667\"") && movie.contains("dur=\"1.5s\""));
    }

    #[test]
    fn the_contour_of_a_line_is_that_line() {
        let view = View { min: [0.0, 0.0], max: [10.0, 10.0] };
        let segments = zero_contour(&view, 20, |p| p[1] - 3.3);
        assert_eq!(segments.len(), 20);
        assert!(segments.iter().flatten().all(|q| (q[1] - 3.3).abs() < 1e-12));
    }
}
