use pose_sym::construct::*;
use pose_sym::simplify::Simplifier;
use pose_sym::Expr;

#[test]
fn scratch() {
    let t = Expr::sym("theta");
    let r = rot2(&t);
    let s = Simplifier::new();
    let out = s.simplify_matrix(&(&r * &r));
    println!("{}{:?}", out.matrix, out.report);
    let out = s.simplify(&r.det().unwrap());
    println!("{out}");
    let (ro, p, y) = (Expr::sym("r"), Expr::sym("p"), Expr::sym("y"));
    for order in [RpyOrder::Zyx, RpyOrder::Xyz, RpyOrder::Yxz] {
        let m = rpy2r(&ro, &p, &y, order);
        let st = std::time::Instant::now();
        let d = s.simplify_all(&[m.det().unwrap()]);
        println!("det {:?} {:?} {:?}", d.exprs, d.report, st.elapsed());
        let st = std::time::Instant::now();
        let d = s.simplify_matrix(&(&m.transpose() * &m));
        println!("RtR {} {:?} {:?}", d.matrix, d.report, st.elapsed());
    }
    let (a, b) = (Expr::sym("a"), Expr::sym("b"));
    let d = s.simplify_matrix(&(&rotz(&a) * &rotz(&b)));
    println!("{}", d.matrix);
    let hp = Expr::pi() / Expr::int(2);
    let g = &(&roty(&p) * &rotz(&hp)) * &rotx(&y);
    let st = std::time::Instant::now();
    let d = s.simplify_matrix(&g);
    println!("gimbal {} {:?} {:?}", d.matrix, d.report, st.elapsed());
    let d = s.simplify_matrix(&(&rotz(&hp) * &rotx(&(&p + &y))));
    println!("gimbal rhs {}", d.matrix);
    let (x, yy, z) = (Expr::sym("x"), Expr::sym("y"), Expr::sym("z"));
    let tt = &transl(&x, &yy, &z) * &rpy2tr(&ro, &p, &Expr::sym("w"), RpyOrder::Zyx);
    let st = std::time::Instant::now();
    let d = s.simplify_matrix(&(&tt * &tt.inverse().unwrap()));
    println!("TinvT {} {:?} {:?}", d.matrix, d.report, st.elapsed());
    let d = s.simplify_matrix(&(&(&r * &r) * &r));
    println!("{}", d.matrix);
}
