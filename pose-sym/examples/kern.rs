fn main() {
    for e in pose_sym::codegen::catalog::CATALOG {
        let st = std::time::Instant::now();
        match pose_sym::codegen::generate_str(e.spec) {
            Ok(k) => println!(
                "{:18} {:14} {:3} {:?} {:?}",
                e.group,
                e.op,
                k.ops.total(),
                k.ops,
                st.elapsed()
            ),
            Err(err) => println!("{}: ERROR {err}", e.spec),
        }
    }
    if let Some(s) = std::env::args().nth(1) {
        let k = pose_sym::codegen::generate_str(&s).unwrap();
        println!("{}", k.source());
    }
}
