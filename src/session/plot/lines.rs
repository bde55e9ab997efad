//! MATLAB's own plotting: `plot`, `plot3`, `line`, and the figure's dressing — `hold`,
//! `axis`, `view`, `grid`, `xlabel`, `ylabel`, `zlabel`, `title` — so that a cube, a path or a
//! trajectory can be drawn as a reader of the book writes it.

use super::{color, line_style, Item};
use crate::session::args::Args;
use crate::session::value::Value;
use crate::session::{err, Session, R};

impl Session {
    /// `plot(x, y, 'r--')`, `plot3(x, y, z, 'ko', 'LineWidth', 2)`, `line(x, y, z)`:
    /// coordinates as vectors of equal length (a matrix's columns are separate lines).
    pub(in crate::session) fn plot_lines(&mut self, mut a: Args, name: &str) -> R<Value> {
        let width = a.opt_num("LineWidth")?.unwrap_or(1.0);
        if !(width > 0.0 && width <= 50.0) {
            return err(a.span, format!("{name}: 'LineWidth' must be from 0 to 50"));
        }
        let mut col = "#0030d0".to_string();
        let (mut dash, mut marker, mut joined) = (None, None, true);
        if let Some(c) = a.opt_str("color")? {
            col = color(&c).ok_or_else(|| crate::session::Error {
                line: a.span.line,
                col: a.span.col,
                message: format!("{name}: unknown colour '{c}'"),
            })?;
        }
        if let Some(s) = a.take_str() {
            match line_style(&s) {
                Some((c, d, m)) => {
                    col = c.unwrap_or(col);
                    dash = d;
                    marker = m;
                    // A marker alone ('ko') draws no line, as MATLAB's.
                    joined = m.is_none() || s.contains('-') || s.contains(':');
                }
                None => {
                    return err(
                        a.span,
                        format!("{name}: '{s}' is not a line style like 'r--' or 'ko'"),
                    )
                }
            }
        }
        let dims = if name == "plot" { 2 } else { 3 };
        let want = if name == "line" {
            [2, 3].as_slice()
        } else {
            &[dims][..]
        };
        if !want.contains(&a.len()) {
            return err(
                a.span,
                format!(
                    "{name} takes {} coordinate vectors, got {} arguments",
                    if name == "line" {
                        "2 or 3"
                    } else if dims == 2 {
                        "2"
                    } else {
                        "3"
                    },
                    a.len()
                ),
            );
        }
        let n = a.len();
        let mut coords = Vec::with_capacity(n);
        for i in 0..n {
            let m = a.mat(i)?;
            if m.iter().any(|x| !x.is_finite()) {
                return a.fail(i, format!("{name}: a coordinate is NaN or infinite"));
            }
            coords.push(m);
        }
        let shape = coords[0].shape();
        let vector = |s: (usize, usize)| s.0 == 1 || s.1 == 1;
        for (i, c) in coords.iter().enumerate() {
            let same = c.shape() == shape
                || (vector(c.shape()) && vector(shape) && c.len() == coords[0].len());
            if !same {
                return a.fail(
                    i,
                    format!(
                        "{name}: the coordinates must have one shape, got {}x{} and {}x{}",
                        shape.0,
                        shape.1,
                        c.nrows(),
                        c.ncols()
                    ),
                );
            }
        }
        // Each column of a matrix is a line; a vector is one line.
        let lines: Vec<Vec<[f64; 3]>> = if vector(shape) {
            vec![(0..coords[0].len())
                .map(|k| {
                    let z = if n == 3 { coords[2][k] } else { 0.0 };
                    [coords[0][k], coords[1][k], z]
                })
                .collect()]
        } else {
            (0..shape.1)
                .map(|j| {
                    (0..shape.0)
                        .map(|i| {
                            let z = if n == 3 { coords[2][(i, j)] } else { 0.0 };
                            [coords[0][(i, j)], coords[1][(i, j)], z]
                        })
                        .collect()
                })
                .collect()
        };
        let three_d = n == 3;
        let i = self.plots.figure(three_d);
        if name != "line" && !self.plots.hold {
            self.plots.figures[i].items.clear();
            self.plots.figures[i].animations.clear();
        }
        for pts in lines {
            self.plots.figures[i].items.push(Item::Polyline {
                pts,
                color: col.clone(),
                dash: dash.clone(),
                width,
                joined,
                marker,
            });
        }
        self.saved(i)
    }

    /// `axis([xmin xmax ymin ymax])` or with `zmin zmax`: the current figure's limits.
    pub(in crate::session) fn axis_limits(&mut self, a: &Args) -> R<Value> {
        a.count(&[1])?;
        let m = a.mat(0)?;
        let b: Vec<f64> = m.iter().copied().collect();
        if b.len() != 4 && b.len() != 6 {
            return a.fail(
                0,
                "axis takes [xmin xmax ymin ymax] or [xmin xmax ymin ymax zmin zmax]",
            );
        }
        if b.chunks(2)
            .any(|p| p[0] >= p[1] || !p[0].is_finite() || !p[1].is_finite())
        {
            return a.fail(0, "axis: each minimum must be below its maximum");
        }
        let three_d = b.len() == 6;
        let i = self.plots.figure(three_d);
        self.plots.figures[i].bounds = Some(b);
        self.saved(i)
    }

    /// `view(az, el)` in degrees, `view(3)` (MATLAB's default) or `view(2)` (from above).
    pub(in crate::session) fn view(&mut self, a: &Args) -> R<Value> {
        let v =
            match a.len() {
                1 => match a.num(0)? {
                    3.0 => [-37.5, 30.0],
                    2.0 => [0.0, 90.0],
                    _ => return a.fail(
                        0,
                        "view(2) looks from above, view(3) from MATLAB's default; or view(az, el)",
                    ),
                },
                2 => [a.num(0)?, a.num(1)?],
                _ => return err(a.span, "view takes (az, el) in degrees, or 2 or 3"),
            };
        if v.iter().any(|x| !x.is_finite()) {
            return err(a.span, "view: the angles must be finite");
        }
        let i = self.plots.figure(true);
        self.plots.figures[i].view = v;
        self.saved(i)
    }

    /// `xlabel('x')`, `ylabel`, `zlabel`, `title`.
    pub(in crate::session) fn label(&mut self, a: &Args, which: &str) -> R<Value> {
        a.arity(&[1])?;
        let Value::Str(t) = a.val(0) else {
            return a.fail(0, format!("{which} takes a string: {which}('text')"));
        };
        let three_d = self
            .plots
            .current
            .map(|i| self.plots.figures[i].three_d)
            .unwrap_or(which == "zlabel");
        let i = self.plots.figure(three_d);
        let l = &mut self.plots.figures[i].labels;
        let slot = match which {
            "xlabel" => &mut l.x,
            "ylabel" => &mut l.y,
            "zlabel" => &mut l.z,
            _ => &mut l.title,
        };
        *slot = Some(t.clone());
        self.saved(i)
    }

    /// The commands `hold on/off`, `grid on/off`, `axis equal/square/tight/on/off`.
    pub(in crate::session) fn figure_command(
        &mut self,
        name: &str,
        words: &[String],
    ) -> Result<(), String> {
        let word = match words {
            [] => None,
            [w] => Some(w.as_str()),
            _ => return Err(format!("{name} takes one word: {name} on")),
        };
        match (name, word) {
            ("hold", Some("on" | "all")) => self.plots.hold = true,
            ("hold", Some("off")) => self.plots.hold = false,
            ("hold", None) => self.plots.hold = !self.plots.hold,
            ("grid", Some(w @ ("on" | "off"))) => {
                if let Some(i) = self.plots.current {
                    self.plots.figures[i].grid = w == "on";
                }
            }
            ("grid", None) => {
                if let Some(i) = self.plots.current {
                    self.plots.figures[i].grid = !self.plots.figures[i].grid;
                }
            }
            // Figures are drawn with equal units on every axis already.
            ("axis", Some("equal" | "square" | "vis3d" | "on" | "image")) => {}
            ("axis", Some("tight" | "auto")) => {
                if let Some(i) = self.plots.current {
                    self.plots.figures[i].bounds = None;
                }
            }
            (_, Some(w)) => return Err(format!("{name}: unknown setting '{w}'")),
            (_, None) => return Err(format!("{name} needs a setting: {name} on")),
        }
        if let Some(i) = self.plots.current {
            self.saved(i).map_err(|e| e.message)?;
        }
        Ok(())
    }
}
