//! Minimal SVG plots (line plots, heat maps with colour bars, arrows over a map) for reports: plain text, no fonts or system libraries needed.
//! Every plot is written beside the CSV of its data.

use std::fmt::Write as _;

const W: f64 = 640.0;
const H: f64 = 400.0;
const LEFT: f64 = 70.0;
const RIGHT: f64 = 20.0;
const TOP: f64 = 40.0;
const BOTTOM: f64 = 50.0;
const COLOURS: [&str; 6] = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#7f7f7f"];

/// One curve.
pub struct Series<'a> {
    /// Legend text.
    pub name: &'a str,
    /// Abscissae.
    pub x: &'a [f64],
    /// Ordinates (same length as `x`).
    pub y: &'a [f64],
    /// Standard errors of `y`, drawn as a shaded band ±1 standard error (empty: no band).
    pub err: &'a [f64],
}

impl<'a> Series<'a> {
    /// A curve without error bars.
    pub fn new(name: &'a str, x: &'a [f64], y: &'a [f64]) -> Self {
        Series { name, x, y, err: &[] }
    }

    /// A curve with a ±1 standard-error band.
    pub fn with_err(name: &'a str, x: &'a [f64], y: &'a [f64], err: &'a [f64]) -> Self {
        Series { name, x, y, err }
    }
}

/// Axis scaling.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Scale {
    /// Linear axis.
    Linear,
    /// Logarithmic axis (positive values only).
    Log,
}

fn range(values: impl Iterator<Item = f64>, scale: Scale) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite() && (scale == Scale::Linear || *v > 0.0)) {
        let v = if scale == Scale::Log { v.log10() } else { v };
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if hi - lo < 1e-12 {
        return (lo - 0.5, hi + 0.5);
    }
    let pad = 0.05 * (hi - lo);
    (lo - pad, hi + pad)
}

fn header(title: &str) -> String {
    header_of_width(title, W)
}

/// Room right of a map's plot area for its colour bar.
const BAR: f64 = 90.0;
/// Steps of a colour bar's gradient.
const BAR_STEPS: usize = 32;

fn header_of_width(title: &str, width: f64) -> String {
    format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{H}\" font-family=\"sans-serif\" font-size=\"12\">\n\
         <rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<text x=\"{}\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">{}</text>\n",
        W / 2.0,
        escape(title)
    )
}

/// A map's header: the plot's width plus room for the colour bar.
fn map_header(title: &str) -> String {
    header_of_width(title, W + BAR)
}

/// A vertical colour bar right of the plot area: values `range` bottom to top, `colour(f)` at the fraction f ∈ [0, 1]
/// of the range, round ticks, and `label` beside it.
fn colour_bar(s: &mut String, range: (f64, f64), label: &str, colour: impl Fn(f64) -> (f64, f64, f64)) {
    let ph = H - TOP - BOTTOM;
    let (x, w) = (W + 4.0, 14.0);
    for k in 0..BAR_STEPS {
        let f = (k as f64 + 0.5) / BAR_STEPS as f64;
        let (r, g, b) = colour(f);
        let _ = writeln!(
            s,
            "<rect x=\"{x}\" y=\"{:.2}\" width=\"{w}\" height=\"{:.2}\" fill=\"rgb({r:.0},{g:.0},{b:.0})\"/>",
            TOP + ph - (k + 1) as f64 / BAR_STEPS as f64 * ph,
            ph / BAR_STEPS as f64 + 0.3
        );
    }
    let _ = writeln!(s, "<rect x=\"{x}\" y=\"{TOP}\" width=\"{w}\" height=\"{ph}\" fill=\"none\" stroke=\"black\"/>");
    for (v, text) in ticks(range, Scale::Linear) {
        let y = TOP + ph - (v - range.0) / (range.1 - range.0) * ph;
        let _ =
            writeln!(s, "<line x1=\"{}\" y1=\"{y:.1}\" x2=\"{}\" y2=\"{y:.1}\" stroke=\"black\"/>", x + w, x + w + 3.0);
        let _ = writeln!(s, "<text x=\"{}\" y=\"{:.1}\">{text}</text>", x + w + 5.0, y + 4.0);
    }
    let lx = W + BAR - 8.0;
    let _ = writeln!(
        s,
        "<text x=\"{lx}\" y=\"{}\" text-anchor=\"middle\" transform=\"rotate(-90 {lx} {})\">{}</text>",
        TOP + ph / 2.0,
        TOP + ph / 2.0,
        escape(label)
    );
}

/// Blue (−1) through white (0) to red (+1).
fn diverging(f: f64) -> (f64, f64, f64) {
    let f = f.clamp(-1.0, 1.0);
    let (red, blue) = if f >= 0.0 { (255.0, 255.0 * (1.0 - f)) } else { (255.0 * (1.0 + f), 255.0) };
    (red, 255.0 * (1.0 - f.abs()), blue)
}

/// White (0) to dark red (1).
fn reds(f: f64) -> (f64, f64, f64) {
    let f = f.clamp(0.0, 1.0);
    (255.0 - 115.0 * f, 255.0 * (1.0 - f), 255.0 * (1.0 - f))
}

/// White (0) to dark blue (1).
fn blues(f: f64) -> (f64, f64, f64) {
    let f = f.clamp(0.0, 1.0);
    (255.0 * (1.0 - 0.9 * f), 255.0 * (1.0 - 0.75 * f), 255.0 - 100.0 * f)
}

/// Text made safe for SVG.
pub(crate) fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

/// Tick positions (in axis units: log10 of the value on a log axis) and their labels: multiples of 1, 2 or 5
/// × 10ᵏ on a linear axis, about five of them; powers of ten on a log axis (every second or fifth when there are
/// many).
pub fn ticks(r: (f64, f64), scale: Scale) -> Vec<(f64, String)> {
    let span = r.1 - r.0;
    if !(span.is_finite() && span > 0.0) {
        return vec![];
    }
    if scale == Scale::Log {
        let (lo, hi) = (r.0.ceil() as i64, r.1.floor() as i64);
        if r.1 - r.0 < 2.0 && hi >= lo {
            // Under two decades: 1, 2 and 5 × 10ᵏ.
            let mut out = vec![];
            for k in (r.0.floor() as i64)..=(r.1.ceil() as i64) {
                for m in [1.0f64, 2.0, 5.0] {
                    let v = (m * 10f64.powi(k as i32)).log10();
                    if v >= r.0 && v <= r.1 {
                        out.push((v, if m == 1.0 { format!("1e{k}") } else { format!("{m}e{k}") }));
                    }
                }
            }
            return out;
        }
        if hi >= lo {
            let step = ((hi - lo) / 6 + 1) as usize;
            return (lo..=hi).step_by(step).map(|k| (k as f64, format!("1e{k}"))).collect();
        }
        // Less than a decade: linear ticks of the values.
        return ticks((10f64.powf(r.0), 10f64.powf(r.1)), Scale::Linear)
            .into_iter()
            .filter(|(v, _)| *v > 0.0)
            .map(|(v, l)| (v.log10(), l))
            .collect();
    }
    let raw = span / 5.0;
    let magnitude = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0].into_iter().map(|m| m * magnitude).find(|s| *s >= raw).unwrap_or(10.0 * magnitude);
    let decimals = (-step.log10().floor()).max(0.0) as usize;
    // In scientific notation, as many mantissa digits as the step needs for the labels to differ (−7.2190e-2,
    // −7.2200e-2 on a narrow range near −0.0722, not −7.2e-2 twice).
    let largest = r.0.abs().max(r.1.abs());
    let mantissa = (largest.log10().floor() - step.log10().floor()).max(1.0) as usize;
    let mut v = (r.0 / step).ceil() * step;
    let mut out = vec![];
    while v <= r.1 + 1e-9 * step {
        let label =
            if !(1e-3..1e5).contains(&step) { format!("{v:.mantissa$e}") } else { format!("{:.*}", decimals, v + 0.0) };
        out.push((v, label));
        v += step;
    }
    out
}

fn axes(s: &mut String, xr: (f64, f64), yr: (f64, f64), xs: Scale, ys: Scale, xlabel: &str, ylabel: &str) {
    let (pw, ph) = (W - LEFT - RIGHT, H - TOP - BOTTOM);
    let _ =
        writeln!(s, "<rect x=\"{LEFT}\" y=\"{TOP}\" width=\"{pw}\" height=\"{ph}\" fill=\"none\" stroke=\"black\"/>");
    for (v, label) in ticks(xr, xs) {
        let x = LEFT + (v - xr.0) / (xr.1 - xr.0) * pw;
        let _ = writeln!(
            s,
            "<line x1=\"{x:.1}\" y1=\"{}\" x2=\"{x:.1}\" y2=\"{}\" stroke=\"black\"/>",
            TOP + ph,
            TOP + ph + 4.0
        );
        let _ = writeln!(s, "<text x=\"{x:.1}\" y=\"{}\" text-anchor=\"middle\">{label}</text>", TOP + ph + 16.0);
    }
    for (v, label) in ticks(yr, ys) {
        let y = TOP + ph - (v - yr.0) / (yr.1 - yr.0) * ph;
        let _ = writeln!(s, "<line x1=\"{}\" y1=\"{y:.1}\" x2=\"{LEFT}\" y2=\"{y:.1}\" stroke=\"black\"/>", LEFT - 4.0);
        let _ = writeln!(s, "<text x=\"{}\" y=\"{:.1}\" text-anchor=\"end\">{label}</text>", LEFT - 6.0, y + 4.0);
    }
    axis_labels(s, xlabel, ylabel);
}

/// The x label under the plot area and the y label, rotated, left of it.
fn axis_labels(s: &mut String, xlabel: &str, ylabel: &str) {
    let (pw, ph) = (W - LEFT - RIGHT, H - TOP - BOTTOM);
    let _ = writeln!(
        s,
        "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>",
        LEFT + pw / 2.0,
        H - 10.0,
        escape(xlabel)
    );
    let _ = writeln!(
        s,
        "<text x=\"16\" y=\"{}\" text-anchor=\"middle\" transform=\"rotate(-90 16 {})\">{}</text>",
        TOP + ph / 2.0,
        TOP + ph / 2.0,
        escape(ylabel)
    );
}

/// A line plot of several series.
pub fn line_plot(title: &str, xlabel: &str, ylabel: &str, series: &[Series], xs: Scale, ys: Scale) -> String {
    let xr = range(series.iter().flat_map(|s| s.x.iter().copied()), xs);
    let yr = range(
        series.iter().flat_map(|s| {
            s.y.iter().enumerate().flat_map(|(k, &y)| {
                let e = s.err.get(k).copied().filter(|e| e.is_finite()).unwrap_or(0.0);
                [y - e, y + e]
            })
        }),
        ys,
    );
    let mut s = header(title);
    axes(&mut s, xr, yr, xs, ys, xlabel, ylabel);
    let (pw, ph) = (W - LEFT - RIGHT, H - TOP - BOTTOM);
    let map = |v: f64, r: (f64, f64), sc: Scale| {
        let v = if sc == Scale::Log { v.log10() } else { v };
        (v - r.0) / (r.1 - r.0)
    };
    for (k, ser) in series.iter().enumerate() {
        let c = COLOURS[k % COLOURS.len()];
        // The ±1 standard-error band: the upper edge left to right, the lower edge back.
        if !ser.err.is_empty() {
            let point = |x: f64, y: f64| -> Option<(f64, f64)> {
                let ok = x.is_finite()
                    && y.is_finite()
                    && (xs == Scale::Linear || x > 0.0)
                    && (ys == Scale::Linear || y > 0.0);
                ok.then(|| (LEFT + map(x, xr, xs) * pw, TOP + ph - map(y, yr, ys) * ph))
            };
            let pts: Vec<(f64, f64, f64)> = ser
                .x
                .iter()
                .zip(ser.y)
                .zip(ser.err)
                .filter(|((x, y), e)| x.is_finite() && y.is_finite() && e.is_finite())
                .map(|((&x, &y), &e)| (x, y, e))
                .collect();
            let upper: Vec<(f64, f64)> = pts.iter().filter_map(|&(x, y, e)| point(x, y + e)).collect();
            let lower: Vec<(f64, f64)> = pts
                .iter()
                .rev()
                .filter_map(|&(x, y, e)| point(x, (y - e).max(if ys == Scale::Log { y * 1e-3 } else { y - e })))
                .collect();
            if upper.len() >= 2 {
                let mut d = String::new();
                for (i, (px, py)) in upper.iter().chain(&lower).enumerate() {
                    let _ = write!(d, "{}{px:.1},{py:.1} ", if i == 0 { "M" } else { "L" });
                }
                let _ = writeln!(s, "<path d=\"{d}Z\" fill=\"{c}\" fill-opacity=\"0.2\" stroke=\"none\"/>");
            }
        }
        let mut d = String::new();
        let mut pen_up = true;
        for (&x, &y) in ser.x.iter().zip(ser.y) {
            let ok =
                x.is_finite() && y.is_finite() && (xs == Scale::Linear || x > 0.0) && (ys == Scale::Linear || y > 0.0);
            if !ok {
                pen_up = true;
                continue;
            }
            let px = LEFT + map(x, xr, xs) * pw;
            let py = TOP + ph - map(y, yr, ys) * ph;
            let _ = write!(d, "{}{px:.1},{py:.1} ", if pen_up { "M" } else { "L" });
            pen_up = false;
        }
        let _ = writeln!(s, "<path d=\"{d}\" fill=\"none\" stroke=\"{c}\" stroke-width=\"1.5\"/>");
        let _ = writeln!(
            s,
            "<text x=\"{}\" y=\"{}\" fill=\"{c}\" text-anchor=\"end\">{}</text>",
            W - RIGHT - 6.0,
            TOP + 16.0 + 15.0 * k as f64,
            escape(ser.name)
        );
    }
    s.push_str("</svg>\n");
    s
}

/// The plot area tiled by `rows` (bottom to top) × columns (left to right), each cell filled with `colour(value)`
/// as (red, green, blue) in 0–255.
fn cells(s: &mut String, rows: &[Vec<f64>], colour: impl Fn(f64) -> (f64, f64, f64)) {
    let (pw, ph) = (W - LEFT - RIGHT, H - TOP - BOTTOM);
    let nr = rows.len().max(1) as f64;
    for (r, row) in rows.iter().enumerate() {
        let nc = row.len().max(1) as f64;
        for (c, &v) in row.iter().enumerate() {
            let (red, green, blue) = colour(v);
            let _ = writeln!(
                s,
                "<rect x=\"{:.2}\" y=\"{:.2}\" width=\"{:.2}\" height=\"{:.2}\" fill=\"rgb({red:.0},{green:.0},{blue:.0})\"/>",
                LEFT + c as f64 / nc * pw,
                TOP + ph - (r + 1) as f64 / nr * ph,
                pw / nc + 0.3,
                ph / nr + 0.3,
            );
        }
    }
}

/// A heat map of `rows` (time, bottom to top) × columns (x), blue (low) to red (high), symmetric about 0, with a
/// colour bar labelled `bar_label`.
pub fn heat_map(
    title: &str,
    xlabel: &str,
    ylabel: &str,
    x_range: (f64, f64),
    y_range: (f64, f64),
    rows: &[Vec<f64>],
    bar_label: &str,
) -> String {
    let mut s = map_header(title);
    axes(&mut s, x_range, y_range, Scale::Linear, Scale::Linear, xlabel, ylabel);
    let limit = rows.iter().flatten().filter(|v| v.is_finite()).fold(1e-12f64, |a, v| a.max(v.abs()));
    cells(&mut s, rows, |v| diverging(v / limit));
    colour_bar(&mut s, (-limit, limit), bar_label, |f| diverging(2.0 * f - 1.0));
    s.push_str("</svg>\n");
    s
}

/// Arrows (x, y, u, v) in data units over a sequential (white to blue) map of non-negative `rows`, scaled so that
/// the fastest arrow spans 0.9 of a cell; NaN arrows are left out.
#[allow(clippy::too_many_arguments)]
pub fn quiver_map(
    title: &str,
    xlabel: &str,
    ylabel: &str,
    x_range: (f64, f64),
    y_range: (f64, f64),
    rows: &[Vec<f64>],
    bar_label: &str,
    arrows: &[(f64, f64, f64, f64)],
) -> String {
    let mut s = map_header(title);
    axes(&mut s, x_range, y_range, Scale::Linear, Scale::Linear, xlabel, ylabel);
    let top = rows.iter().flatten().filter(|v| v.is_finite()).fold(0.0f64, |a, &v| a.max(v)).max(1e-300);
    cells(&mut s, rows, |v| blues(v / top));
    colour_bar(&mut s, (0.0, top), bar_label, blues);
    let (pw, ph) = (W - LEFT - RIGHT, H - TOP - BOTTOM);
    let px = |x: f64| LEFT + (x - x_range.0) / (x_range.1 - x_range.0) * pw;
    let py = |y: f64| TOP + ph - (y - y_range.0) / (y_range.1 - y_range.0) * ph;
    let columns = rows.first().map_or(1, |r| r.len()).max(1) as f64;
    let cell_px = (pw / columns).min(ph / rows.len().max(1) as f64);
    // Pixels per unit speed, the same along both axes so that arrows point along the flow as drawn.
    let fastest =
        arrows.iter().filter(|a| a.2.is_finite() && a.3.is_finite()).fold(0.0f64, |m, a| m.max(a.2.hypot(a.3)));
    let scale = if fastest > 0.0 { 0.9 * cell_px / fastest } else { 0.0 };
    for &(x, y, u, v) in arrows.iter().filter(|a| a.2.is_finite() && a.3.is_finite()) {
        let (x0, y0) = (px(x), py(y));
        let (dx, dy) = (u * scale, -v * scale);
        let len = dx.hypot(dy);
        if len < 0.5 {
            continue;
        }
        let (x1, y1) = (x0 + dx, y0 + dy);
        let (ux, uy) = (dx / len, dy / len);
        let head = (0.35 * len).min(4.0);
        let _ = writeln!(
            s,
            "<path d=\"M{x0:.1},{y0:.1} L{x1:.1},{y1:.1} M{:.1},{:.1} L{x1:.1},{y1:.1} L{:.1},{:.1}\" stroke=\"black\" \
             stroke-width=\"0.8\" fill=\"none\"/>",
            x1 - head * (ux - 0.5 * uy),
            y1 - head * (uy + 0.5 * ux),
            x1 - head * (ux + 0.5 * uy),
            y1 - head * (uy - 0.5 * ux),
        );
    }
    let _ = writeln!(
        s,
        "<text x=\"{}\" y=\"{}\" text-anchor=\"end\">longest arrow: {fastest:.3}</text>",
        W - RIGHT,
        TOP - 6.0
    );
    s.push_str("</svg>\n");
    s
}

/// A heat map of non-negative `rows` (y, bottom to top) × columns (x) on a logarithmic colour scale: white at
/// 10⁻³ of the largest value and below, dark red at the largest (a power spectrum over x and frequency).
pub fn power_map(
    title: &str,
    xlabel: &str,
    ylabel: &str,
    x_range: (f64, f64),
    y_range: (f64, f64),
    rows: &[Vec<f64>],
) -> String {
    let mut s = map_header(title);
    axes(&mut s, x_range, y_range, Scale::Linear, Scale::Linear, xlabel, ylabel);
    let top = rows.iter().flatten().filter(|v| v.is_finite()).fold(0.0f64, |a, &v| a.max(v));
    cells(&mut s, rows, |v| {
        let f = if top > 0.0 && v > 0.0 { ((v / top).log10() / 3.0 + 1.0).clamp(0.0, 1.0) } else { 0.0 };
        reds(f)
    });
    let decade = if top > 0.0 { top.log10() } else { 0.0 };
    colour_bar(&mut s, (decade - 3.0, decade), "log₁₀ power", reds);
    s.push_str("</svg>\n");
    s
}

/// A grid of labelled cells: columns `x_labels` (left to right) × rows `y_labels` (bottom to top), each filled on
/// a white-to-red scale over `range` by its value (grey where NaN) and marked with its text: a phase diagram
/// over unevenly spaced parameters.
#[allow(clippy::too_many_arguments)]
pub fn category_grid(
    title: &str,
    xlabel: &str,
    ylabel: &str,
    x_labels: &[String],
    y_labels: &[String],
    values: &[Vec<f64>],
    marks: &[Vec<String>],
    range: (f64, f64),
    bar_label: &str,
) -> String {
    let mut s = map_header(title);
    let (pw, ph) = (W - LEFT - RIGHT, H - TOP - BOTTOM);
    let (nc, nr) = (x_labels.len().max(1) as f64, y_labels.len().max(1) as f64);
    for (r, row) in values.iter().enumerate() {
        for (c, &v) in row.iter().enumerate() {
            let (red, green, blue) =
                if v.is_finite() { reds((v - range.0) / (range.1 - range.0)) } else { (200.0, 200.0, 200.0) };
            let (x, y) = (LEFT + c as f64 / nc * pw, TOP + ph - (r + 1) as f64 / nr * ph);
            let _ = writeln!(
                s,
                "<rect x=\"{x:.2}\" y=\"{y:.2}\" width=\"{:.2}\" height=\"{:.2}\" fill=\"rgb({red:.0},{green:.0},{blue:.0})\" \
                 stroke=\"white\"/>",
                pw / nc,
                ph / nr
            );
            if let Some(m) = marks.get(r).and_then(|m| m.get(c)) {
                let _ = writeln!(
                    s,
                    "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\" font-size=\"14\">{}</text>",
                    x + 0.5 * pw / nc,
                    y + 0.5 * ph / nr + 5.0,
                    escape(m)
                );
            }
        }
    }
    let _ =
        writeln!(s, "<rect x=\"{LEFT}\" y=\"{TOP}\" width=\"{pw}\" height=\"{ph}\" fill=\"none\" stroke=\"black\"/>");
    for (c, label) in x_labels.iter().enumerate() {
        let x = LEFT + (c as f64 + 0.5) / nc * pw;
        let _ =
            writeln!(s, "<text x=\"{x:.1}\" y=\"{}\" text-anchor=\"middle\">{}</text>", TOP + ph + 16.0, escape(label));
    }
    for (r, label) in y_labels.iter().enumerate() {
        let y = TOP + ph - (r as f64 + 0.5) / nr * ph;
        let _ =
            writeln!(s, "<text x=\"{}\" y=\"{:.1}\" text-anchor=\"end\">{}</text>", LEFT - 6.0, y + 4.0, escape(label));
    }
    axis_labels(&mut s, xlabel, ylabel);
    colour_bar(&mut s, range, bar_label, reds);
    s.push_str("</svg>\n");
    s
}

/// The data of a line plot as CSV, one row per point (`series,x,y`, and `stderr` when any series has error
/// bars), so that every plot is also data.
pub fn series_csv(xlabel: &str, ylabel: &str, series: &[Series]) -> String {
    let bands = series.iter().any(|s| !s.err.is_empty());
    let mut s = format!("series,{},{}{}\n", csv_field(xlabel), csv_field(ylabel), if bands { ",stderr" } else { "" });
    for ser in series {
        for (k, (x, y)) in ser.x.iter().zip(ser.y).enumerate() {
            if bands {
                let e = ser.err.get(k).copied().unwrap_or(f64::NAN);
                let _ = writeln!(s, "{},{x},{y},{e}", csv_field(ser.name));
            } else {
                let _ = writeln!(s, "{},{x},{y}", csv_field(ser.name));
            }
        }
    }
    s
}

/// The data of a [`heat_map`] as CSV, one row per cell (`x,y,value` at the cell centres).
pub fn heat_map_csv(xlabel: &str, ylabel: &str, x_range: (f64, f64), y_range: (f64, f64), rows: &[Vec<f64>]) -> String {
    let mut s = format!("{},{},value\n", csv_field(xlabel), csv_field(ylabel));
    let nr = rows.len().max(1) as f64;
    for (r, row) in rows.iter().enumerate() {
        let y = y_range.0 + (r as f64 + 0.5) / nr * (y_range.1 - y_range.0);
        let nc = row.len().max(1) as f64;
        for (c, v) in row.iter().enumerate() {
            let x = x_range.0 + (c as f64 + 0.5) / nc * (x_range.1 - x_range.0);
            let _ = writeln!(s, "{x},{y},{v}");
        }
    }
    s
}

/// A CSV field, quoted when it holds a comma or a quote.
fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n']) { format!("\"{}\"", text.replace('"', "\"\"")) } else { text.to_string() }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plot_data_has_a_row_per_point_and_quotes_awkward_names() {
        let (x, y) = ([1.0, 2.0], [3.0, 4.0]);
        let csv = series_csv("r / σ", "g(r)", &[Series::new("W = 1, 2", &x, &y)]);
        assert_eq!(csv, "series,r / σ,g(r)\n\"W = 1, 2\",1,3\n\"W = 1, 2\",2,4\n");
        let grid = heat_map_csv("x", "t", (0.0, 2.0), (0.0, 10.0), &[vec![1.0, 2.0]]);
        assert_eq!(grid, "x,t,value\n0.5,5,1\n1.5,5,2\n");
    }

    #[test]
    fn plots_are_well_formed_svg() {
        let x = [1.0, 2.0, 3.0];
        let y = [1.0, f64::NAN, 9.0];
        let svg = line_plot("a < b", "x", "y", &[Series::new("s", &x, &y)], Scale::Log, Scale::Log);
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
        assert!(svg.contains("a &lt; b") && svg.contains("M"));
        // Background, frame, 4 cells, and the colour bar's steps and frame.
        let map = heat_map("m", "x", "t", (0.0, 1.0), (0.0, 1.0), &[vec![-1.0, 1.0], vec![0.0, 0.5]], "v");
        assert_eq!(map.matches("<rect").count(), 1 + 1 + 4 + BAR_STEPS + 1);
        let power = power_map("p", "x", "ω", (0.0, 1.0), (0.0, 1.0), &[vec![1.0, 1e-4], vec![0.0, 0.5]]);
        assert_eq!(power.matches("<rect").count(), 1 + 1 + 4 + BAR_STEPS + 1);
        assert!(power.contains("log₁₀ power"));
        // One arrow per finite vector long enough to draw, each a path with its head.
        let arrows =
            [(0.25, 0.25, 1.0, 0.0), (0.75, 0.25, 0.0, -1.0), (0.25, 0.75, f64::NAN, 0.0), (0.75, 0.75, 0.0, 0.0)];
        let q = quiver_map("q", "x", "z", (0.0, 1.0), (0.0, 1.0), &[vec![1.0, 2.0], vec![0.0, 0.5]], "n", &arrows);
        assert_eq!(q.matches("<path").count(), 2);
        assert!(q.contains("longest arrow: 1.000"));
        // A band is a closed, translucent path beside the curve.
        let e = [0.5, 0.5, 0.5];
        let band =
            line_plot("b", "x", "y", &[Series::with_err("s", &x, &[1.0, 2.0, 3.0], &e)], Scale::Linear, Scale::Linear);
        assert!(band.contains("fill-opacity=\"0.2\"") && band.contains("Z\""));
        let csv = series_csv("x", "y", &[Series::with_err("s", &x, &[1.0, 2.0, 3.0], &e)]);
        assert!(csv.starts_with("series,x,y,stderr\ns,1,1,0.5\n"), "{csv}");
    }

    #[test]
    fn ticks_on_a_narrow_range_far_from_zero_have_distinct_labels() {
        let t = ticks((-0.07221, -0.07219), Scale::Linear);
        assert!(t.len() >= 3, "{t:?}");
        let labels: Vec<&String> = t.iter().map(|x| &x.1).collect();
        assert!(labels.windows(2).all(|w| w[0] != w[1]), "{labels:?}");
        assert_eq!(ticks((0.0, 2e-4), Scale::Linear)[1].1, "5.0e-5", "one digit where one suffices, as before");
    }

    #[test]
    fn ticks_are_round_numbers_inside_the_range() {
        let t: Vec<String> = ticks((0.03, 0.97), Scale::Linear).into_iter().map(|t| t.1).collect();
        assert_eq!(t, ["0.2", "0.4", "0.6", "0.8"]);
        let t: Vec<String> = ticks((-1.0, 624.0), Scale::Linear).into_iter().map(|t| t.1).collect();
        assert_eq!(t, ["0", "200", "400", "600"]);
        // A log axis from 3×10⁻⁵ to 2×10⁻²: its decades.
        let t: Vec<String> = ticks((3e-5f64.log10(), 2e-2f64.log10()), Scale::Log).into_iter().map(|t| t.1).collect();
        assert_eq!(t, ["1e-4", "1e-3", "1e-2"]);
        // Under two decades, the 2s and 5s too.
        let t: Vec<String> = ticks((3e-3f64.log10(), 8e-2f64.log10()), Scale::Log).into_iter().map(|t| t.1).collect();
        assert_eq!(t, ["5e-3", "1e-2", "2e-2", "5e-2"]);
    }
}
