//! Many instances per process, concurrently: 8 threads with 3 instances each
//! (24 distinct parameter sets) step 10,000 times through the in-process C
//! ABI with the rotor load on and a varying F_z, all at once; every output
//! of every step must be bit-identical to the same run done alone.

use fmi::fmi2::CallbackFunctions;
use std::ffi::CString;
use std::ptr::null;
use std::sync::Barrier;
use std::time::Instant;
use tailboom::fmi::abi::*;
use tailboom::fmi::variables::by_name;
use tailboom::fmi::xml::guid;

const OK: fmi2Status = 0;
const THREADS: usize = 8;
const PER_THREAD: usize = 3;
const STEPS: usize = 10_000;
const OUTPUTS: &[&str] = &["tip.w", "tip.w_dot", "tip.w_ddot", "root.M", "root.Q", "root.strain", "q[1]", "w[13]"];

fn vr(name: &str) -> u32 {
    by_name(name).unwrap_or_else(|| panic!("no variable {name}")).vr
}

/// The parameters of instance `k` of 24: all different.
struct Setup {
    modes: i32,
    young: f64,
    zeta: f64,
    shape: i32,
    blades: i32,
    h: f64,
    start: f64,
}

fn setup(k: usize) -> Setup {
    Setup {
        modes: 1 + (k % 10) as i32,
        young: 65e9 + 1e9 * k as f64,
        zeta: [0.0, 0.005, 0.02][k % 3],
        shape: 1 + (k % 2) as i32,
        blades: 2 + (k % 5) as i32,
        h: [1e-3, 5e-4, 2e-3, 7.3e-4][k % 4],
        start: 0.25 * k as f64,
    }
}

/// One instance: a running digest of every output of every step, plus the
/// final outputs, so two runs compare bit for bit.
struct Run {
    c: fmi2Component,
    k: usize,
    step: usize,
    digest: u64,
    last: Vec<f64>,
}

fn mix(digest: u64, x: f64) -> u64 {
    (digest ^ x.to_bits()).wrapping_mul(0x0000_0100_0000_01b3).rotate_left(17)
}

impl Run {
    fn new(k: usize) -> Run {
        let s = setup(k);
        let name = CString::new(format!("threads-{k}")).unwrap();
        let guid = CString::new(guid()).unwrap();
        // The C logger only forwards to `log`, which has no logger here.
        let cb: &'static CallbackFunctions = Box::leak(Box::new(CallbackFunctions::default()));
        let cb = cb as *const CallbackFunctions as *const fmi2CallbackFunctions;
        let c = unsafe { fmi2Instantiate(name.as_ptr(), 1, guid.as_ptr(), null(), cb, 0, 0) };
        assert!(!c.is_null());
        unsafe {
            let ints = [vr("nModes"), vr("loadShape"), vr("rotor.N")];
            assert_eq!(fmi2SetInteger(c, ints.as_ptr(), 3, [s.modes, s.shape, s.blades].as_ptr()), OK);
            assert_eq!(fmi2SetBoolean(c, &vr("rotor.enabled"), 1, &1), OK);
            let reals = [vr("E"), vr("zeta"), vr("q_z[4]")];
            assert_eq!(fmi2SetReal(c, reals.as_ptr(), 3, [s.young, s.zeta, 10.0 * k as f64].as_ptr()), OK);
            assert_eq!(fmi2SetupExperiment(c, 0, 0.0, s.start, 0, 0.0), OK);
            assert_eq!(fmi2EnterInitializationMode(c), OK);
            assert_eq!(fmi2ExitInitializationMode(c), OK);
        }
        Run { c, k, step: 0, digest: 0xcbf2_9ce4_8422_2325, last: Vec::new() }
    }

    /// One communication step with a new F_z, then read every output.
    fn step(&mut self, vrs: &[u32], f_z: u32) {
        let s = setup(self.k);
        let t = s.start + self.step as f64 * s.h;
        let force = 1500.0 * (0.013 * self.step as f64 + self.k as f64).sin() + 200.0 * self.k as f64;
        let mut out = vec![0.0; vrs.len()];
        unsafe {
            assert_eq!(fmi2SetReal(self.c, &f_z, 1, &force), OK);
            assert_eq!(fmi2DoStep(self.c, t, s.h, 1), OK, "instance {} step {}", self.k, self.step);
            assert_eq!(fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()), OK);
        }
        self.digest = out.iter().fold(self.digest, |d, x| mix(d, *x));
        self.last = out;
        self.step += 1;
    }
}

impl Drop for Run {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) }
    }
}

/// (instance, digest, final outputs) of each run.
type Results = Vec<(usize, u64, Vec<f64>)>;

fn finish(runs: Vec<Run>) -> Results {
    runs.into_iter()
        .map(|r| {
            assert_eq!(r.step, STEPS);
            assert!(r.last.iter().all(|x| x.is_finite()), "instance {}: {:?}", r.k, r.last);
            (r.k, r.digest, r.last.clone())
        })
        .collect()
}

#[test]
fn concurrent_instances_match_sequential_runs() {
    let vrs: Vec<u32> = OUTPUTS.iter().map(|n| vr(n)).collect();
    let f_z = vr("F_z");

    let started = Instant::now();
    let barrier = Barrier::new(THREADS);
    let mut concurrent: Results = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..THREADS)
            .map(|t| {
                let (barrier, vrs) = (&barrier, &vrs);
                scope.spawn(move || {
                    let mut runs: Vec<Run> = (0..PER_THREAD).map(|i| Run::new(t * PER_THREAD + i)).collect();
                    barrier.wait();
                    for _ in 0..STEPS {
                        for run in runs.iter_mut() {
                            run.step(vrs, f_z);
                        }
                    }
                    finish(runs)
                })
            })
            .collect();
        handles.into_iter().flat_map(|h| h.join().expect("a stepping thread panicked")).collect()
    });
    let parallel_time = started.elapsed();

    let started = Instant::now();
    let mut sequential: Results = Vec::new();
    for k in 0..THREADS * PER_THREAD {
        let mut run = Run::new(k);
        for _ in 0..STEPS {
            run.step(&vrs, f_z);
        }
        sequential.extend(finish(vec![run]));
    }
    let sequential_time = started.elapsed();

    concurrent.sort_by_key(|r| r.0);
    assert_eq!(concurrent.len(), THREADS * PER_THREAD);
    for (c, s) in concurrent.iter().zip(&sequential) {
        assert_eq!(c.0, s.0);
        assert!(c.1 == s.1 && c.2 == s.2, "instance {}: concurrent {:?} vs sequential {:?}", c.0, c.2, s.2);
    }
    // The parameter sets really differ: no two runs are alike.
    let mut digests: Vec<u64> = sequential.iter().map(|r| r.1).collect();
    digests.sort_unstable();
    digests.dedup();
    assert_eq!(digests.len(), THREADS * PER_THREAD, "two instances gave the same run");
    eprintln!(
        "threads: {THREADS} threads x {PER_THREAD} instances x {STEPS} steps: concurrent {parallel_time:.2?}, \
         sequential {sequential_time:.2?}, all {} runs bit-identical",
        sequential.len()
    );
}

#[test]
fn instances_created_and_freed_concurrently() {
    // Instantiate / step / state get+free / free churn on every thread at
    // once: each short run must equal the same run done alone.
    let vrs: Vec<u32> = OUTPUTS.iter().map(|n| vr(n)).collect();
    let f_z = vr("F_z");
    let short = |k: usize| {
        let mut run = Run::new(k);
        for _ in 0..5 {
            run.step(&vrs, f_z);
        }
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(run.c, &mut s) }, OK);
        assert_eq!(unsafe { fmi2FreeFMUstate(run.c, &mut s) }, OK);
        run.digest
    };
    let expected: Vec<u64> = (0..THREADS * PER_THREAD).map(short).collect();
    std::thread::scope(|scope| {
        for t in 0..THREADS {
            let (short, expected) = (&short, &expected);
            scope.spawn(move || {
                for i in 0..150 {
                    let k = (t * 7 + i) % expected.len();
                    assert_eq!(short(k), expected[k], "thread {t}, run {i}, instance {k}");
                }
            });
        }
    });
}
