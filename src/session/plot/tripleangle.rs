//! `tripleangle` (Fig. 2.14, Exercise 13): one self-contained HTML page — no network, no
//! CDN — with three angle sliders, the choice of three-angle convention, the rotated frame
//! drawn in 3D beside the fixed one (drag to orbit), the rotation matrix and the unit
//! quaternion shown live, and a mark when the angles are on the sequence's singular set.
//!
//! Its arithmetic is the kernel catalog printed as JavaScript (`pose_sym::codegen::foreign`)
//! and the singular sets are those `pose derive` proves, printed the same way: nothing here
//! writes a formula again. The page reads `?seq=rpy&a1=…&a2=…&a3=…` (degrees) from its
//! address, so a browser can be driven without clicking.

use super::xml_text as escape;
use pose_sym::codegen::catalog::CATALOG;
use pose_sym::codegen::foreign::{js_expression_function, js_source};
use pose_sym::codegen::generate_str;
use pose_sym::construct::Sequence;

/// One choice of the convention menu.
pub struct Choice {
    /// The value the page and the session take (`rpy`, `rpy-xyz`, `eul`, `XYZ`, …).
    pub key: String,
    /// What the menu shows.
    pub label: String,
    /// The catalog kernel from the three angles to the matrix.
    kernel: String,
    /// The angles' names, in slider order.
    names: [&'static str; 3],
    /// The sequence whose singular set applies (the middle angle is the second slider).
    sequence: Sequence,
}

/// The choices: roll-pitch-yaw in the Toolbox's three orders, Euler ZYZ, and the twelve
/// sequences of Sect. 2.2.1.2.
pub fn choices() -> Vec<Choice> {
    let rpy = ["roll", "pitch", "yaw"];
    let mut v = Vec::new();
    for (key, order, seq) in [
        ("rpy", "zyx", "ZYX"),
        ("rpy-xyz", "xyz", "XYZ"),
        ("rpy-yxz", "yxz", "YXZ"),
    ] {
        v.push(Choice {
            key: key.into(),
            label: format!("roll-pitch-yaw, '{order}' (rpy2r(r, p, y, '{order}'))"),
            kernel: format!("so3_from_rpy_{order}"),
            names: rpy,
            sequence: seq.parse().expect("a sequence"),
        });
    }
    v.push(Choice {
        key: "eul".into(),
        label: "Euler ZYZ (eul2r(phi, theta, psi))".into(),
        kernel: "so3_from_eul".into(),
        names: ["phi", "theta", "psi"],
        sequence: "ZYZ".parse().expect("a sequence"),
    });
    for s in Sequence::ALL {
        let name = s.to_string();
        v.push(Choice {
            key: name.clone(),
            label: format!("{name} (seq2r(a, b, c, '{name}'))"),
            kernel: format!("so3_from_seq_{}", name.to_ascii_lowercase()),
            names: ["theta1", "theta2", "theta3"],
            sequence: s,
        });
    }
    v
}

/// The JavaScript of one catalog kernel, as a plain function of the page's script.
fn kernel_js(name: &str) -> Result<String, String> {
    let e = CATALOG
        .iter()
        .find(|e| e.spec.contains(&format!("fn {name}(")))
        .ok_or_else(|| format!("no catalog kernel {name}"))?;
    let k = generate_str(e.spec).map_err(|e| e.to_string())?;
    Ok(js_source(&k)?.replacen("export function", "function", 1))
}

/// The page, opening on `initial` with the angles `deg` (degrees).
pub fn page(initial: &str, deg: [f64; 3]) -> Result<String, String> {
    let cs = choices();
    let mut script = String::new();
    let mut table = Vec::new();
    let mut options = String::new();
    for (i, c) in cs.iter().enumerate() {
        let x = pose_sym::derive::derive(c.sequence)
            .ok_or_else(|| format!("no extraction derived for {}", c.sequence))?;
        let fname = format!("singular_{i}");
        script.push_str(&js_expression_function(
            &fname,
            &["theta2"],
            std::slice::from_ref(&x.singular),
        ));
        let shown = x
            .singular
            .to_string()
            .replace("theta2", c.names[1])
            .replace("theta1", c.names[0])
            .replace("theta3", c.names[2]);
        table.push(format!(
            "{{key: \"{}\", kernel: {}, names: [\"{}\", \"{}\", \"{}\"], singular: {fname}, text: \"{} = 0\"}}",
            c.key, c.kernel, c.names[0], c.names[1], c.names[2], shown
        ));
        let sel = if c.key == initial { " selected" } else { "" };
        options.push_str(&format!(
            "<option value=\"{}\"{sel}>{}</option>",
            escape(&c.key),
            escape(&c.label)
        ));
    }
    let mut kernels: Vec<String> = cs.iter().map(|c| c.kernel.clone()).collect();
    kernels.push("quat_from_matrix".into());
    kernels.dedup();
    for k in &kernels {
        script.push_str(&kernel_js(k)?);
    }
    let table = table.join(",\n  ");
    let sliders: String = (1..=3)
        .map(|i| {
            format!(
                "<div class=\"row\"><label id=\"n{i}\" for=\"a{i}\"></label><input type=\"range\" id=\"a{i}\" min=\"-180\" max=\"180\" step=\"0.1\" value=\"{v}\"><span id=\"v{i}\"></span></div>",
                v = deg[i - 1]
            )
        })
        .collect();
    Ok(format!(
        r##"<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>tripleangle</title>
<style>
body {{ font-family: sans-serif; margin: 1em; color: #222; }}
.row {{ margin: 0.3em 0; }}
.row label {{ display: inline-block; width: 4.5em; }}
.row input {{ width: 22em; vertical-align: middle; }}
.row span {{ display: inline-block; width: 5em; text-align: right; font-family: monospace; }}
#view {{ border: 1px solid #ccc; cursor: grab; }}
pre {{ font-size: 1.05em; }}
#singular {{ padding: 0.3em 0.6em; font-weight: bold; }}
#singular[data-singular="true"] {{ background: #d00000; color: white; }}
#singular[data-singular="false"] {{ color: #888; font-weight: normal; }}
.cols {{ display: flex; gap: 2em; align-items: flex-start; }}
</style>
</head>
<body>
<h1>tripleangle</h1>
<div class="row"><label for="seq">angles</label><select id="seq">{options}</select></div>
{sliders}
<div class="cols">
<canvas id="view" width="460" height="420"></canvas>
<div>
<div>R =</div><pre id="matrix"></pre>
<div>q =</div><pre id="quat"></pre>
<div id="singular"></div>
</div>
</div>
<script>
"use strict";
{script}
const CHOICES = [{table}];
const deg = Math.PI / 180;
let az = -37.5 * deg, el = 30 * deg;
function choice() {{
  const k = document.getElementById("seq").value;
  return CHOICES.find(c => c.key === k) || CHOICES[0];
}}
function angles() {{
  return [1, 2, 3].map(i => Number(document.getElementById("a" + i).value));
}}
function fmt(x) {{
  const s = x.toFixed(4);
  return (s === "-0.0000" ? "0.0000" : s).padStart(9);
}}
function project(p) {{
  // Orthographic view from azimuth az, elevation el (as MATLAB's view), z up.
  const x = p[0] * Math.cos(az) + p[1] * Math.sin(az);
  const y = -p[0] * Math.sin(az) + p[1] * Math.cos(az);
  const u = x, v = p[2] * Math.cos(el) - y * Math.sin(el);
  return [230 + 150 * u, 210 - 150 * v];
}}
function draw(R) {{
  const c = document.getElementById("view").getContext("2d");
  c.clearRect(0, 0, 460, 420);
  const o = project([0, 0, 0]);
  const axis = (d, colour, label, dashed) => {{
    const e = project(d);
    c.strokeStyle = colour; c.fillStyle = colour; c.lineWidth = dashed ? 1 : 3;
    c.setLineDash(dashed ? [4, 4] : []);
    c.beginPath(); c.moveTo(o[0], o[1]); c.lineTo(e[0], e[1]); c.stroke();
    c.font = "14px sans-serif"; c.fillText(label, e[0] + 4, e[1] - 4);
  }};
  const names = ["X", "Y", "Z"];
  for (let j = 0; j < 3; j++) {{
    const d = [0, 0, 0]; d[j] = 1.1;
    axis(d, "#888888", names[j] + "0", true);
  }}
  const colours = ["#d00000", "#008000", "#0030d0"];
  for (let j = 0; j < 3; j++) {{
    axis([R[j], R[3 + j], R[6 + j]], colours[j], names[j], false);
  }}
}}
function update() {{
  const ch = choice();
  const a = angles();
  for (let i = 0; i < 3; i++) {{
    document.getElementById("n" + (i + 1)).textContent = ch.names[i];
    document.getElementById("v" + (i + 1)).textContent = a[i].toFixed(1) + "\u00b0";
  }}
  const R = ch.kernel(a.map(x => x * deg));
  const m = document.getElementById("matrix");
  m.textContent = [0, 1, 2].map(i => [0, 1, 2].map(j => fmt(R[3 * i + j])).join(" ")).join("\n");
  m.dataset.values = JSON.stringify(R);
  const q = quat_from_matrix(R);
  const qe = document.getElementById("quat");
  qe.textContent = q[0].toFixed(4) + " < " + q.slice(1).map(x => x.toFixed(4)).join(", ") + " >";
  qe.dataset.values = JSON.stringify(q);
  const s = document.getElementById("singular");
  const on = Math.abs(ch.singular(a[1] * deg)) < 1e-9;
  s.dataset.singular = String(on);
  s.textContent = on ? "singular: " + ch.text + " (gimbal lock)" : "not singular (singular where " + ch.text + ")";
  draw(R);
}}
const params = new URLSearchParams(location.search);
if (params.has("seq")) document.getElementById("seq").value = params.get("seq");
for (let i = 1; i <= 3; i++) {{
  if (params.has("a" + i)) document.getElementById("a" + i).value = params.get("a" + i);
  document.getElementById("a" + i).addEventListener("input", update);
}}
document.getElementById("seq").addEventListener("change", update);
const view = document.getElementById("view");
let drag = null;
view.addEventListener("mousedown", e => {{ drag = [e.clientX, e.clientY]; }});
window.addEventListener("mouseup", () => {{ drag = null; }});
window.addEventListener("mousemove", e => {{
  if (!drag) return;
  az -= (e.clientX - drag[0]) * 0.01;
  el = Math.max(-Math.PI / 2, Math.min(Math.PI / 2, el + (e.clientY - drag[1]) * 0.01));
  drag = [e.clientX, e.clientY];
  update();
}});
update();
</script>
</body>
</html>
"##
    ))
}
