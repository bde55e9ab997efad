//! The generator's first stage: a spec's signature read and checked — its parameters
//! (names, kinds, none shadowing another's elements), its return kinds and its one body
//! expression.

use super::model::Kind;
use super::{err, kind_of, kinds_of};
use syn::spanned::Spanned;

/// A spec's signature, checked.
pub(crate) struct Signature<'a> {
    /// The parameters and their kinds, in order.
    pub params: Vec<(String, Kind)>,
    /// The kinds of the result: one, or a tuple's.
    pub parts: Vec<Kind>,
    /// The return kind: the one result's, or for a tuple `Vec(n)` of all its entries.
    pub ret: Kind,
    /// The body's one expression.
    pub body: &'a syn::Expr,
}

/// Reads `item`'s signature: an error at the offending token for generics, a `self`, a
/// parameter that is not a name, a prelude variant's name, a name declared twice, a name of
/// another parameter's element, a missing return kind, or a body of more than one
/// expression.
pub(crate) fn read(item: &syn::ItemFn) -> syn::Result<Signature<'_>> {
    let sig = &item.sig;
    if !sig.generics.params.is_empty() {
        return err(
            sig.generics.span(),
            "a kernel spec takes no generics: it is made generic over the scalar",
        );
    }
    let mut params = Vec::new();
    for input in &sig.inputs {
        match input {
            syn::FnArg::Typed(pt) => {
                let syn::Pat::Ident(pi) = &*pt.pat else {
                    return err(pt.pat.span(), "expected a parameter name");
                };
                let name = pi.ident.to_string();
                // Rust's prelude variants cannot be a parameter's name (`None: T` is a
                // pattern, not a binding).
                if ["None", "Some", "Ok", "Err"].contains(&name.as_str()) {
                    return err(
                        pi.ident.span(),
                        format!("a parameter cannot be named '{name}', one of Rust's prelude variants: rename it"),
                    );
                }
                if params.iter().any(|(p, _)| *p == name) {
                    return err(
                        pi.ident.span(),
                        format!("the parameter '{name}' is declared twice"),
                    );
                }
                params.push((name, kind_of(&pt.ty)?));
            }
            syn::FnArg::Receiver(r) => return err(r.span(), "a kernel spec has no `self`"),
        }
    }
    // The generated code names each parameter's elements (`r_0`, `r_1` for `r: Vec2`): no
    // parameter may have one of those names, or the element would shadow it.
    for (p, k) in &params {
        if k.is_scalar() {
            continue;
        }
        let fields: Vec<String> = k.symbols(p).iter().map(|s| s.to_string()).collect();
        for input in &sig.inputs {
            if let syn::FnArg::Typed(pt) = input {
                if let syn::Pat::Ident(pi) = &*pt.pat {
                    let n = pi.ident.to_string();
                    if n != *p && fields.contains(&n) {
                        return err(
                            pi.ident.span(),
                            format!(
                                "the parameter '{n}' has the name of an element of '{p}' ({}): rename it",
                                fields.join(", ")
                            ),
                        );
                    }
                }
            }
        }
    }
    let parts = match &sig.output {
        syn::ReturnType::Type(_, ty) => kinds_of(ty)?,
        syn::ReturnType::Default => return err(sig.span(), "a kernel spec needs a return kind"),
    };
    let ret = match parts.as_slice() {
        [k] => *k,
        many => Kind::Vec(many.iter().map(|k| k.size()).sum()),
    };
    let stmts = &item.block.stmts;
    let body = match stmts.as_slice() {
        [syn::Stmt::Expr(e, None)] => e,
        _ => return err(item.block.span(), "a kernel body is one expression"),
    };
    Ok(Signature {
        params,
        parts,
        ret,
        body,
    })
}
