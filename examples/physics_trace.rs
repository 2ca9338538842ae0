//! Tip deflection of the physics core (no FMI) as CSV on stdout, for
//! comparing importers against: `physics_trace GAMMA STEPS H`, paper roots,
//! built-in rotor load on, everything else at its default.

fn main() {
    let args: Vec<f64> = std::env::args().skip(1).map(|a| a.parse().expect("a number")).collect();
    let [gamma, steps, h] = args[..] else { panic!("usage: physics_trace GAMMA STEPS H") };
    let mut config = tailboom::BoomConfig { roots: tailboom::Roots::Paper, ..Default::default() };
    config.geometry.gamma = gamma;
    config.rotor.enabled = true;
    let mut sim = tailboom::Simulation::new(config).expect("valid configuration");
    println!("time,tip.w");
    println!("0,{:e}", sim.vertical().tip_deflection());
    for k in 1..=steps as usize {
        sim.step(h);
        println!("{},{:e}", k as f64 * h, sim.vertical().tip_deflection());
    }
}
