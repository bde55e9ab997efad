//! Random token soup and random mutations of valid scripts never panic the parser or the
//! evaluator as `pose simplify` runs it (exact numbers, unknown names as symbols): every input
//! is either a value or a positioned error.

use pose::session::simplify_script;

struct Rng(u64);
impl Rng {
    fn next(&mut self, n: usize) -> usize {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 33) as usize) % n
    }
}

const TOKENS: &[&str] = &[
    "rot2",
    "rotx",
    "transl",
    "rpy2r",
    "eul2r",
    "tr2rpy",
    "skew",
    "vex",
    "inv",
    "det",
    "Quaternion",
    "conj",
    "simplify",
    "eye",
    "zeros",
    "theta",
    "x",
    "y",
    "pi",
    "1",
    "0",
    "2.5",
    "1e-3",
    "(",
    ")",
    "[",
    "]",
    ";",
    ",",
    "\n",
    "'",
    "+",
    "-",
    "*",
    "/",
    "^",
    "=",
    "==",
    "<",
    ":",
    "end",
    "for",
    "if",
    "syms",
    "'xyz'",
    "'deg'",
    " ",
    "R",
    "R(1,2)",
    "@(t)",
    ".",
    "~",
    "&&",
    "...",
];

const SEEDS: &[&str] = &[
    "syms theta\nR = rot2(theta);\nsimplify(R*R)",
    "R = rpy2r(r, p, y, 'xyz'); [R(1,:); R(end, 2:3) 0]",
    "q = Quaternion(s, x, y, z); q * conj(q)",
    "T = transl(x, y, z) * trotx(a); inv(T) * T",
    "for i = 1:3\n x = x + i;\nend\nx",
];

#[test]
fn random_scripts_never_panic() {
    let mut rng = Rng(99);
    for _ in 0..5000 {
        let n = 1 + rng.next(12);
        let src: String = (0..n)
            .map(|_| TOKENS[rng.next(TOKENS.len())])
            .collect::<Vec<_>>()
            .join(" ");
        if let Err(e) = simplify_script(&src, Default::default()) {
            assert!(e.line >= 1 && e.col >= 1, "{src:?}: {e}");
        }
    }
}

#[test]
fn mutated_scripts_never_panic() {
    let mut rng = Rng(7);
    for _ in 0..5000 {
        let mut chars: Vec<char> = SEEDS[rng.next(SEEDS.len())].chars().collect();
        for _ in 0..1 + rng.next(3) {
            let at = rng.next(chars.len() + 1);
            match rng.next(3) {
                0 if at < chars.len() => {
                    chars.remove(at);
                }
                1 => {
                    let t = TOKENS[rng.next(TOKENS.len())];
                    for (k, c) in t.chars().enumerate() {
                        chars.insert(at + k, c);
                    }
                }
                _ if at < chars.len() => {
                    chars[at] = "()[];,'*+-^ 0x".chars().nth(rng.next(14)).unwrap_or(' ')
                }
                _ => {}
            }
        }
        let src: String = chars.into_iter().collect();
        let _ = simplify_script(&src, Default::default());
    }
}
