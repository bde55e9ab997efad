//! The kernel files pose-runtime is built from: every kernel of [`catalog::CATALOG`]
//! generated, formatted (prettyplease) and filed one module per group under [`DIR`], with a
//! `mod.rs` that re-exports them and holds `BY_NAME`. They are committed, so that
//! pose-runtime builds from nalgebra and its own sources alone, a reviewer sees every change
//! a simplifier or generator change makes to shipped code, and a test (pose-sym's
//! `committed_kernels`) regenerates them and fails on any difference. [`COMMAND`] rewrites
//! them.
//!
//! ```
//! let files = pose_sym::codegen::committed::kernel_files(&["SO2"]).unwrap();
//! let (name, so2) = &files[1];
//! assert_eq!(name, "so2.rs");
//! assert!(so2.starts_with("// @generated"));
//! assert!(so2.contains("pub fn so2_compose<T: crate::Real>(a: &[T; 2], b: &[T; 2]) -> [T; 2]"));
//! ```

use super::{catalog, emit, generate, generate_lanes, LANE_FUNCS};
use proc_macro2::TokenStream;
use quote::{format_ident, quote};

/// Where the files live, from the workspace's root.
pub const DIR: &str = "pose-runtime/src/kernels";

/// The command, run at the workspace's root, that rewrites them.
pub const COMMAND: &str =
    "cargo run --release -p pose-sym --features codegen --example regenerate_kernels";

/// The scalar trait and the lane trait the kernels are generic over, as pose-runtime names
/// them.
const REAL: &str = "crate::Real";
const LANES: &str = "crate::lanes::Lanes";

/// Each group's module, in the order the files list them.
const MODULES: &[(&str, &str)] = &[
    ("SO2", "so2"),
    ("SE2", "se2"),
    ("SO3", "so3"),
    ("SE3", "se3"),
    ("UnitQuaternion", "unit_quaternion"),
    ("VQPose", "vq_pose"),
    ("UnitDualQuaternion", "unit_dual_quaternion"),
    ("Twist2", "twist2"),
    ("Twist3", "twist3"),
    ("Plucker", "plucker"),
];

/// The module a catalog group's kernels are filed in.
pub fn module_of(group: &str) -> Option<&'static str> {
    MODULES.iter().find(|(g, _)| *g == group).map(|(_, m)| *m)
}

/// Every group of the catalog, in the order of [`kernel_files`].
pub fn groups() -> Vec<&'static str> {
    MODULES.iter().map(|(g, _)| *g).collect()
}

/// One catalog kernel expanded: the scalar kernel and, where it has one, its lane form
/// (`NAME_lanes`); its adapter on flat `f64` buffers; and its row of `BY_NAME`.
struct Expanded {
    items: TokenStream,
    flat: TokenStream,
    row: TokenStream,
}

/// Expands one entry. Every kernel with no call but [`LANE_FUNCS`] and at most one branch
/// once its models' cases are selects ([`generate_lanes`]) is also emitted as `NAME_lanes`,
/// straight-line (the branch as selects), generic over the lane trait instead — the
/// operations a SIMD lane type has ([`emit::LANES`]), so a batch can run it on several
/// elements at once — and `#[inline(always)]`, so that it is compiled with the target
/// features of the batch loop it is called from (a kernel left out of line is compiled
/// without them).
fn expand(e: &catalog::Entry, real: &syn::Path, lanes: &syn::Path) -> syn::Result<Expanded> {
    let item: syn::ItemFn = syn::parse_str(e.spec)?;
    let k = generate(&item, real)?;
    let mut items = k.tokens.clone();
    if emit::calls(&k.body).iter().all(|f| LANE_FUNCS.contains(f)) {
        let mut lane_item = item.clone();
        lane_item.sig.ident = format_ident!("{}_lanes", k.name);
        lane_item.attrs.push(syn::parse_quote!(
            #[doc = " The same kernel over a lane type (straight-line arithmetic, a \
                     branch taken as selects of both arms), always inlined: a batch's \
                     loop compiled for wider vectors (AVX) must compile it too."]
        ));
        lane_item.attrs.push(syn::parse_quote!(#[inline(always)]));
        // Left out where more than one branch is left once the models' cases are selects
        // (Shepperd's four are).
        if let Some(lk) = generate_lanes(&lane_item, lanes, k.simplified)? {
            items.extend(lk.tokens);
        }
    }
    let name = format_ident!("{}", k.name);
    let flat = format_ident!("flat_{}", k.name);
    let lit = proc_macro2::Literal::usize_unsuffixed;
    let mut offset = 0usize;
    let mut args = Vec::new();
    for (_, kind) in &k.params {
        let n = kind.size();
        let (lo, hi) = (lit(offset), lit(offset + n));
        args.push(if kind.is_scalar() {
            quote! { x[#lo] }
        } else {
            let len = lit(n);
            quote! { &{ let mut a = [0.0f64; #len]; a.copy_from_slice(&x[#lo..#hi]); a } }
        });
        offset += n;
    }
    let (nin, nout) = (lit(offset), lit(k.ret.size()));
    let store = if k.parts.len() > 1 {
        let mut at = 0usize;
        let mut stmts = Vec::new();
        for (i, part) in k.parts.iter().enumerate() {
            let idx = syn::Index::from(i);
            let n = part.size();
            let (lo, hi) = (lit(at), lit(at + n));
            stmts.push(if part.is_scalar() {
                quote! { out[#lo] = r.#idx; }
            } else {
                quote! { out[#lo..#hi].copy_from_slice(&r.#idx); }
            });
            at += n;
        }
        quote! { #(#stmts)* }
    } else if k.ret.is_scalar() {
        quote! { out[0] = r; }
    } else {
        quote! { out.copy_from_slice(&r); }
    };
    let flat_fn = quote! {
        fn #flat(x: &[f64], out: &mut [f64]) -> bool {
            if x.len() != #nin || out.len() != #nout {
                return false;
            }
            let r = #name::<f64>(#(#args),*);
            #store
            true
        }
    };
    let n = k.name.clone();
    Ok(Expanded {
        items,
        flat: flat_fn,
        row: quote! { (#n, #nin, #nout, #flat as Flat) },
    })
}

/// The header every file opens with.
fn header() -> String {
    format!(
        "// @generated by pose-sym's kernel generator (pose_sym::codegen::committed) from the specs\n\
         // of pose-sym/src/codegen/catalog.rs. Do not edit: edit the catalog or the generator, then\n\
         // run `{COMMAND}`.\n"
    )
}

/// Formats a file's tokens after its header.
fn file(tokens: TokenStream) -> Result<String, String> {
    let f: syn::File = syn::parse2(tokens).map_err(|e| format!("generated code: {e}"))?;
    Ok(format!("{}{}", header(), prettyplease::unparse(&f)))
}

/// The files of the given groups ([`groups`] for all): `(file name, contents)`, `mod.rs`
/// first (the groups' modules, re-exported, and `BY_NAME`: each kernel by name on flat
/// `f64` buffers — its parameters' elements in order, its result's elements — so any kernel
/// can be run generically, what the C and JavaScript back ends are tested against), then
/// one file per group in the catalog's order.
pub fn kernel_files(groups: &[&str]) -> Result<Vec<(String, String)>, String> {
    let real: syn::Path = syn::parse_str(REAL).map_err(|e| e.to_string())?;
    let lanes: syn::Path = syn::parse_str(LANES).map_err(|e| e.to_string())?;
    if let Some(e) = catalog::CATALOG
        .iter()
        .find(|e| module_of(e.group).is_none())
    {
        return Err(format!(
            "catalog group `{}` has no module in committed::MODULES",
            e.group
        ));
    }
    let mut files = Vec::new();
    let (mut mods, mut flats, mut rows) = (Vec::new(), Vec::new(), Vec::new());
    for &(group, module) in MODULES.iter().filter(|(g, _)| groups.contains(g)) {
        let mut items = Vec::new();
        for (i, e) in catalog::CATALOG.iter().enumerate() {
            if e.group != group {
                continue;
            }
            let x = expand(e, &real, &lanes).map_err(|err| format!("{}: {err}", e.spec))?;
            items.push(x.items);
            flats.push((i, x.flat));
            rows.push((i, x.row));
        }
        let doc = format!(
            " The {group} kernels of the catalog, generated from their specs: each function's \
             documentation carries its formula and op count."
        );
        files.push((
            format!("{module}.rs"),
            // A block as a function's value is how the generator nests its lets, and a Jacobian
            // may not depend on its argument: quiet in a macro's expansion, not in a file.
            file(quote! { #![doc = #doc] #![allow(unused_braces, unused_variables)] #(#items)* })?,
        ));
        let m = format_ident!("{module}");
        mods.push(quote! {
            #[rustfmt::skip]
            mod #m;
            pub use #m::*;
        });
    }
    // The adapters and the table in the catalog's order.
    flats.sort_by_key(|(i, _)| *i);
    rows.sort_by_key(|(i, _)| *i);
    let (flats, rows): (Vec<_>, Vec<_>) = (
        flats.into_iter().map(|(_, f)| f).collect(),
        rows.into_iter().map(|(_, r)| r).collect(),
    );
    let lib = file(quote! {
        //! The generated kernels, one per (group, operation) of `pose_sym::codegen::catalog`,
        //! filed by group. Each function's documentation carries its formula and op count.
        #(#mods)*
        #(#flats)*
        /// A kernel on flat `f64` buffers: `f(x, out)` runs it on its parameters' elements laid
        /// out one after another into its result's elements (false if a length is wrong).
        pub type Flat = fn(&[f64], &mut [f64]) -> bool;
        /// Every kernel by name, in the catalog's order, with its input and output lengths.
        pub const BY_NAME: &[(&str, usize, usize, Flat)] = &[#(#rows),*];
    })?;
    files.insert(0, ("mod.rs".to_string(), lib));
    Ok(files)
}

/// Writes [`kernel_files`] of every group into `dir`, removing any other `.rs` file there;
/// the names of the files whose contents changed.
pub fn write_kernel_files(dir: &std::path::Path) -> Result<Vec<String>, String> {
    let files = kernel_files(&groups())?;
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let mut changed = Vec::new();
    for (name, text) in &files {
        let path = dir.join(name);
        if std::fs::read_to_string(&path).ok().as_deref() != Some(text.as_str()) {
            std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))?;
            changed.push(name.clone());
        }
    }
    for entry in std::fs::read_dir(dir).map_err(|e| format!("{}: {e}", dir.display()))? {
        let path = entry.map_err(|e| e.to_string())?.path();
        let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
        if name.ends_with(".rs") && !files.iter().any(|(f, _)| f == name) {
            std::fs::remove_file(&path).map_err(|e| format!("{}: {e}", path.display()))?;
            changed.push(name.to_string());
        }
    }
    Ok(changed)
}
