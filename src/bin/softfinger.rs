use softfinger::*;
fn main() {
    for (name, k, b, mode) in [
        ("A", 500.0, 0.0, GammaMode::Model),
        ("B", 500.0, 0.0, GammaMode::None),
        ("C", 425.0, 0.0, GammaMode::None),
        ("Cg", 425.0, 0.0, GammaMode::Model),
        ("D", 425.0, 10.0, GammaMode::None),
        ("P", 500.0, 0.0, GammaMode::Planned),
        ("Del", 500.0, 0.0, GammaMode::Delayed),
    ] {
        let mut p = Parameters::paper_case_a();
        for t in &mut p.fingertips {
            t.stiffness[(0, 0)] = k;
            t.damping[(0, 0)] = b;
        }
        p.controller.gamma_mode = mode;
        let l = ClosedLoop::new(&p, ContactLaw::Unilateral).unwrap();
        let s = l.run(1.6);
        let maxe = s.iter().map(|s| s.e_o.abs()).fold(0.0, f64::max);
        let lost = s.iter().any(|s| s.contact.iter().any(|c| !c));
        let maxt = s.iter().map(|s| s.tau[0].abs()).fold(0.0, f64::max);
        let swing = |a: usize, b: usize| {
            let w = &s[a..b];
            let mx = w.iter().map(|s| s.d[0]).fold(f64::MIN, f64::max);
            let mn = w.iter().map(|s| s.d[0]).fold(f64::MAX, f64::min);
            mx - mn
        };
        for m in GammaMode::ALL {
            let a = softfinger::analysis::sampled(&p, m).unwrap();
            let c = softfinger::analysis::continuous(&p, m);
            println!(
                "  {:?} rho={:.6} growth={:.4}/s poles={:?} cont={:?}",
                m,
                a.spectral_radius,
                a.growth_rate,
                &a.poles[..4],
                c.roots
            );
        }
        println!("{name}: max|e|={maxe:.3e} lost={lost} maxtau={maxt:.3e} swing first={:.3e} last={:.3e} events={}", swing(0,200), swing(600,801), 0);
    }
}
#[allow(dead_code)]
fn x() {}
