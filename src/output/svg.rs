//! Minimal SVG plots (line plots and a heat map) for reports: plain text, no fonts or system libraries needed.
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
    format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{W}\" height=\"{H}\" font-family=\"sans-serif\" font-size=\"12\">\n\
         <rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<text x=\"{}\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">{}</text>\n",
        W / 2.0,
        escape(title)
    )
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

fn axes(s: &mut String, xr: (f64, f64), yr: (f64, f64), xs: Scale, ys: Scale, xlabel: &str, ylabel: &str) {
    let (pw, ph) = (W - LEFT - RIGHT, H - TOP - BOTTOM);
    let _ =
        writeln!(s, "<rect x=\"{LEFT}\" y=\"{TOP}\" width=\"{pw}\" height=\"{ph}\" fill=\"none\" stroke=\"black\"/>");
    for k in 0..=4 {
        let f = k as f64 / 4.0;
        let label = |r: (f64, f64), sc: Scale| {
            let v = r.0 + f * (r.1 - r.0);
            if sc == Scale::Log { format!("{:.2e}", 10f64.powf(v)) } else { format!("{v:.3}") }
        };
        let x = LEFT + f * pw;
        let y = TOP + ph - f * ph;
        let _ =
            writeln!(s, "<text x=\"{x}\" y=\"{}\" text-anchor=\"middle\">{}</text>", TOP + ph + 16.0, label(xr, xs));
        let _ =
            writeln!(s, "<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>", LEFT - 4.0, y + 4.0, label(yr, ys));
    }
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
    let yr = range(series.iter().flat_map(|s| s.y.iter().copied()), ys);
    let mut s = header(title);
    axes(&mut s, xr, yr, xs, ys, xlabel, ylabel);
    let (pw, ph) = (W - LEFT - RIGHT, H - TOP - BOTTOM);
    let map = |v: f64, r: (f64, f64), sc: Scale| {
        let v = if sc == Scale::Log { v.log10() } else { v };
        (v - r.0) / (r.1 - r.0)
    };
    for (k, ser) in series.iter().enumerate() {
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
        let c = COLOURS[k % COLOURS.len()];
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

/// A heat map of `rows` (time, bottom to top) × columns (x), blue (low) to red (high), symmetric about 0.
pub fn heat_map(
    title: &str,
    xlabel: &str,
    ylabel: &str,
    x_range: (f64, f64),
    y_range: (f64, f64),
    rows: &[Vec<f64>],
) -> String {
    let mut s = header(title);
    axes(&mut s, x_range, y_range, Scale::Linear, Scale::Linear, xlabel, ylabel);
    let (pw, ph) = (W - LEFT - RIGHT, H - TOP - BOTTOM);
    let limit = rows.iter().flatten().filter(|v| v.is_finite()).fold(1e-12f64, |a, v| a.max(v.abs()));
    let nr = rows.len().max(1) as f64;
    for (r, row) in rows.iter().enumerate() {
        let nc = row.len().max(1) as f64;
        for (c, &v) in row.iter().enumerate() {
            let f = (v / limit).clamp(-1.0, 1.0);
            let (red, blue) = if f >= 0.0 { (255.0, 255.0 * (1.0 - f)) } else { (255.0 * (1.0 + f), 255.0) };
            let green = 255.0 * (1.0 - f.abs());
            let _ = writeln!(
                s,
                "<rect x=\"{:.2}\" y=\"{:.2}\" width=\"{:.2}\" height=\"{:.2}\" fill=\"rgb({:.0},{:.0},{:.0})\"/>",
                LEFT + c as f64 / nc * pw,
                TOP + ph - (r + 1) as f64 / nr * ph,
                pw / nc + 0.3,
                ph / nr + 0.3,
                red,
                green,
                blue
            );
        }
    }
    let _ = writeln!(s, "<text x=\"{}\" y=\"{}\" text-anchor=\"end\">colour: ±{limit:.2}</text>", W - RIGHT, TOP - 6.0);
    s.push_str("</svg>\n");
    s
}

/// The data of a line plot as CSV, one row per point (`series,x,y`), so that every plot is also data.
pub fn series_csv(xlabel: &str, ylabel: &str, series: &[Series]) -> String {
    let mut s = format!("series,{},{}\n", csv_field(xlabel), csv_field(ylabel));
    for ser in series {
        for (x, y) in ser.x.iter().zip(ser.y) {
            let _ = writeln!(s, "{},{x},{y}", csv_field(ser.name));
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
        let csv = series_csv("r / σ", "g(r)", &[Series { name: "W = 1, 2", x: &x, y: &y }]);
        assert_eq!(csv, "series,r / σ,g(r)\n\"W = 1, 2\",1,3\n\"W = 1, 2\",2,4\n");
        let grid = heat_map_csv("x", "t", (0.0, 2.0), (0.0, 10.0), &[vec![1.0, 2.0]]);
        assert_eq!(grid, "x,t,value\n0.5,5,1\n1.5,5,2\n");
    }

    #[test]
    fn plots_are_well_formed_svg() {
        let x = [1.0, 2.0, 3.0];
        let y = [1.0, f64::NAN, 9.0];
        let svg = line_plot("a < b", "x", "y", &[Series { name: "s", x: &x, y: &y }], Scale::Log, Scale::Log);
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
        assert!(svg.contains("a &lt; b") && svg.contains("M"));
        let map = heat_map("m", "x", "t", (0.0, 1.0), (0.0, 1.0), &[vec![-1.0, 1.0], vec![0.0, 0.5]]);
        assert_eq!(map.matches("<rect").count(), 1 + 1 + 4);
    }
}
