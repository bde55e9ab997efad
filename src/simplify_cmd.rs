//! `pose simplify` and `pose derive`.

use pose::session::{simplify_script, Simplified};
use pose_sym::assume::{parse_assumption, Assumptions};
use pose_sym::construct::Sequence;
use serde_json::json;
use std::process::ExitCode;
use std::time::Instant;

fn json_of(out: &Simplified, ms: f64) -> serde_json::Value {
    let rows = out
        .value
        .to_matrix()
        .map(|m| m.to_rows())
        .unwrap_or_default();
    let entries: Vec<Vec<String>> = rows
        .iter()
        .map(|r| r.iter().map(|e| e.to_string()).collect())
        .collect();
    json!({
        "name": out.name,
        "result": out.value.one_line(),
        "rows": rows.len(),
        "cols": rows.first().map_or(0, Vec::len),
        "entries": entries,
        "latex": out.value.latex(),
        "ops_before": out.report.ops_before,
        "ops_after": out.report.ops_after,
        "egraph_nodes": out.report.egraph_nodes,
        "limit_hit": out.report.limit_hit(),
        "limit": out.report.limit.as_ref().map(|l| l.to_string()),
        "work": out.report.work,
        "ms": ms,
    })
}

/// `pose simplify [--json] [--assume A]... 'SCRIPT'`.
pub fn simplify(args: &[String]) -> ExitCode {
    let mut json_out = false;
    let mut assumptions = Assumptions::new();
    let mut script: Option<&str> = None;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--json" => json_out = true,
            "--assume" => {
                let Some(text) = it.next() else {
                    eprintln!("Error: --assume needs an assumption such as 'p in (-pi/2, pi/2)'");
                    return ExitCode::from(2);
                };
                if let Err(e) = parse_assumption(text, &mut assumptions) {
                    eprintln!("Error: --assume: {e}");
                    return ExitCode::from(2);
                }
            }
            s if s.starts_with("--") => {
                eprintln!("Error: unknown option '{s}' (pose simplify takes --json and --assume)");
                return ExitCode::from(2);
            }
            s => {
                if script.is_some() {
                    eprintln!("Error: give the script as one argument (quote it)");
                    return ExitCode::from(2);
                }
                script = Some(s);
            }
        }
    }
    let Some(script) = script else {
        eprintln!(
            "Error: pose simplify needs a script, e.g. pose simplify 'rot2(theta)*rot2(theta)'"
        );
        return ExitCode::from(2);
    };
    let start = Instant::now();
    match simplify_script(script, assumptions) {
        Ok(out) if pose::session::limits::too_large(&out.value).is_some() => {
            let note = pose::session::limits::too_large(&out.value).unwrap_or_default();
            crate::report::error(json_out, 1, 1, &note)
        }
        Ok(out) => {
            let ms = start.elapsed().as_secs_f64() * 1e3;
            if json_out {
                println!("{}", json_of(&out, ms));
            } else {
                print!("{} =\n{}", out.name, out.value);
                if let Some(l) = &out.report.limit {
                    eprintln!("note: {l}; the result is the best form found");
                }
            }
            ExitCode::SUCCESS
        }
        Err(e) => crate::report::error(json_out, e.line, e.col, &e.message),
    }
}

/// `pose derive [SEQ]...`.
pub fn derive(args: &[String]) -> ExitCode {
    let seqs: Vec<Sequence> = if args.is_empty() {
        Sequence::ALL.to_vec()
    } else {
        let mut v = Vec::new();
        for a in args {
            match a.parse::<Sequence>() {
                Ok(s) => v.push(s),
                Err(e) => {
                    eprintln!("Error: {e}");
                    return ExitCode::from(2);
                }
            }
        }
        v
    };
    let mut ok = true;
    for s in seqs {
        let Some(x) = pose_sym::derive::derive(s) else {
            eprintln!("Error: no extraction formulas found for {s}");
            ok = false;
            continue;
        };
        println!(
            "{s}: R = R{}(theta1) R{}(theta2) R{}(theta3)",
            s.0[0].letter().to_ascii_lowercase(),
            s.0[1].letter().to_ascii_lowercase(),
            s.0[2].letter().to_ascii_lowercase()
        );
        for (i, f) in x.formulas.iter().enumerate() {
            let mark = if x.proven[i] { "proven" } else { "NOT proven" };
            println!("  theta{} = {f}    [{mark}]", i + 1);
        }
        println!("  exact for {}", x.assumptions.join(", "));
        println!("  singular where {} = 0", x.singular);
        ok &= x.proven.iter().all(|p| *p);
    }
    if ok {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}
