//! One figure of each plot kind, rendered and checked as SVG: well formed, the axes drawn as
//! arrows in the frame's colours, the labels the chapter's figures carry (`X1`, `{1}`), the
//! animation's steps.

use pose::session::Session;
use std::path::PathBuf;

fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("pose-plots-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// Runs a script and returns the SVG text of each figure it wrote.
fn figures(name: &str, script: &str) -> Vec<String> {
    let d = dir(name);
    let mut s = Session::with_plot_dir(d.clone());
    s.run(script).unwrap_or_else(|e| panic!("{script}: {e}"));
    let out: Vec<String> = s
        .figures()
        .iter()
        .map(|p| std::fs::read_to_string(p).unwrap())
        .collect();
    let printed = s.take_output();
    for (k, _) in out.iter().enumerate() {
        assert!(
            printed.contains(&format!("Figure {}: ", k + 1)),
            "{printed}"
        );
    }
    let _ = std::fs::remove_dir_all(&d);
    out
}

/// Every element closed, in order: the SVG is well formed.
fn well_formed(svg: &str) {
    let mut stack: Vec<String> = Vec::new();
    let mut rest = svg;
    while let Some(i) = rest.find('<') {
        let j = rest[i..].find('>').expect("an unclosed tag") + i;
        let tag = &rest[i + 1..j];
        if let Some(name) = tag.strip_prefix('/') {
            assert_eq!(
                stack.pop().as_deref(),
                Some(name.trim()),
                "mismatched </{name}>"
            );
        } else if !tag.ends_with('/') && !tag.starts_with('?') && !tag.starts_with('!') {
            let name = tag.split_whitespace().next().unwrap().to_string();
            stack.push(name);
        }
        assert_eq!(
            tag.matches('"').count() % 2,
            0,
            "unbalanced quotes in <{tag}>"
        );
        rest = &rest[j + 1..];
    }
    assert!(stack.is_empty(), "unclosed {stack:?}");
    assert!(svg.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\""));
}

fn count(svg: &str, pat: &str) -> usize {
    svg.matches(pat).count()
}

#[test]
fn trplot2_and_plot_point_and_plotvol_draw_figure_2_8() {
    let f = figures(
        "2d",
        "plotvol([0 5 0 5]);\nT1 = transl2(1, 2) * trot2(30, 'deg');\n\
         trplot2(T1, 'frame', '1', 'color', 'b')\ntrplot2(transl2(2, 1), 'frame', '2', 'color', 'r');\n\
         plot_point([3 ; 2], 'label', 'P', 'solid', 'ko');",
    );
    assert_eq!(f.len(), 1, "plotvol starts the figure the others draw into");
    let svg = &f[0];
    well_formed(svg);
    assert_eq!(count(svg, r#"class="frame""#), 2);
    assert_eq!(
        count(svg, r#"class="axis" "#),
        4,
        "two axes per planar frame"
    );
    assert_eq!(
        count(svg, "marker-end=\"url(#arrow-"),
        4,
        "every axis ends in an arrowhead"
    );
    assert!(
        svg.contains(r##"<marker id="arrow-0030d0""##)
            && svg.contains(r##"<marker id="arrow-d00000""##)
    );
    assert!(svg.contains(r#">X<tspan font-size="10" dy="3">1</tspan></text>"#));
    assert!(svg.contains(r#">Y<tspan font-size="10" dy="3">2</tspan></text>"#));
    assert!(svg.contains(">{1}</text>") && svg.contains(">{2}</text>"));
    assert_eq!(count(svg, r#"class="point""#), 1);
    assert!(
        svg.contains(r##"fill="#000000"/>"##),
        "'solid' fills the marker"
    );
    assert!(svg.contains(">P</text>"));
    // plotvol's axes: ticks 0 … 5 on both.
    assert_eq!(count(svg, r#"text-anchor="middle">5</text>"#), 1);
    assert_eq!(count(svg, r#"text-anchor="end">5</text>"#), 1);
}

#[test]
fn trplot_draws_three_axes_and_q_plot_a_quaternion() {
    let f = figures(
        "3d",
        "trplot(rotx(pi/2), 'frame', 'A', 'rgb', 'thick', 3)\nq = UnitQuaternion(rpy2tr(0.1, 0.2, 0.3));\nq.plot()",
    );
    assert_eq!(f.len(), 1);
    let svg = &f[0];
    well_formed(svg);
    assert_eq!(count(svg, r#"class="axis" "#), 6);
    for c in ["#d00000", "#008000", "#0030d0"] {
        assert!(
            svg.contains(&format!(r#"stroke="{c}""#)),
            "'rgb' colours the axes: {c}"
        );
    }
    assert!(svg.contains(r#">Z<tspan font-size="10" dy="3">A</tspan></text>"#));
    assert_eq!(
        count(svg, r#"stroke-width="3.00""#),
        3,
        "'thick' sets the axes' width"
    );
    assert!(svg.contains(">Z</text>"), "the figure's z axis is labelled");
}

#[test]
fn tranimate_animates_the_screw_and_the_line_is_drawn() {
    let f = figures(
        "anim",
        "X = transl(3, 4, -4);\nangles = [0:0.3:15];\ntw = Twist('R', [0 0 1], [2 3 2], 0.5);\n\
         tranimate( @(theta) tw.T(theta) * X, angles, ...\n    'length', 0.5, 'retain', 'rgb', 'notext');\n\
         L = tw.line;\nL.plot('k:', 'LineWidth', 2)\ntranimate(rotx(pi/2))",
    );
    assert_eq!(f.len(), 2, "each tranimate is a figure of its own");
    let svg = &f[0];
    well_formed(svg);
    assert!(svg.contains(r#"data-frames="51" data-retain="true""#));
    // 'retain' keeps every step: each is visible by default (what a static viewer shows) and
    // hidden by the animation until its time (the first is shown at once).
    assert_eq!(count(svg, "<g class=\"step\">"), 51);
    assert_eq!(count(svg, r#"to="hidden" begin="0s""#), 50);
    assert_eq!(count(svg, r#"visibility="hidden""#), 0);
    assert_eq!(count(svg, r#"class="axis-label""#), 0, "'notext'");
    assert_eq!(count(svg, r#"class="line""#), 1);
    assert!(svg.contains(r##"stroke="#000000" stroke-width="2" stroke-dasharray="1.5,3""##));
    let svg = &f[1];
    well_formed(svg);
    assert!(svg.contains(r#"data-frames="50" data-retain="false""#));
    // Only the last step stays: it alone is visible by default.
    assert_eq!(count(svg, "<g class=\"step\">"), 1);
    assert_eq!(count(svg, r#"<g class="step" visibility="hidden">"#), 49);
    assert_eq!(count(svg, r#"to="visible""#), 49);
}

#[test]
fn noarrow_drops_the_arrowheads() {
    let f = figures("noarrow", "trplot(eye(3), 'noarrow')");
    well_formed(&f[0]);
    assert_eq!(count(&f[0], r#"class="axis" "#), 3);
    assert_eq!(count(&f[0], "marker-end="), 0);
}

#[test]
fn plot_commands_reject_bad_input() {
    let mut s = Session::with_plot_dir(dir("bad"));
    for (line, want) in [
        ("trplot(ones(3))", "trplot"),
        (
            "trplot2(eye(4))",
            "trplot2 needs a 2x2 rotation or 3x3 transform, got 4x4",
        ),
        (
            "trplot(eye(3), 'color', 'purple')",
            "unknown colour 'purple'",
        ),
        ("trplot(eye(3), 'frame')", "option 'frame' needs a value"),
        (
            "trplot(eye(3), 'thick', -1)",
            "'thick' must be between 0 and 100",
        ),
        ("trplot(eye(3), 'width', 2)", "unknown option 'width'"),
        (
            "plotvol([1 0 0 1])",
            "each minimum must be below its maximum",
        ),
        ("plot_point([1 2 3 4])", "2- or 3-vector columns"),
        (
            "tranimate(@(t) rotx(t))",
            "the values to call f with must follow f",
        ),
    ] {
        let e = s.run(line).expect_err(line);
        assert!(e.message.contains(want), "{line}: {}", e.message);
    }
}

/// The points of every `<polyline class="plot">`, in page coordinates.
fn polylines(svg: &str) -> Vec<Vec<(f64, f64)>> {
    svg.lines()
        .filter(|l| l.starts_with("<polyline class=\"plot\""))
        .map(|l| {
            let pts = l
                .split("points=\"")
                .nth(1)
                .unwrap()
                .split('"')
                .next()
                .unwrap();
            pts.split(' ')
                .map(|p| {
                    let (x, y) = p.split_once(',').unwrap();
                    (x.parse().unwrap(), y.parse().unwrap())
                })
                .collect()
        })
        .collect()
}

#[test]
fn plot3_line_hold_and_the_figures_dressing() {
    let svg = figures(
        "plot3",
        "plot3([0 1 2], [0 1 0], [0 0 1], 'r--')\nhold on\nline([0 0], [0 2], [0 0])\nplot3([0 1], [0 0], [1 1], 'ko')\nxlabel('east'); ylabel('north'); zlabel('up'); title('path')\ngrid off\nview(0, 90)\naxis([-1 3 -1 3 -1 2])",
    );
    assert_eq!(svg.len(), 1);
    let f = &svg[0];
    well_formed(f);
    let lines = polylines(f);
    // The dashed red path and the line; the marker-only plot draws no polyline.
    assert_eq!(lines.len(), 2, "{f}");
    assert!(f.contains("stroke=\"#d00000\"") && f.contains("stroke-dasharray"));
    assert_eq!(f.matches("class=\"marker\"").count(), 2);
    for t in [">east<", ">north<", ">up<", "class=\"title\""] {
        assert!(f.contains(t), "{t}");
    }
    assert!(!f.contains("#e4e4e4"), "grid off");
    // Seen from above (view(0, 90)), x runs right and y up the page: the path's first
    // segment (0,0) → (1,1) goes right and up, its second (1,1) → (2,0) right and down.
    let p = &lines[0];
    assert!(p[1].0 > p[0].0 && p[1].1 < p[0].1, "{p:?}");
    assert!(p[2].0 > p[1].0 && p[2].1 > p[1].1, "{p:?}");
    // Equal scale: one unit of x is one unit of y on the page.
    let (dx, dy) = (p[1].0 - p[0].0, p[0].1 - p[1].1);
    assert!((dx - dy).abs() < 0.05, "{dx} vs {dy}");
}

#[test]
fn without_hold_plot_replaces_the_figure() {
    let svg = figures(
        "replace",
        "plot([0 1], [0 1])\nplot([0 2], [1 0], 'g')\nline([0 1], [1 1])",
    );
    let lines = polylines(&svg[0]);
    assert_eq!(lines.len(), 2, "the first plot was replaced, line adds");
    // Columns of a matrix are separate lines.
    let svg = figures("columns", "X = [0 0; 1 1]; Y = [0 1; 0 1]; plot(X, Y)");
    assert_eq!(polylines(&svg[0]).len(), 2);
    let mut s = Session::with_plot_dir(dir("bad"));
    for (src, want) in [
        ("plot3([0 1], [0 1])", "takes 3 coordinate vectors"),
        ("plot([0 1], [0 1 2])", "one shape"),
        ("plot([0 1], [0 1], 'q')", "not a line style"),
        ("axis([1 0 0 1])", "below its maximum"),
        ("view(1)", "view(2)"),
        (
            "syms t\nplot3([0 t], [0 1], [0 1])",
            "substitute values first",
        ),
    ] {
        let e = s.run(src).unwrap_err();
        assert!(e.message.contains(want), "{src}: {e}");
    }
}

/// The frame colours of 'rgb' (the x, y and z axes).
const FRAME_COLOURS: [[i32; 3]; 3] = [[0xd0, 0, 0], [0, 0x80, 0], [0, 0x30, 0xd0]];

/// Renders an SVG with librsvg's `rsvg-convert` (a static renderer: no SMIL animation) and
/// counts the pixels close to each frame colour. `None` where rsvg-convert is absent.
fn rendered_colours(name: &str, svg: &str) -> Option<[usize; 3]> {
    let d = dir(name);
    std::fs::create_dir_all(&d).unwrap();
    let (src, png) = (d.join("f.svg"), d.join("f.png"));
    std::fs::write(&src, svg).unwrap();
    let run = std::process::Command::new("rsvg-convert")
        .arg("-o")
        .arg(&png)
        .arg(&src)
        .output();
    let Ok(out) = run else {
        eprintln!("skipped: rsvg-convert (Debian's librsvg2-bin) is not installed");
        return None;
    };
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let decoder = png::Decoder::new(std::fs::File::open(&png).unwrap());
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    let channels = info.color_type.samples();
    assert!(channels >= 3, "{:?}", info.color_type);
    let mut counts = [0usize; 3];
    for px in buf[..info.buffer_size()].chunks(channels) {
        if channels == 4 && px[3] < 128 {
            continue;
        }
        for (k, c) in FRAME_COLOURS.iter().enumerate() {
            if (0..3).all(|i| (px[i] as i32 - c[i]).abs() < 40) {
                counts[k] += 1;
            }
        }
    }
    let _ = std::fs::remove_dir_all(&d);
    Some(counts)
}

#[test]
fn a_static_renderer_shows_the_animations_final_picture() {
    // The chapter tour's screw motion ('retain', 'rgb'): every step's frame is drawn.
    let f = figures(
        "static",
        "X = transl(3, 4, -4);\nangles = [0:0.3:15];\ntw = Twist('R', [0 0 1], [2 3 2], 0.5);\n\
         tranimate( @(theta) tw.T(theta) * X, angles, ...\n    'length', 0.5, 'retain', 'rgb', 'notext');\n\
         tranimate(rotx(pi/2), 'rgb')",
    );
    let Some([r, g, b]) = rendered_colours("static-retain", &f[0]) else {
        return;
    };
    // 51 frames of three short axes each: many pixels of each colour.
    assert!(
        r > 300 && g > 300 && b > 300,
        "red {r}, green {g}, blue {b}"
    );
    // Without 'retain' the final picture is the last step alone: one frame's axes.
    let [r1, g1, b1] = rendered_colours("static-last", &f[1]).unwrap();
    assert!(
        r1 > 50 && g1 > 50 && b1 > 50,
        "red {r1}, green {g1}, blue {b1}"
    );
    assert!(r1 < r && g1 < g && b1 < b);
}

#[test]
fn a_pose_array_plots_every_frame_in_one_figure() {
    let f = figures(
        "array",
        "T = SE3.rpy([0 0 0; 0.5 0.2 0.1; 1 0.4 0.2]) * SE3(1, 0, 0);\nT.plot('frame', 'B')",
    );
    assert_eq!(f.len(), 1);
    well_formed(&f[0]);
    // Three frames of three axes, each labelled.
    assert_eq!(count(&f[0], r#"class="axis" "#), 9);
    assert_eq!(count(&f[0], r#"<tspan font-size="10" dy="3">B</tspan>"#), 9);
    let mut s = Session::with_plot_dir(dir("array-many"));
    let e = s
        .run("R = SO3.Rx(linspace(0, 1, 2000)); R.plot()")
        .unwrap_err();
    assert!(
        e.message
            .contains("2000 frames are too many to plot (at most 1000)"),
        "{e}"
    );
}
