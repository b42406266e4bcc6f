use gaitlab::sim::{BipedModel, N};
type State = [f64; 2 * N];
fn rk4(f: &dyn Fn(&State) -> State, x: &State, h: f64) -> State {
    let add = |a: &State, k: &State, s: f64| -> State { std::array::from_fn(|i| a[i] + s * k[i]) };
    let k1 = f(x); let k2 = f(&add(x, &k1, h / 2.0)); let k3 = f(&add(x, &k2, h / 2.0)); let k4 = f(&add(x, &k3, h));
    std::array::from_fn(|i| x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
}
fn main() {
    let model = BipedModel::paper();
    let f = |x: &State| -> State {
        let th: [f64; N] = std::array::from_fn(|i| x[i]);
        let w: [f64; N] = std::array::from_fn(|i| x[N + i]);
        let a = model.forward_dynamics_theta(&th, &w, &[0.0; N]).unwrap();
        std::array::from_fn(|i| if i < N { w[i] } else { a[i - N] })
    };
    for x0 in [[0.1, -0.2, 0.05, 0.3, -0.4, 0.5, -1.0, 0.2, 1.5, -2.0], [-0.3, 0.4, -0.1, -0.2, 0.6, -2., 1., 0.5, -1., 3.]] {
    for h in [1e-2f64, 5e-3, 1e-3, 5e-4, 1e-4] {
        let e = |x: &State| model.total_energy_theta(&std::array::from_fn(|i| x[i]), &std::array::from_fn(|i| x[N + i]));
        let e0 = e(&x0); let mut x = x0; let mut drift = 0.0f64; let mut vmax = 0.0f64;
        for k in 0..(0.5 / h).round() as usize { x = rk4(&f, &x, h); drift = drift.max((e(&x) - e0).abs()); for i in 0..N { vmax = vmax.max(x[N+i].abs()); } let _ = k; }
        println!("h={h} drift={drift:e} vmax={vmax:.2} e0={e0}");
    }}
}
