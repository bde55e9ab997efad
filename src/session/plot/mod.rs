//! Figures: `plotvol`, `trplot`, `trplot2`, `tranimate`, `plot_point`, `Plucker.plot`,
//! `q.plot()`. Each session draws into its current figure, written as an SVG file (see
//! [`svg`]) after every plot command; the path is printed the first time.

mod lines;
pub mod svg;
pub mod tripleangle;

use super::args::Args;
use super::objects::{homogeneous, interp_se3, lift2, m4};
use super::value::Value;
use super::{err, Session, R};
use nalgebra::{DMatrix, Matrix4};
use pose_runtime::plucker::Plucker;
use std::path::PathBuf;

/// A coordinate frame to draw.
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    /// The pose (a planar one lies in z = 0).
    pub t: Matrix4<f64>,
    /// The colour of each axis.
    pub colors: [String; 3],
    /// The label at the origin, drawn `{label}`.
    pub label: Option<String>,
    /// The subscript of the axis labels (`X1`, `Y1`).
    pub subscript: Option<String>,
    /// The length of the axes.
    pub length: f64,
    /// The axes' line thickness (`'thick'`), if not the default that follows their length.
    pub thick: Option<f64>,
    /// Whether the axis and frame labels are drawn.
    pub text: bool,
    /// Whether the axes end in arrowheads (`'noarrow'` turns them off).
    pub arrows: bool,
}

/// Something drawn in a figure.
#[derive(Clone, Debug, PartialEq)]
pub enum Item {
    /// A coordinate frame.
    Frame(Frame),
    /// A marked point with an optional label.
    Point {
        /// Where.
        p: [f64; 3],
        /// Its label.
        label: Option<String>,
        /// Its colour.
        color: String,
        /// Whether the marker is filled.
        solid: bool,
    },
    /// A line segment (a Plücker line clipped to the figure's volume).
    Segment {
        /// One end.
        a: [f64; 3],
        /// The other.
        b: [f64; 3],
        /// Its colour.
        color: String,
        /// An SVG dash pattern, if not solid.
        dash: Option<String>,
        /// Its width.
        width: f64,
    },
    /// A polyline through points (`plot`, `plot3`, `line`), with markers if styled so.
    Polyline {
        /// The points, in order.
        pts: Vec<[f64; 3]>,
        /// Its colour.
        color: String,
        /// An SVG dash pattern, if not solid.
        dash: Option<String>,
        /// Its width.
        width: f64,
        /// Whether the points are joined (a style of markers alone, `'ko'`, is not).
        joined: bool,
        /// The marker at each point, if any (MATLAB's `o + * . x s d ^ v`).
        marker: Option<char>,
    },
}

/// Text around the axes: `xlabel`, `ylabel`, `zlabel`, `title`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Labels {
    /// The x-axis label (default `X`).
    pub x: Option<String>,
    /// The y-axis label (default `Y`).
    pub y: Option<String>,
    /// The z-axis label (default `Z`).
    pub z: Option<String>,
    /// The title above the axes.
    pub title: Option<String>,
}

/// An animation: frames shown one after another.
#[derive(Clone, Debug, PartialEq)]
pub struct Animation {
    /// The frames, in order.
    pub frames: Vec<Frame>,
    /// Whether each frame stays once shown (`'retain'`).
    pub retain: bool,
    /// Frames a second.
    pub fps: f64,
}

/// One figure.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    /// Its number (the file is `figureN.svg`).
    pub id: usize,
    /// 3D (projected) or planar.
    pub three_d: bool,
    /// `[xmin xmax ymin ymax (zmin zmax)]` if `plotvol` set it.
    pub bounds: Option<Vec<f64>>,
    /// What it shows.
    pub items: Vec<Item>,
    /// Its animations.
    pub animations: Vec<Animation>,
    /// The 3D viewpoint, azimuth and elevation in degrees (MATLAB's default −37.5, 30).
    pub view: [f64; 2],
    /// The axis labels and title.
    pub labels: Labels,
    /// Whether the grid is drawn (`grid on/off`).
    pub grid: bool,
}

/// The figures of a session.
pub struct Plots {
    dir: PathBuf,
    figures: Vec<Figure>,
    current: Option<usize>,
    written: Vec<PathBuf>,
    /// `hold on`: `plot` and `plot3` add to the figure instead of replacing what it shows.
    hold: bool,
}

impl Plots {
    /// No figures yet; they will go into `dir`.
    pub fn new(dir: PathBuf) -> Plots {
        Plots {
            dir,
            figures: Vec::new(),
            current: None,
            written: Vec::new(),
            hold: false,
        }
    }

    /// The files written so far.
    pub fn written(&self) -> Vec<PathBuf> {
        self.written.clone()
    }

    /// `figure`: the next plot starts a new figure.
    pub fn new_figure(&mut self) {
        self.current = None;
    }

    /// `clf`: empties the current figure.
    pub fn clear(&mut self) {
        if let Some(i) = self.current {
            self.figures[i].items.clear();
            self.figures[i].animations.clear();
        }
    }

    fn start(&mut self, three_d: bool, bounds: Option<Vec<f64>>) -> usize {
        let id = self.figures.len() + 1;
        self.figures.push(Figure {
            id,
            three_d,
            bounds,
            items: Vec::new(),
            animations: Vec::new(),
            view: [-37.5, 30.0],
            labels: Labels::default(),
            grid: true,
        });
        self.current = Some(id - 1);
        id - 1
    }

    /// The current figure, started anew if there is none or it has the other dimension.
    fn figure(&mut self, three_d: bool) -> usize {
        match self.current {
            Some(i) if self.figures[i].three_d == three_d => i,
            _ => self.start(three_d, None),
        }
    }

    /// Writes figure `i`; the message to print if it is written for the first time.
    fn save(&mut self, i: usize) -> std::io::Result<Option<String>> {
        let f = &self.figures[i];
        std::fs::create_dir_all(&self.dir)?;
        let path = self.dir.join(format!("figure{}.svg", f.id));
        std::fs::write(&path, svg::render(f))?;
        if self.written.contains(&path) {
            return Ok(None);
        }
        self.written.push(path.clone());
        Ok(Some(format!("Figure {}: {}", f.id, path.display())))
    }
}

/// A MATLAB colour letter or name as an SVG colour.
pub fn color(spec: &str) -> Option<String> {
    Some(
        match spec {
            "r" | "red" => "#d00000",
            "g" | "green" => "#008000",
            "b" | "blue" => "#0030d0",
            "c" | "cyan" => "#00a0a0",
            "m" | "magenta" => "#b000b0",
            "y" | "yellow" => "#c0a000",
            "k" | "black" => "#000000",
            "w" | "white" => "#ffffff",
            s if s.starts_with('#') && (s.len() == 7 || s.len() == 4) => s,
            _ => return None,
        }
        .to_string(),
    )
}

/// A line style such as `'k:'`, `'r--'`, `'ko'`: colour, dash pattern, marker.
fn line_style(spec: &str) -> Option<(Option<String>, Option<String>, Option<char>)> {
    let mut rest = spec;
    let mut dash = None;
    for (pat, d) in [("--", "6,4"), ("-.", "6,3,1,3"), (":", "1.5,3"), ("-", "")] {
        if let Some(i) = rest.find(pat) {
            dash = (!d.is_empty()).then(|| d.to_string());
            rest = &rest[..i];
            let tail = &spec[i + pat.len()..];
            let mut s = rest.to_string();
            s.push_str(tail);
            return finish(&s, dash);
        }
    }
    return finish(rest, dash);

    fn finish(
        s: &str,
        dash: Option<String>,
    ) -> Option<(Option<String>, Option<String>, Option<char>)> {
        let mut col = None;
        let mut marker = None;
        for ch in s.chars() {
            if "rgbcmykw".contains(ch) && col.is_none() {
                col = color(&ch.to_string());
            } else if "o+*.xsd^v".contains(ch) && marker.is_none() {
                marker = Some(ch);
            } else {
                return None;
            }
        }
        Some((col, dash, marker))
    }
}

impl Plots {
    /// Writes a page into the plot directory under a fixed name (`tripleangle.html`, then
    /// `tripleangle2.html`, …): the path.
    fn write_page(&mut self, stem: &str, html: &str) -> std::io::Result<PathBuf> {
        std::fs::create_dir_all(&self.dir)?;
        let n = self
            .written
            .iter()
            .filter(|p| {
                p.file_name()
                    .and_then(|f| f.to_str())
                    .is_some_and(|f| f.starts_with(stem) && f.ends_with(".html"))
            })
            .count();
        let name = if n == 0 {
            format!("{stem}.html")
        } else {
            format!("{stem}{}.html", n + 1)
        };
        let path = self.dir.join(name);
        std::fs::write(&path, html)?;
        self.written.push(path.clone());
        Ok(path)
    }
}

/// Text as XML character data or an attribute value: the five markup characters escaped,
/// and every character XML 1.0 does not allow in a document (controls other than tab, line
/// feed and carriage return; U+FFFE, U+FFFF) replaced by U+FFFD, so a title of any bytes
/// leaves the figure well-formed.
///
/// ```
/// use pose::session::plot::xml_text;
/// assert_eq!(xml_text("a<b & \u{1}"), "a&lt;b &amp; \u{fffd}");
/// ```
pub fn xml_text(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            '\t' | '\n' | '\r' => out.push(c),
            c if (c as u32) < 0x20 || c == '\u{fffe}' || c == '\u{ffff}' => out.push('\u{fffd}'),
            c => out.push(c),
        }
    }
    out
}

/// The index page of a run's figures and pages (`pose run --html`): each SVG figure shown in
/// place, each page linked, by their names in the plot directory.
pub fn index_page(title: &str, files: &[PathBuf]) -> String {
    let esc = xml_text;
    let mut body = String::new();
    for f in files {
        let Some(name) = f.file_name().and_then(|n| n.to_str()) else {
            continue;
        };
        let n = esc(name);
        if name.ends_with(".svg") {
            body.push_str(&format!(
                "<figure><img src=\"{n}\" alt=\"{n}\"><figcaption><a href=\"{n}\">{n}</a></figcaption></figure>\n"
            ));
        } else {
            body.push_str(&format!("<p><a href=\"{n}\">{n}</a></p>\n"));
        }
    }
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{t}</title>\n<style>body {{ font-family: sans-serif; margin: 1em; }} figure {{ display: inline-block; margin: 1em; }} img {{ max-width: 560px; border: 1px solid #ccc; }}</style>\n</head>\n<body>\n<h1>{t}</h1>\n{body}</body>\n</html>\n",
        t = esc(title)
    )
}

/// The most frames one plot call draws (a pose array's `.plot`).
pub const MAX_FRAMES: usize = 1000;

impl Session {
    /// Writes `index.html` of the figures and pages written so far into the plot directory.
    pub fn write_index(&mut self, title: &str) -> std::io::Result<PathBuf> {
        let files = self.plots.written();
        let html = index_page(title, &files);
        std::fs::create_dir_all(&self.plots.dir)?;
        let path = self.plots.dir.join("index.html");
        std::fs::write(&path, html)?;
        Ok(path)
    }

    /// `tripleangle`, `tripleangle('eul')`, `tripleangle('rpy', 'xyz')`,
    /// `tripleangle('ZXZ')`, each optionally with the angles to open at (`[a b c]`, radians,
    /// or degrees with `'deg'`): writes the page of [`tripleangle`] and prints its path.
    pub(super) fn tripleangle(&mut self, a: Args, degrees: bool) -> R<Value> {
        let keys: Vec<String> = tripleangle::choices().into_iter().map(|c| c.key).collect();
        let mut key = "rpy".to_string();
        let mut angles = [0.0; 3];
        let mut i = 0;
        while i < a.len() {
            match a.val(i).clone() {
                Value::Str(s) => {
                    let l = s.to_ascii_lowercase();
                    // After 'rpy', 'zyx'/'xyz'/'yxz' is its order (as rpy2r takes it), not
                    // one of the twelve sequences.
                    if key == "rpy" && i > 0 && ["zyx", "xyz", "yxz"].contains(&l.as_str()) {
                        if l != "zyx" {
                            key = format!("rpy-{l}");
                        }
                    } else if let Some(k) = keys.iter().find(|k| k.eq_ignore_ascii_case(&s)) {
                        key = k.clone();
                    } else {
                        return a.fail(
                            i,
                            format!(
                                "tripleangle: unknown option '{s}' (argument {}): use 'rpy' (with 'zyx', 'xyz' or 'yxz'), 'eul', one of the twelve sequences such as 'ZXZ', angles [a b c] and 'deg'",
                                i + 1
                            ),
                        );
                    }
                }
                Value::Num(m) if m.len() == 3 => {
                    let k = if degrees {
                        1.0
                    } else {
                        180.0 / std::f64::consts::PI
                    };
                    for (j, v) in m.iter().enumerate() {
                        angles[j] = v * k;
                    }
                }
                v => {
                    return a.fail(
                        i,
                        format!(
                        "tripleangle: argument {} is a {}: give the angles as a 3-vector [a b c]",
                        i + 1,
                        v.type_name()
                    ),
                    )
                }
            }
            i += 1;
        }
        let html = tripleangle::page(&key, angles).or_else(|e| err(a.span_of(0), e))?;
        match self.plots.write_page("tripleangle", &html) {
            Ok(path) => {
                self.out
                    .push_str(&format!("tripleangle: {}\n", path.display()));
                Ok(Value::Nothing)
            }
            Err(e) => err(
                a.span_of(0),
                format!("tripleangle: could not write the page into the plot directory: {e}"),
            ),
        }
    }

    fn saved(&mut self, i: usize) -> R<Value> {
        match self.plots.save(i) {
            Ok(Some(msg)) => {
                self.out.push_str(&msg);
                self.out.push('\n');
                Ok(Value::Nothing)
            }
            Ok(None) => Ok(Value::Nothing),
            Err(e) => err(
                Default::default(),
                format!("could not write the figure: {e}"),
            ),
        }
    }

    /// `plotvol(bounds)`: a new figure with fixed axes (4 numbers: planar, 6: 3D).
    pub(super) fn plotvol(&mut self, b: Vec<f64>) -> R<Value> {
        let i = self.plots.start(b.len() == 6, Some(b));
        self.saved(i)
    }

    /// The pose given to `trplot`/`trplot2` as a 4×4 matrix, and whether it is planar.
    pub(super) fn frame_of(&mut self, a: &mut Args, two_d: bool) -> R<(DMatrix<f64>, bool)> {
        let (v, span) = a.shift().expect("checked non-empty");
        let m = match &v {
            Value::Num(m) => m.clone(),
            Value::Pose(p) => p.m().into(),
            Value::Quat(q) => {
                let r = pose_runtime::classic::q2r(&nalgebra::Vector4::from(*q));
                homogeneous(&super::objects::dm(&r)).into()
            }
            other => {
                return err(
                    span,
                    format!("{} draws a pose, not a {}", a.name, other.type_name()),
                )
            }
        };
        let bad = || {
            err(
                span,
                format!(
                    "{} needs {}, got {}x{}",
                    a.name,
                    if two_d {
                        "a 2x2 rotation or 3x3 transform"
                    } else {
                        "a 3x3 rotation or 4x4 transform"
                    },
                    m.nrows(),
                    m.ncols()
                ),
            )
        };
        if m.iter().any(|x| !x.is_finite()) {
            return err(
                span,
                format!("{}: the pose has a NaN or infinite entry", a.name),
            );
        }
        let planar = two_d
            || matches!(v, Value::Pose(ref p) if p.kind().dim() == 2 || p.kind() == super::value::PoseKind::SE2);
        let (t, planar) = match (planar, m.shape()) {
            (true, (2, 2)) => (lift2(&homogeneous(&m)), true),
            (true, (3, 3)) => (lift2(&m), true),
            (false, (3, 3)) => (homogeneous(&m), false),
            (false, (4, 4)) => (m.into_matrix(), false),
            _ => return bad(),
        };
        check_pose(&t).or_else(|e| err(span, format!("{}: {e}", a.name)))?;
        Ok((t, planar))
    }

    fn frame_style(&self, a: &mut Args, default_len: f64) -> R<Frame> {
        let label = a.opt_str("frame")?;
        let framelabel = a.opt_str("framelabel")?;
        let col = match a.opt_str("color")? {
            Some(c) => Some(color(&c).ok_or_else(|| super::Error {
                line: a.span.line,
                col: a.span.col,
                message: format!(
                    "{}: unknown colour '{c}' (use r g b c m y k w or #rrggbb)",
                    a.name
                ),
            })?),
            None => None,
        };
        let length = a.opt_num("length")?.unwrap_or(default_len);
        if !(length > 0.0 && length.is_finite()) {
            return err(a.span, format!("{}: 'length' must be positive", a.name));
        }
        let rgb = a.flag("rgb");
        let notext = a.flag("notext");
        a.flag("arrow");
        let noarrow = a.flag("noarrow");
        // Stereo viewing (red/cyan glasses) has no meaning in an SVG: accepted, drawn plain.
        a.flag("3d");
        a.flag("anaglyph");
        let thick = a.opt_num("thick")?;
        if thick.is_some_and(|t| !(t > 0.0 && t < 100.0)) {
            return err(
                a.span,
                format!("{}: 'thick' must be between 0 and 100", a.name),
            );
        }
        let c = col.unwrap_or_else(|| "#0030d0".into());
        Ok(Frame {
            t: Matrix4::identity(),
            colors: if rgb {
                ["#d00000".into(), "#008000".into(), "#0030d0".into()]
            } else {
                [c.clone(), c.clone(), c]
            },
            label: framelabel.clone().or(label.clone()),
            subscript: label,
            length,
            thick,
            text: !notext,
            arrows: !noarrow,
        })
    }

    /// `trplot(T, …)` / `trplot2(T, …)` / `obj.plot(…)`: draws a frame.
    pub(super) fn plot_frame(&mut self, m: DMatrix<f64>, two_d: bool, mut a: Args) -> R<Value> {
        let mut f = self.frame_style(&mut a, 1.0)?;
        a.count(&[0])?;
        f.t = m4(&m);
        let i = self.plots.figure(!two_d);
        self.plots.figures[i].items.push(Item::Frame(f));
        self.saved(i)
    }

    /// The frames of many poses in one figure (a pose array's `.plot`), each with the same
    /// style; at most [`MAX_FRAMES`] (a figure of more is unreadable, and its SVG huge).
    pub(super) fn plot_frames(&mut self, ms: Vec<DMatrix<f64>>, mut a: Args) -> R<Value> {
        if ms.len() > MAX_FRAMES {
            return err(
                a.span,
                format!(
                    "{} frames are too many to plot (at most {MAX_FRAMES}): plot part of the array, R(1:100:end).plot()",
                    ms.len()
                ),
            );
        }
        let f = self.frame_style(&mut a, 1.0)?;
        a.count(&[0])?;
        let i = self.plots.figure(true);
        for m in ms {
            let mut g = f.clone();
            g.t = m4(&m);
            self.plots.figures[i].items.push(Item::Frame(g));
        }
        self.saved(i)
    }

    /// `plot_point(p, 'label', 'P', 'solid', 'ko')`.
    pub(super) fn plot_point(&mut self, mut a: Args) -> R<Value> {
        let Some((v, span)) = a.shift() else {
            return err(
                a.span,
                "plot_point needs points: plot_point(p, 'label', 'P')",
            );
        };
        let Value::Num(p) = v else {
            return err(
                span,
                format!("plot_point takes points, not a {}", v.type_name()),
            );
        };
        let p = if p.nrows() == 1 && (p.ncols() == 2 || p.ncols() == 3) {
            p.transpose()
        } else {
            p.into_matrix()
        };
        if p.nrows() != 2 && p.nrows() != 3 {
            return err(
                span,
                format!(
                    "plot_point needs 2- or 3-vector columns, got {}x{}",
                    p.nrows(),
                    p.ncols()
                ),
            );
        }
        let label = a.opt_str("label")?;
        let solid = a.flag("solid");
        let mut col = "#000000".to_string();
        if let Some(s) = a.take_str() {
            match line_style(&s) {
                Some((c, _, _)) => col = c.unwrap_or(col),
                None => {
                    return err(
                        a.span,
                        format!(
                            "plot_point: '{s}' is neither an option nor a marker style like 'ko'"
                        ),
                    )
                }
            }
        }
        a.count(&[0])?;
        let three_d = p.nrows() == 3;
        let i = self.plots.figure(three_d);
        for j in 0..p.ncols() {
            let q = [p[(0, j)], p[(1, j)], if three_d { p[(2, j)] } else { 0.0 }];
            self.plots.figures[i].items.push(Item::Point {
                p: q,
                label: label.clone(),
                color: col.clone(),
                solid,
            });
        }
        self.saved(i)
    }

    /// `L.plot('k:', 'LineWidth', 2)`: the line, clipped to the figure's volume.
    pub(super) fn plot_line(&mut self, l: Plucker, mut a: Args) -> R<Value> {
        let width = a.opt_num("LineWidth")?.unwrap_or(1.0);
        let mut col = "#0030d0".to_string();
        let mut dash = None;
        if let Some(c) = a.opt_str("color")? {
            col = color(&c).ok_or_else(|| super::Error {
                line: a.span.line,
                col: a.span.col,
                message: format!("plot: unknown colour '{c}'"),
            })?;
        }
        if let Some(s) = a.take_str() {
            match line_style(&s) {
                Some((c, d, _)) => {
                    col = c.unwrap_or(col);
                    dash = d;
                }
                None => return err(a.span, format!("plot: '{s}' is not a line style like 'k:'")),
            }
        }
        a.count(&[0])?;
        let i = self.plots.figure(true);
        let b = svg::bounds(&self.plots.figures[i]);
        let Some((p, q)) = clip(&l, &b) else {
            return err(
                a.span,
                "plot: the line does not pass through the figure's volume",
            );
        };
        self.plots.figures[i].items.push(Item::Segment {
            a: p,
            b: q,
            color: col,
            dash,
            width,
        });
        self.saved(i)
    }

    /// `tranimate(T)`, `tranimate(T0, T1)`, `tranimate(@(θ) …, thetas, …)`.
    pub(super) fn tranimate(&mut self, mut a: Args, two_d: bool) -> R<Value> {
        let retain = a.flag("retain");
        let fps = a.opt_num("fps")?.unwrap_or(10.0);
        let nsteps = a.opt_num("nsteps")?.unwrap_or(50.0);
        if fps <= 0.0 || fps.is_nan() || !(1.0..=10_000.0).contains(&nsteps) {
            return err(
                a.span,
                "tranimate: 'fps' must be positive and 'nsteps' from 1 to 10000",
            );
        }
        let style = self.frame_style(&mut a, 1.0)?;
        let Some((first, span)) = a.shift() else {
            return err(
                a.span,
                "tranimate needs a pose, two poses, or a function and its arguments",
            );
        };
        let as_pose = |v: &Value, s| -> R<Matrix4<f64>> {
            let m = match v {
                Value::Num(m) => m.clone(),
                Value::Pose(p) => p.m().into(),
                Value::Quat(q) => (homogeneous(&super::objects::dm(&pose_runtime::classic::q2r(
                    &nalgebra::Vector4::from(*q),
                ))))
                .into(),
                o => return err(s, format!("tranimate: a {} is not a pose", o.type_name())),
            };
            let t = match m.shape() {
                (4, 4) if !two_d => m,
                (3, 3) if two_d => lift2(&m).into(),
                (3, 3) => homogeneous(&m).into(),
                (2, 2) => lift2(&homogeneous(&m)).into(),
                (r, c) => return err(s, format!("tranimate: a {r}x{c} matrix is not a pose")),
            };
            check_pose(&t).or_else(|e| err(s, format!("tranimate: {e}")))?;
            Ok(m4(&t))
        };
        let poses: Vec<Matrix4<f64>> = match first {
            Value::Func(f) => {
                let Some((Value::Num(th), _)) = a.shift() else {
                    return err(
                        span,
                        "tranimate(f, values): the values to call f with must follow f",
                    );
                };
                a.count(&[0])?;
                let mut out = Vec::with_capacity(th.len());
                for x in th.iter() {
                    let v = self.apply(&f, vec![(super::value::scalar(*x), span)], span)?;
                    out.push(as_pose(&v, span)?);
                }
                out
            }
            v => {
                let t1 = as_pose(&v, span)?;
                let (t0, t1) = match a.shift() {
                    Some((w, s)) => (t1, as_pose(&w, s)?),
                    None => (Matrix4::identity(), t1),
                };
                a.count(&[0])?;
                let n = nsteps as usize;
                (0..n)
                    .map(|k| {
                        interp_se3(
                            &t0,
                            &t1,
                            if n == 1 {
                                1.0
                            } else {
                                k as f64 / (n - 1) as f64
                            },
                        )
                    })
                    .collect()
            }
        };
        if poses.is_empty() {
            return err(span, "tranimate: nothing to animate");
        }
        let frames = poses
            .into_iter()
            .map(|t| Frame { t, ..style.clone() })
            .collect();
        let i = self.plots.start(!two_d, None);
        self.plots.figures[i].animations.push(Animation {
            frames,
            retain,
            fps,
        });
        self.saved(i)
    }
}

/// Checks a 4×4 matrix is a rigid transform: a rotation block and the bottom row [0 0 0 1].
fn check_pose(t: &DMatrix<f64>) -> Result<(), String> {
    let r = t.view((0, 0), (3, 3)).transpose();
    pose_runtime::group::check_rotation(r.as_slice(), 3).map_err(|e| e.to_string())?;
    let dev = (0..4)
        .map(|j| (t[(3, j)] - if j == 3 { 1.0 } else { 0.0 }).abs())
        .fold(0.0, f64::max);
    if dev > pose_runtime::group::ORTHONORMAL_TOLERANCE || !t.iter().all(|x| x.is_finite()) {
        return Err(format!(
            "not a homogeneous transform: the bottom row is {dev:.3e} from [0 0 0 1]"
        ));
    }
    Ok(())
}

/// The part of a line inside an axis-aligned box (slab clipping).
fn clip(l: &Plucker, b: &[f64; 6]) -> Option<([f64; 3], [f64; 3])> {
    let p0 = nalgebra::Vector3::from(l.point());
    let w = nalgebra::Vector3::from(l.direction());
    let u = w / w.norm();
    let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
    for k in 0..3 {
        let (mn, mx) = (b[2 * k], b[2 * k + 1]);
        if u[k].abs() < 1e-12 {
            if p0[k] < mn || p0[k] > mx {
                return None;
            }
        } else {
            let (t1, t2) = ((mn - p0[k]) / u[k], (mx - p0[k]) / u[k]);
            lo = lo.max(t1.min(t2));
            hi = hi.min(t1.max(t2));
        }
    }
    (lo <= hi && lo.is_finite() && hi.is_finite()).then(|| {
        let a = p0 + u * lo;
        let b = p0 + u * hi;
        ([a[0], a[1], a[2]], [b[0], b[1], b[2]])
    })
}
