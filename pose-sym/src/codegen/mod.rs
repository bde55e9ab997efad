//! The code generator behind `pose::kernel!`: a kernel spec in, specialised Rust out.
//!
//! A spec is a Rust function whose parameter and return types name symbolic kinds
//! ([`model::Kind`], with the array layouts documented there) and whose body is an expression
//! over them:
//!
//! ```
//! let spec = "pub fn so2_compose(a: SO2, b: SO2) -> SO2 { a * b }";
//! let k = pose_sym::codegen::generate_str(spec).unwrap();
//! assert_eq!(k.ops.total(), 6);
//! assert!(k.source().contains("pub fn so2_compose<T: ::pose::Real>(a: &[T; 2], b: &[T; 2]) -> [T; 2]"));
//! ```
//!
//! The body is evaluated over pose-sym; each output is both kept as defined (with the named
//! intermediates of the definition as temporaries) and simplified under the inputs' side
//! relations (unit quaternions, unit complex numbers); the variant with fewer operations after
//! common-subexpression elimination is emitted. Branches (Taylor forms near θ = 0, the
//! singular set of an angle extraction) become `if`/`else`. The result is one function,
//! generic over a scalar `T` implementing the runtime's `Real` trait, on plain arrays, with no
//! allocation; its doc comment carries the formula and the op count.
//!
//! A spec may return a tuple — a value and its Jacobians, `-> (SE3, Mat6, Mat6)` — from the
//! calls of [`jacobian`] (`compose_with_jacobians(a, b)`, `log_with_jacobian(a)`, …) or from
//! `with_jacobians(body, x, …)`, which differentiates any body with respect to its
//! parameters' tangents (`jacobian(body, x)`: the Jacobians alone).

pub mod catalog;
pub mod committed;
pub mod emit;
pub mod foreign;
mod form;
pub mod jacobian;
pub mod model;
pub mod names;
mod signature;
mod tokens;

use crate::construct::Sequence;
use crate::ops::OpCount;
use emit::Body;
use model::{Fresh, Kind, Value};
use proc_macro2::TokenStream;
use quote::{format_ident, quote, ToTokens};
use syn::spanned::Spanned;

/// A generated kernel.
#[derive(Clone, Debug)]
pub struct Kernel {
    /// The function name.
    pub name: String,
    /// Parameters and their kinds.
    pub params: Vec<(String, Kind)>,
    /// The return kind: the one result's, or for a tuple `Vec(n)` of all its entries.
    pub ret: Kind,
    /// The kinds of the result, in order: one, or a tuple's (a value and its Jacobians).
    pub parts: Vec<Kind>,
    /// The symbolic body that was emitted.
    pub body: Body,
    /// The definition as written (before simplification), for reference evaluation.
    pub definition: Body,
    /// Whether the simplified variant was chosen (otherwise the definition as written).
    pub simplified: bool,
    /// The op count of the emitted code (worst branch).
    pub ops: OpCount,
    /// The function's tokens.
    pub tokens: TokenStream,
}

impl Kernel {
    /// The expansion as formatted Rust source (prettyplease).
    pub fn source(&self) -> String {
        formatted(&self.tokens)
    }
}

/// Definitions whose inlined outputs have more distinct nodes than this are emitted as
/// defined, without trying the simplified variant.
const MAX_SIMPLIFY_NODES: usize = 400;

/// Definitions whose inlined outputs, written out without sharing, have more nodes than this
/// are emitted as defined too.
const MAX_SIMPLIFY_WRITTEN: usize = 20_000;

fn err<T>(span: proc_macro2::Span, msg: impl std::fmt::Display) -> syn::Result<T> {
    Err(syn::Error::new(span, msg))
}

fn kind_of(ty: &syn::Type) -> syn::Result<Kind> {
    if let syn::Type::Path(p) = ty {
        if let Some(id) = p.path.get_ident() {
            if let Some(k) = Kind::from_name(&id.to_string()) {
                return Ok(k);
            }
        }
    }
    err(
        ty.span(),
        format!(
            "unknown kind `{}`: use one of {}",
            ty.to_token_stream(),
            Kind::NAMES
        ),
    )
}

/// The kinds of a return type: one kind, or a tuple of kinds.
fn kinds_of(ty: &syn::Type) -> syn::Result<Vec<Kind>> {
    match ty {
        syn::Type::Tuple(t) if !t.elems.is_empty() => t.elems.iter().map(kind_of).collect(),
        syn::Type::Paren(p) => kinds_of(&p.elem),
        other => Ok(vec![kind_of(other)?]),
    }
}

struct Eval<'a> {
    params: &'a [(String, Kind)],
    ret: Kind,
    fresh: Fresh,
    /// How models with cases are written (selects for a lane kernel).
    cases: model::Cases,
}

fn str_arg(e: &syn::Expr) -> syn::Result<String> {
    match e {
        syn::Expr::Lit(syn::ExprLit {
            lit: syn::Lit::Str(s),
            ..
        }) => Ok(s.value()),
        other => err(other.span(), "expected a string option such as \"zyx\""),
    }
}

impl Eval<'_> {
    /// The whole body: an ordinary expression (one kind), or a call that returns a value
    /// with Jacobians (a tuple of kinds).
    fn top(&mut self, e: &syn::Expr) -> syn::Result<(Vec<Kind>, Body)> {
        let call = match e {
            syn::Expr::Call(c) => match &*c.func {
                syn::Expr::Path(p) => p.path.get_ident().map(|id| (id.clone(), c)),
                _ => None,
            },
            _ => None,
        };
        let Some((id, c)) = call else {
            let v = self.expr(e, true)?;
            return Ok((vec![v.kind], v.body));
        };
        let name = id.to_string();
        let sp = id.span();
        if name == "with_jacobians" || name == "jacobian" {
            let args: Vec<&syn::Expr> = c.args.iter().collect();
            if args.len() < 2 {
                return err(
                    sp,
                    format!("`{name}(body, x, …)` needs the body and at least one parameter"),
                );
            }
            let value = self.expr(args[0], true)?;
            let mut wrt = Vec::new();
            for a in &args[1..] {
                let n = match a {
                    syn::Expr::Path(p) => p.path.get_ident().map(|i| i.to_string()),
                    _ => None,
                };
                let Some(n) = n else {
                    return err(a.span(), "differentiate with respect to a parameter name");
                };
                match self.params.iter().find(|(p, _)| *p == n) {
                    Some((p, k)) => wrt.push((p.clone(), *k)),
                    None => return err(a.span(), format!("unknown name `{n}`: not a parameter")),
                }
            }
            let (kinds, body) = jacobian::differentiate(&value, &wrt).or_else(|m| err(sp, m))?;
            if name == "jacobian" {
                // Only the Jacobians (one for one parameter).
                let n = kinds[0].size();
                let body = body.map(&mut |v| v[n..].to_vec());
                return Ok((kinds[1..].to_vec(), body));
            }
            return Ok((kinds, body));
        }
        if !jacobian::defines(&name) {
            let v = self.expr(e, true)?;
            return Ok((vec![v.kind], v.body));
        }
        let args: Vec<&syn::Expr> = c.args.iter().collect();
        let (vals, opts) = self.values_and_options(Vec::new(), &args)?;
        jacobian::build(&name, &vals, &opts, self.ret, &mut self.fresh).or_else(|m| err(sp, m))
    }

    /// A call's arguments: the values (after `first`, a method's receiver) and the string
    /// options (`"zyx"`, `"split"`), in order.
    fn values_and_options(
        &mut self,
        first: Vec<Value>,
        args: &[&syn::Expr],
    ) -> syn::Result<(Vec<Value>, Vec<String>)> {
        let (mut vals, mut opts) = (first, Vec::new());
        for a in args {
            if matches!(
                a,
                syn::Expr::Lit(syn::ExprLit {
                    lit: syn::Lit::Str(_),
                    ..
                })
            ) {
                opts.push(str_arg(a)?);
            } else {
                vals.push(self.expr(a, false)?);
            }
        }
        Ok((vals, opts))
    }

    fn expr(&mut self, e: &syn::Expr, top: bool) -> syn::Result<Value> {
        let sp = e.span();
        let lift = |r: Result<Value, String>| r.or_else(|m| err(sp, m));
        match e {
            syn::Expr::Paren(p) => self.expr(&p.expr, top),
            syn::Expr::Group(g) => self.expr(&g.expr, top),
            syn::Expr::Path(p) => {
                let Some(id) = p.path.get_ident() else {
                    return err(sp, "expected a parameter name");
                };
                let n = id.to_string();
                match self.params.iter().find(|(p, _)| *p == n) {
                    Some((p, k)) => Ok(Value::param(*k, p)),
                    None => err(sp, format!("unknown name `{n}`: not a parameter")),
                }
            }
            syn::Expr::Lit(l) => match &l.lit {
                syn::Lit::Float(f) => {
                    let r: crate::Rat = f
                        .base10_digits()
                        .parse()
                        .or_else(|_| err(sp, "not an exact number"))?;
                    Ok(Value::scalar(crate::Expr::num(r)))
                }
                syn::Lit::Int(i) => {
                    let v: i64 = i.base10_parse()?;
                    Ok(Value::scalar(crate::Expr::int(v)))
                }
                _ => err(sp, "expected a number"),
            },
            syn::Expr::Binary(b) => {
                let (x, y) = (self.expr(&b.left, false)?, self.expr(&b.right, false)?);
                match b.op {
                    syn::BinOp::Mul(_) => lift(x.mul(&y, &mut self.fresh)),
                    _ => err(
                        b.op.span(),
                        "only `*` (compose, act, scale) is defined between kernel values",
                    ),
                }
            }
            syn::Expr::MethodCall(m) => {
                let recv = self.expr(&m.receiver, false)?;
                let args: Vec<&syn::Expr> = m.args.iter().collect();
                self.call(
                    &m.method.to_string(),
                    m.method.span(),
                    Some(recv),
                    &args,
                    top,
                )
            }
            syn::Expr::Call(c) => {
                let syn::Expr::Path(p) = &*c.func else {
                    return err(c.func.span(), "expected a function name");
                };
                let Some(id) = p.path.get_ident() else {
                    return err(c.func.span(), "expected a function name");
                };
                let args: Vec<&syn::Expr> = c.args.iter().collect();
                self.call(&id.to_string(), id.span(), None, &args, top)
            }
            other => err(other.span(), "unsupported expression in a kernel body"),
        }
    }

    fn call(
        &mut self,
        name: &str,
        span: proc_macro2::Span,
        recv: Option<Value>,
        args: &[&syn::Expr],
        top: bool,
    ) -> syn::Result<Value> {
        let lift = |r: Result<Value, String>| r.or_else(|m| err(span, m));
        let (vals, opts) = self.values_and_options(recv.into_iter().collect(), args)?;
        let want = |n: usize| -> syn::Result<()> {
            if vals.len() == n {
                Ok(())
            } else {
                err(
                    span,
                    format!("`{name}` takes {n} value argument(s), got {}", vals.len()),
                )
            }
        };
        let opt = |d: &str| opts.first().cloned().unwrap_or_else(|| d.to_string());
        if jacobian::defines(name) || name == "with_jacobians" || name == "jacobian" {
            return err(
                span,
                format!("`{name}` must be the whole body (a Jacobian, or a value with its Jacobians, is the kernel's whole result)"),
            );
        }
        match name {
            "inverse" | "inv" => {
                want(1)?;
                lift(vals[0].inverse(&mut self.fresh))
            }
            "act" => {
                want(2)?;
                lift(vals[0].mul(&vals[1], &mut self.fresh))
            }
            "exp" => {
                want(1)?;
                if !top {
                    return err(span, "`exp` must be the whole body (its target is the return kind)");
                }
                lift(vals[0].exp(self.ret, &mut self.fresh))
            }
            "log" => {
                want(1)?;
                lift(vals[0].log(&mut self.fresh))
            }
            "to_matrix" => {
                want(1)?;
                lift(vals[0].to_matrix())
            }
            "from_matrix" => {
                want(1)?;
                lift(vals[0].from_matrix_in(self.cases, &mut self.fresh))
            }
            "rotx" | "roty" | "rotz" => {
                want(1)?;
                let axis = match name {
                    "rotx" => crate::construct::Axis::X,
                    "roty" => crate::construct::Axis::Y,
                    _ => crate::construct::Axis::Z,
                };
                lift(vals[0].rot_axis(axis))
            }
            "tr2angvec" => {
                want(1)?;
                lift(vals[0].to_angvec(&mut self.fresh))
            }
            "revolute" => {
                let refs: Vec<&Value> = vals.iter().collect();
                lift(Value::revolute(&refs))
            }
            "prismatic" => {
                want(1)?;
                lift(vals[0].prismatic())
            }
            "line" => {
                want(1)?;
                lift(vals[0].twist_line())
            }
            "normalize" => {
                want(1)?;
                lift(vals[0].normalize())
            }
            "plucker" => {
                want(2)?;
                lift(vals[0].plucker(&vals[1]))
            }
            "line_point" => {
                want(1)?;
                lift(vals[0].line_point())
            }
            "line_closest" => {
                want(2)?;
                lift(vals[0].line_closest(&vals[1]))
            }
            "line_point_distance" => {
                want(2)?;
                lift(vals[0].line_point_distance(&vals[1]))
            }
            "line_distance" => {
                want(2)?;
                lift(vals[0].line_distance(&vals[1]))
            }
            "theta" | "pitch" | "pole" => {
                want(1)?;
                lift(vals[0].twist_property(name))
            }
            "convert" => {
                want(1)?;
                if !top {
                    return err(span, "`convert` must be the whole body (its target is the return kind)");
                }
                lift(vals[0].convert(self.ret, &mut self.fresh))
            }
            "angvec2r" => {
                want(2)?;
                lift(vals[0].angvec2r(&vals[1]))
            }
            "oa2r" => {
                want(2)?;
                lift(vals[0].oa2r(&vals[1]))
            }
            "trnorm" => {
                want(1)?;
                lift(vals[0].trnorm())
            }
            "rpy2r" => {
                want(1)?;
                lift(vals[0].rpy2r(&opt("zyx")))
            }
            "eul2r" => {
                want(1)?;
                lift(vals[0].eul2r())
            }
            "seq2r" => {
                want(1)?;
                lift(vals[0].seq2r(&opt("zyz")))
            }
            "tr2rpy" => {
                want(1)?;
                let order: crate::construct::RpyOrder =
                    opt("zyx").parse().or_else(|e: crate::construct::ArgError| err(span, e.0))?;
                lift(vals[0].extract_angles(order.sequence(), true, false))
            }
            "tr2eul" => {
                want(1)?;
                let flip = opts.iter().any(|o| o == "flip");
                let seq_opt = opts.iter().find(|o| *o != "flip").cloned().unwrap_or_else(|| "zyz".into());
                let seq: Sequence = seq_opt.parse().or_else(|e: crate::construct::ArgError| err(span, e.0))?;
                lift(vals[0].extract_angles(seq, false, flip))
            }
            _ => err(
                span,
                format!("unknown function `{name}`: use inverse, act, exp, log, to_matrix, from_matrix, convert, rotx, roty, rotz, tr2angvec, theta, pitch, pole, revolute, prismatic, line, plucker, line_point, line_closest, line_point_distance, line_distance, normalize, angvec2r, oa2r, trnorm, rpy2r, eul2r, seq2r, tr2rpy, tr2eul"),
            ),
        }
    }
}

/// Formulas longer than this, written out, are summarised in the doc comment by their size.
const MAX_DESCRIBED: usize = 200;

/// The most lines of formula a doc comment shows; the rest is summarised by its count (the
/// code is the whole truth, and a doc page of thousands of lines helps no reader).
const MAX_DESCRIBED_LINES: usize = 60;

/// An expression for the doc comment: written out, or its size where that is too long.
fn shown(e: &crate::Expr) -> String {
    match e.tree_size_capped(MAX_DESCRIBED + 1) {
        n if n > MAX_DESCRIBED => {
            format!("(more than {MAX_DESCRIBED} nodes written out: see the code)")
        }
        _ => e.to_string(),
    }
}

fn describe(body: &Body, depth: usize, out: &mut Vec<String>) {
    let pad = "    ".repeat(depth);
    match body {
        Body::Leaf(v) => {
            for (i, e) in v.iter().enumerate() {
                out.push(format!("{pad}out[{i}] = {}", shown(e)));
            }
        }
        Body::Let { name, value, body } => {
            out.push(format!("{pad}{name} = {}", shown(value)));
            describe(body, depth, out);
        }
        Body::Branch {
            cond,
            then,
            otherwise,
        } => {
            out.push(format!("{pad}if {}:", shown(cond)));
            describe(then, depth + 1, out);
            out.push(format!("{pad}else:"));
            describe(otherwise, depth + 1, out);
        }
    }
}

/// Generates one kernel from a parsed spec; `real` is the path of the scalar trait.
pub fn generate(item: &syn::ItemFn, real: &syn::Path) -> syn::Result<Kernel> {
    match generate_in(item, real, None)? {
        Some(k) => Ok(k),
        None => err(item.sig.span(), "a scalar kernel is always generated"),
    }
}

/// The most leaves (one branch) a lane kernel may keep: its branches are taken as selects of
/// every arm, and more would multiply the work, and the code to compile.
pub const MAX_LANE_LEAVES: usize = 2;

/// [`generate`] as a lane kernel: the models' cases written as selects
/// ([`model::Cases::Selects`]: Shepperd's method), the body printed in [`emit::LANES`], its
/// branches taken as selects ([`emit::Body::selects`]), in the form the scalar kernel of the
/// same spec took — `simplified` is its [`Kernel::simplified`] — so that each lane does the
/// scalar kernel's operations; the ops are counted (and documented) as for [`generate`].
/// `None` where the body keeps more than [`MAX_LANE_LEAVES`] leaves (found before any
/// simplification is spent on it).
///
/// ```
/// use pose_sym::codegen::generate_lanes;
/// let item = syn::parse_str("pub fn r2q(r: SO3) -> UnitQuaternion { from_matrix(r) }").unwrap();
/// let lanes: syn::Path = syn::parse_str("crate::Lanes").unwrap();
/// // Shepperd's four cases as selects: straight-line, one square root and one division.
/// let k = generate_lanes(&item, &lanes, false).unwrap().unwrap();
/// assert_eq!((k.body.leaves().len(), k.ops.div), (1, 1));
/// assert_eq!(k.tokens.to_string().matches(". sqrt ()").count(), 1);
/// ```
pub fn generate_lanes(
    item: &syn::ItemFn,
    lanes: &syn::Path,
    simplified: bool,
) -> syn::Result<Option<Kernel>> {
    generate_in(item, lanes, Some((&emit::LANES, simplified)))
}

/// [`generate`], or with a lane `syntax` and the scalar kernel's form, [`generate_lanes`]:
/// the stages in order — the signature read ([`signature`]), the body evaluated over
/// pose-sym ([`Eval`]), the form chosen and lowered ([`form`]), the tokens written
/// ([`tokens`]).
fn generate_in(
    item: &syn::ItemFn,
    real: &syn::Path,
    lanes: Option<(&dyn emit::Syntax, bool)>,
) -> syn::Result<Option<Kernel>> {
    let signature::Signature {
        params,
        parts,
        ret,
        body: body_expr,
    } = signature::read(item)?;
    let mut ev = Eval {
        params: &params,
        ret: parts[0],
        fresh: Fresh::avoiding(params.iter().flat_map(|(p, k)| {
            let mut names = vec![p.clone()];
            names.extend(k.symbols(p).iter().map(|s| s.to_string()));
            names
        })),
        cases: match lanes {
            Some(_) => model::Cases::Selects,
            None => model::Cases::Branches,
        },
    };
    let (got, raw) = ev.top(body_expr)?;
    if lanes.is_some() && raw.leaves().len() > MAX_LANE_LEAVES {
        return Ok(None);
    }
    if got != parts {
        let names = |v: &[Kind]| {
            let n: Vec<String> = v.iter().map(|k| k.name()).collect();
            if n.len() == 1 {
                n[0].clone()
            } else {
                format!("({})", n.join(", "))
            }
        };
        return err(
            body_expr.span(),
            format!(
                "the body is a {} but the spec returns {}",
                names(&got),
                names(&parts)
            ),
        );
    }
    let definition = raw.clone();
    let (body, lowered, is_simp) = form::choose(raw, &params, lanes);
    let tokens = tokens::kernel(item, real, &params, &parts, ret, &body, &lowered, is_simp);
    let c = lowered.ops;
    Ok(Some(Kernel {
        name: item.sig.ident.to_string(),
        params,
        ret,
        parts,
        body,
        definition,
        simplified: is_simp,
        ops: c,
        tokens,
    }))
}

/// The op count and the form emitted, as every back end's doc comment states them:
/// `28 ops (mul 16, add 12, neg 0, div 0, call 0; worst branch), simplified form.`
pub(crate) fn ops_line(c: OpCount, simplified: bool) -> String {
    format!(
        "{} ops (mul {}, add {}, neg {}, div {}, call {}; worst branch), {} form.",
        c.total(),
        c.mul,
        c.add,
        c.neg,
        c.div,
        c.call,
        if simplified {
            "simplified"
        } else {
            "as defined"
        }
    )
}

/// The parsed input of `kernel!`: an optional `real = path;` then function specs.
pub struct Specs {
    /// The scalar trait path (default `::pose::Real`).
    pub real: syn::Path,
    /// The specs.
    pub items: Vec<syn::ItemFn>,
}

impl syn::parse::Parse for Specs {
    fn parse(input: syn::parse::ParseStream) -> syn::Result<Specs> {
        let mut real: syn::Path = syn::parse_quote!(::pose::Real);
        if input.peek(syn::Ident) && input.peek2(syn::Token![=]) {
            let kw: syn::Ident = input.parse()?;
            if kw != "real" {
                return err(
                    kw.span(),
                    "expected `real = path::to::Real;` or a function spec",
                );
            }
            input.parse::<syn::Token![=]>()?;
            real = input.parse()?;
            input.parse::<syn::Token![;]>()?;
        }
        let mut items = Vec::new();
        while !input.is_empty() {
            items.push(input.parse()?);
        }
        Ok(Specs { real, items })
    }
}

/// The deepest a spec's brackets may nest: the parser recurses once a level, and a few
/// thousand levels overflow the stack of the thread it runs on (a compiler's, a fuzzer's).
/// A kernel's body nests a handful.
pub const MAX_SPEC_NESTING: usize = 128;

/// Refuses tokens whose groups (`()`, `[]`, `{}`) nest deeper than [`MAX_SPEC_NESTING`], at
/// the first group too deep; walked with an explicit stack, so the check itself cannot
/// overflow.
fn check_nesting(tokens: &TokenStream) -> syn::Result<()> {
    let mut stack = vec![tokens.clone().into_iter()];
    while let Some(top) = stack.last_mut() {
        match top.next() {
            Some(proc_macro2::TokenTree::Group(g)) => {
                if stack.len() >= MAX_SPEC_NESTING {
                    return err(
                        g.span(),
                        format!("brackets nest more than {MAX_SPEC_NESTING} deep in this spec"),
                    );
                }
                stack.push(g.stream().into_iter());
            }
            Some(_) => {}
            None => {
                stack.pop();
            }
        }
    }
    Ok(())
}

/// Expands the whole input of `kernel!` (what the proc-macro calls).
pub fn expand(input: TokenStream) -> syn::Result<TokenStream> {
    check_nesting(&input)?;
    let specs: Specs = syn::parse2(input)?;
    let mut out = TokenStream::new();
    for item in &specs.items {
        out.extend(generate(item, &specs.real)?.tokens);
    }
    Ok(out)
}

/// The calls a lane kernel may make: what the runtime's `Lanes` trait has (a comparison
/// gives a mask, which `select` takes).
pub const LANE_FUNCS: &[crate::Func] = {
    use crate::Func::*;
    &[
        Sin, Cos, Abs, Sqrt, Atan2, CosSqrt, SincSqrt, Atan1pSqrt, Lt, Le, Gt, Ge, Eq, Ne, Select,
    ]
};

/// Generates one kernel from spec text (for `pose codegen` and tests).
pub fn generate_str(spec: &str) -> syn::Result<Kernel> {
    // Lexed by proc-macro2 (syn's token buffer recurses once a group), then checked.
    let tokens: TokenStream = spec
        .parse()
        .map_err(|e: proc_macro2::LexError| {
            syn::Error::new(
                e.span(),
                "the spec is not Rust tokens: an unclosed string, comment or bracket, or a character Rust does not use",
            )
        })?;
    check_nesting(&tokens)?;
    let specs: Specs = syn::parse2(tokens)?;
    match specs.items.as_slice() {
        [item] => generate(item, &specs.real),
        _ => err(
            proc_macro2::Span::call_site(),
            "give exactly one function spec",
        ),
    }
}

/// The Rust the generator emits for expressions (what the session's `rustcode` prints): one
/// function of the expressions' symbols, in name order, generic over the scalar, returning
/// the entries row-major, with common subexpressions shared and the op count in its doc.
///
/// ```
/// use pose_sym::{codegen::expression_source, Expr};
/// let th = Expr::sym("theta");
/// let src = expression_source("f", &[th.cos(), th.sin()]);
/// assert!(src.contains("pub fn f<T: Real>(theta: T) -> [T; 2]"), "{src}");
/// ```
pub fn expression_source(name: &str, exprs: &[crate::Expr]) -> String {
    let mut syms = std::collections::BTreeSet::new();
    for e in exprs {
        syms.extend(e.free_symbols());
    }
    let lowered = emit::lower(&Body::Leaf(exprs.to_vec()));
    let args: Vec<TokenStream> = syms
        .iter()
        .map(|s| {
            let id = format_ident!("{}", s.name());
            quote! { #id: T }
        })
        .collect();
    let inner = &lowered.body;
    let (ret, result) = if exprs.len() == 1 {
        (quote! { T }, quote! { let [r] = #inner; r })
    } else {
        let n = proc_macro2::Literal::usize_unsuffixed(exprs.len());
        (quote! { [T; #n] }, quote! { #inner })
    };
    let c = lowered.ops;
    let doc = format!(
        " Generated by pose-codegen: {} ops (mul {}, add {}, neg {}, div {}, call {}).",
        c.total(),
        c.mul,
        c.add,
        c.neg,
        c.div,
        c.call
    );
    let name = format_ident!("{}", name);
    let tokens = quote! {
        #[doc = #doc]
        pub fn #name<T: Real>(#(#args),*) -> #ret {
            #result
        }
    };
    formatted(&tokens)
}

/// Generated tokens as formatted source (prettyplease), or as they are where they nest
/// deeper than [`MAX_SPEC_NESTING`]: syn's parser and prettyplease recurse once a level, and
/// the code of an expression nested thousands deep (single-use values are written inline)
/// would overflow the stack.
fn formatted(tokens: &TokenStream) -> String {
    if check_nesting(tokens).is_err() {
        return tokens.to_string();
    }
    match syn::parse2::<syn::File>(tokens.clone()) {
        Ok(f) => prettyplease::unparse(&f),
        Err(_) => tokens.to_string(),
    }
}
