//! A figure as SVG: axes with ticks and a grid, frames as arrows coloured and labelled like
//! the chapter's Fig. 2.8 and 2.13 (`X1`, `Y1`, `{1}`), 3D seen from MATLAB's default view
//! (azimuth −37.5°, elevation 30°), animations as SMIL `<set>` steps.

use super::xml_text as esc;
use super::{Figure, Frame, Item};
use std::fmt::Write;

const W: f64 = 640.0;
const H: f64 = 520.0;
const MARGIN: f64 = 56.0;

/// The figure's volume `[xmin xmax ymin ymax zmin zmax]`: `plotvol`'s, or one that holds
/// everything drawn (whole units, with room around it).
pub fn bounds(f: &Figure) -> [f64; 6] {
    if let Some(b) = &f.bounds {
        return match b.len() {
            6 => [b[0], b[1], b[2], b[3], b[4], b[5]],
            _ => [b[0], b[1], b[2], b[3], -1.0, 1.0],
        };
    }
    let mut pts: Vec<[f64; 3]> = vec![[0.0; 3]];
    let frame_pts = |pts: &mut Vec<[f64; 3]>, fr: &Frame| {
        pts.push(origin(fr));
        for k in 0..3 {
            pts.push(tip(fr, k));
        }
    };
    for it in &f.items {
        match it {
            Item::Frame(fr) => frame_pts(&mut pts, fr),
            Item::Point { p, .. } => pts.push(*p),
            Item::Segment { a, b, .. } => {
                pts.push(*a);
                pts.push(*b);
            }
            Item::Polyline { pts: p, .. } => pts.extend(p.iter().copied()),
        }
    }
    for an in &f.animations {
        an.frames.iter().for_each(|fr| frame_pts(&mut pts, fr));
    }
    let mut b = [0.0; 6];
    for k in 0..3 {
        let lo = pts.iter().map(|p| p[k]).fold(f64::INFINITY, f64::min);
        let hi = pts.iter().map(|p| p[k]).fold(f64::NEG_INFINITY, f64::max);
        b[2 * k] = (lo - 0.5).floor();
        b[2 * k + 1] = (hi + 0.5).ceil();
    }
    if !f.three_d {
        b[4] = -1.0;
        b[5] = 1.0;
    }
    b
}

fn origin(fr: &Frame) -> [f64; 3] {
    [fr.t[(0, 3)], fr.t[(1, 3)], fr.t[(2, 3)]]
}

fn tip(fr: &Frame, k: usize) -> [f64; 3] {
    let o = origin(fr);
    [
        o[0] + fr.length * fr.t[(0, k)],
        o[1] + fr.length * fr.t[(1, k)],
        o[2] + fr.length * fr.t[(2, k)],
    ]
}

/// Maps world points to the page.
struct View {
    three_d: bool,
    az: f64,
    el: f64,
    scale: f64,
    u0: f64,
    v0: f64,
}

impl View {
    fn raw(&self, p: [f64; 3]) -> (f64, f64) {
        if !self.three_d {
            return (p[0], p[1]);
        }
        let (az, el) = (self.az, self.el);
        let u = az.cos() * p[0] + az.sin() * p[1];
        let v = -el.sin() * az.sin() * p[0] + el.sin() * az.cos() * p[1] + el.cos() * p[2];
        (u, v)
    }

    fn new(three_d: bool, b: &[f64; 6], view: [f64; 2]) -> View {
        let mut v = View {
            three_d,
            az: view[0].to_radians(),
            el: view[1].to_radians(),
            scale: 1.0,
            u0: 0.0,
            v0: 0.0,
        };
        let corners: Vec<(f64, f64)> = (0..8)
            .map(|k| v.raw([b[k & 1], b[2 + ((k >> 1) & 1)], b[4 + ((k >> 2) & 1)]]))
            .collect();
        let (umin, umax) = minmax(corners.iter().map(|c| c.0));
        let (vmin, vmax) = minmax(corners.iter().map(|c| c.1));
        let span = |lo: f64, hi: f64| (hi - lo).max(1e-9);
        v.scale =
            ((W - 2.0 * MARGIN) / span(umin, umax)).min((H - 2.0 * MARGIN) / span(vmin, vmax));
        v.u0 = W / 2.0 - v.scale * (umin + umax) / 2.0;
        v.v0 = H / 2.0 + v.scale * (vmin + vmax) / 2.0;
        v
    }

    fn page(&self, p: [f64; 3]) -> (f64, f64) {
        let (u, v) = self.raw(p);
        (self.u0 + self.scale * u, self.v0 - self.scale * v)
    }
}

fn minmax(it: impl Iterator<Item = f64>) -> (f64, f64) {
    it.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
        (a.min(x), b.max(x))
    })
}

fn marker_id(color: &str) -> String {
    format!("arrow-{}", color.trim_start_matches('#'))
}

/// Tick positions: whole units, thinned to at most about ten.
fn ticks(lo: f64, hi: f64) -> Vec<f64> {
    let span = hi - lo;
    let step = [1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0]
        .into_iter()
        .find(|s| span / s <= 10.0)
        .unwrap_or(span / 10.0);
    let step = if span <= 2.0 { 0.5 } else { step };
    let mut out = Vec::new();
    let mut t = (lo / step).ceil() * step;
    while t <= hi + 1e-9 {
        out.push(t);
        t += step;
    }
    out
}

fn num(x: f64) -> String {
    let s = format!("{x:.2}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".into()
    } else {
        s.to_string()
    }
}

fn axes(out: &mut String, v: &View, b: &[f64; 6], f: &Figure) {
    let three_d = f.three_d;
    let line = |out: &mut String, p: [f64; 3], q: [f64; 3], style: &str| {
        let (a, c) = (v.page(p), v.page(q));
        let _ = writeln!(
            out,
            r#"<line x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}" {style}/>"#,
            a.0, a.1, c.0, c.1
        );
    };
    let grid = if f.grid {
        r##"stroke="#e4e4e4" stroke-width="1""##
    } else {
        r##"stroke="none""##
    };
    let edge = r##"stroke="#808080" stroke-width="1""##;
    out.push_str("<g class=\"axes\">\n");
    let z0 = if three_d { b[4] } else { 0.0 };
    for x in ticks(b[0], b[1]) {
        line(out, [x, b[2], z0], [x, b[3], z0], grid);
    }
    for y in ticks(b[2], b[3]) {
        line(out, [b[0], y, z0], [b[1], y, z0], grid);
    }
    if three_d {
        for z in ticks(b[4], b[5]) {
            // The back walls: the camera looks from −x, −y.
            line(out, [b[0], b[3], z], [b[1], b[3], z], grid);
            line(out, [b[1], b[2], z], [b[1], b[3], z], grid);
        }
    }
    // The edges carrying the tick labels.
    line(out, [b[0], b[2], z0], [b[1], b[2], z0], edge);
    line(out, [b[0], b[2], z0], [b[0], b[3], z0], edge);
    if three_d {
        line(out, [b[0], b[3], b[4]], [b[0], b[3], b[5]], edge);
    }
    let label = |out: &mut String, p: [f64; 3], dx: f64, dy: f64, text: &str, anchor: &str| {
        let q = v.page(p);
        let _ = writeln!(
            out,
            r##"<text x="{:.2}" y="{:.2}" font-size="11" fill="#404040" text-anchor="{anchor}">{}</text>"##,
            q.0 + dx,
            q.1 + dy,
            esc(text)
        );
    };
    for x in ticks(b[0], b[1]) {
        label(out, [x, b[2], z0], 0.0, 16.0, &num(x), "middle");
    }
    for y in ticks(b[2], b[3]) {
        label(out, [b[0], y, z0], -8.0, 4.0, &num(y), "end");
    }
    if three_d {
        for z in ticks(b[4], b[5]) {
            label(out, [b[0], b[3], z], -8.0, 4.0, &num(z), "end");
        }
    }
    let mid = |lo: f64, hi: f64| (lo + hi) / 2.0;
    let l = &f.labels;
    let x = l.x.as_deref().unwrap_or("X");
    let y = l.y.as_deref().unwrap_or("Y");
    label(out, [mid(b[0], b[1]), b[2], z0], 0.0, 34.0, x, "middle");
    label(out, [b[0], mid(b[2], b[3]), z0], -30.0, 4.0, y, "end");
    if three_d {
        let z = l.z.as_deref().unwrap_or("Z");
        label(out, [b[0], b[3], mid(b[4], b[5])], -30.0, 4.0, z, "end");
    }
    if let Some(t) = &l.title {
        let _ = writeln!(
            out,
            r##"<text class="title" x="{:.2}" y="24" font-size="15" fill="#202020" text-anchor="middle">{}</text>"##,
            W / 2.0,
            esc(t)
        );
    }
    out.push_str("</g>\n");
}

fn frame(out: &mut String, v: &View, fr: &Frame, three_d: bool) {
    let o = origin(fr);
    let po = v.page(o);
    let n = if three_d { 3 } else { 2 };
    out.push_str("<g class=\"frame\">\n");
    for k in 0..n {
        let t = v.page(tip(fr, k));
        let c = &fr.colors[k];
        // Short axes get thin strokes, so their arrowheads (sized by the stroke) stay small.
        let px = ((t.0 - po.0).powi(2) + (t.1 - po.1).powi(2)).sqrt();
        let width = fr.thick.unwrap_or((px / 30.0).clamp(0.8, 2.0));
        let head = if fr.arrows {
            format!(r#" marker-end="url(#{})""#, marker_id(c))
        } else {
            String::new()
        };
        let _ = writeln!(
            out,
            r#"<line class="axis" x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}" stroke="{c}" stroke-width="{width:.2}"{head}/>"#,
            po.0, po.1, t.0, t.1,
        );
        if fr.text {
            let name = ["X", "Y", "Z"][k];
            let (dx, dy) = (t.0 - po.0, t.1 - po.1);
            let len = (dx * dx + dy * dy).sqrt().max(1e-9);
            let (lx, ly) = (t.0 + 12.0 * dx / len, t.1 + 12.0 * dy / len + 4.0);
            let sub = fr
                .subscript
                .as_deref()
                .map(|s| format!(r#"<tspan font-size="10" dy="3">{}</tspan>"#, esc(s)))
                .unwrap_or_default();
            let _ = writeln!(
                out,
                r#"<text class="axis-label" x="{lx:.2}" y="{ly:.2}" font-size="13" fill="{c}" text-anchor="middle">{name}{sub}</text>"#
            );
        }
    }
    if fr.text {
        if let Some(l) = &fr.label {
            // Opposite the axes, so the label does not sit on them.
            let mut d = (0.0, 0.0);
            for k in 0..n {
                let t = v.page(tip(fr, k));
                d.0 += t.0 - po.0;
                d.1 += t.1 - po.1;
            }
            let len = (d.0 * d.0 + d.1 * d.1).sqrt().max(1e-9);
            let (lx, ly) = (po.0 - 16.0 * d.0 / len, po.1 - 16.0 * d.1 / len + 4.0);
            let _ = writeln!(
                out,
                r#"<text class="frame-label" x="{lx:.2}" y="{ly:.2}" font-size="13" fill="{}" text-anchor="middle">{{{}}}</text>"#,
                fr.colors[0],
                esc(l)
            );
        }
    }
    out.push_str("</g>\n");
}

/// A `plot`/`plot3` line: a `<polyline>`, and its markers.
#[allow(clippy::too_many_arguments)]
fn polyline(
    out: &mut String,
    v: &View,
    pts: &[[f64; 3]],
    color: &str,
    dash: Option<&str>,
    width: f64,
    joined: bool,
    marker: Option<char>,
) {
    let page: Vec<(f64, f64)> = pts.iter().map(|p| v.page(*p)).collect();
    if joined && page.len() > 1 {
        let d: Vec<String> = page
            .iter()
            .map(|q| format!("{:.2},{:.2}", q.0, q.1))
            .collect();
        let dash = dash
            .map(|d| format!(r#" stroke-dasharray="{d}""#))
            .unwrap_or_default();
        let _ = writeln!(
            out,
            r#"<polyline class="plot" points="{}" fill="none" stroke="{color}" stroke-width="{width}"{dash}/>"#,
            d.join(" ")
        );
    }
    if let Some(m) = marker {
        for q in &page {
            let _ = match m {
                '.' => writeln!(
                    out,
                    r#"<circle class="marker" cx="{:.2}" cy="{:.2}" r="1.5" fill="{color}"/>"#,
                    q.0, q.1
                ),
                's' => writeln!(
                    out,
                    r#"<rect class="marker" x="{:.2}" y="{:.2}" width="7" height="7" fill="none" stroke="{color}"/>"#,
                    q.0 - 3.5,
                    q.1 - 3.5
                ),
                '+' | 'x' | '*' => writeln!(
                    out,
                    r#"<text class="marker" x="{:.2}" y="{:.2}" font-size="12" fill="{color}" text-anchor="middle">{m}</text>"#,
                    q.0,
                    q.1 + 4.0
                ),
                _ => writeln!(
                    out,
                    r#"<circle class="marker" cx="{:.2}" cy="{:.2}" r="3.5" fill="none" stroke="{color}"/>"#,
                    q.0, q.1
                ),
            };
        }
    }
}

/// The SVG text of a figure.
pub fn render(f: &Figure) -> String {
    let b = bounds(f);
    let v = View::new(f.three_d, &b, f.view);
    let mut colors: Vec<String> = Vec::new();
    let mut note = |c: &String| {
        if !colors.contains(c) {
            colors.push(c.clone());
        }
    };
    for it in &f.items {
        if let Item::Frame(fr) = it {
            fr.colors.iter().for_each(&mut note);
        }
    }
    for an in &f.animations {
        an.frames
            .iter()
            .for_each(|fr| fr.colors.iter().for_each(&mut note));
    }
    let mut out = String::new();
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" viewBox="0 0 {W} {H}" font-family="Helvetica, Arial, sans-serif">"#
    );
    let _ = writeln!(out, "<title>Figure {}</title>", f.id);
    out.push_str("<defs>\n");
    for c in &colors {
        let _ = writeln!(
            out,
            r#"<marker id="{}" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="7" markerHeight="7" orient="auto-start-reverse"><path d="M 0 0 L 10 5 L 0 10 z" fill="{c}"/></marker>"#,
            marker_id(c)
        );
    }
    out.push_str("</defs>\n");
    out.push_str(r#"<rect width="100%" height="100%" fill="white"/>"#);
    out.push('\n');
    axes(&mut out, &v, &b, f);
    for it in &f.items {
        match it {
            Item::Frame(fr) => frame(&mut out, &v, fr, f.three_d),
            Item::Point {
                p,
                label,
                color,
                solid,
            } => {
                let q = v.page(*p);
                let fill = if *solid { color.as_str() } else { "none" };
                let _ = writeln!(
                    out,
                    r#"<circle class="point" cx="{:.2}" cy="{:.2}" r="4" stroke="{color}" stroke-width="1.5" fill="{fill}"/>"#,
                    q.0, q.1
                );
                if let Some(l) = label {
                    let _ = writeln!(
                        out,
                        r#"<text class="point-label" x="{:.2}" y="{:.2}" font-size="13" fill="{color}">{}</text>"#,
                        q.0 + 7.0,
                        q.1 - 7.0,
                        esc(l)
                    );
                }
            }
            Item::Segment {
                a,
                b,
                color,
                dash,
                width,
            } => {
                let (p, q) = (v.page(*a), v.page(*b));
                let dash = dash
                    .as_ref()
                    .map(|d| format!(r#" stroke-dasharray="{d}""#))
                    .unwrap_or_default();
                let _ = writeln!(
                    out,
                    r#"<line class="line" x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}" stroke="{color}" stroke-width="{width}"{dash}/>"#,
                    p.0, p.1, q.0, q.1
                );
            }
            Item::Polyline {
                pts,
                color,
                dash,
                width,
                joined,
                marker,
            } => polyline(
                &mut out,
                &v,
                pts,
                color,
                dash.as_deref(),
                *width,
                *joined,
                *marker,
            ),
        }
    }
    for an in &f.animations {
        let dt = 1.0 / an.fps;
        let n = an.frames.len();
        let _ = writeln!(
            out,
            r#"<g class="animation" data-frames="{n}" data-retain="{}">"#,
            an.retain
        );
        // A static viewer (no SMIL) shows the final picture: the steps that stay — every step
        // with 'retain', else the last — are visible by default and hidden by the animation
        // until their time; the others are hidden by default and shown for their time only.
        for (i, fr) in an.frames.iter().enumerate() {
            let begin = i as f64 * dt;
            if an.retain || i + 1 == n {
                out.push_str(r#"<g class="step">"#);
                if i > 0 {
                    let _ = write!(
                        out,
                        r#"<set attributeName="visibility" to="hidden" begin="0s" end="{begin:.3}s"/>"#
                    );
                }
            } else {
                let _ = write!(
                    out,
                    r#"<g class="step" visibility="hidden"><set attributeName="visibility" to="visible" begin="{begin:.3}s" dur="{dt:.3}s"/>"#
                );
            }
            out.push('\n');
            frame(&mut out, &v, fr, f.three_d);
            out.push_str("</g>\n");
        }
        out.push_str("</g>\n");
    }
    out.push_str("</svg>\n");
    out
}
