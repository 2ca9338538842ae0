//! `tailboom sweep --sample` (seeded Monte Carlo cases) and the chunk runner the Dask path uses
//! (`--cases-out`, `--rows-out`): their rows are `tailboom sweep`'s, byte for byte.

mod common;

use common::{dir, refused, run, s, tailboom};
use std::path::Path;

const SHORT: [&str; 2] = ["--duration", "0.5"];

fn text(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

const SAMPLE: [&str; 9] = [
    "--sample",
    "12",
    "--dist",
    "zeta=uniform(0.0005,0.005)",
    "--dist",
    "gamma=normal(-0.03,0.004)",
    "--lhs",
    "--seed",
    "5",
];

#[test]
fn a_seeded_sample_is_reproducible_and_its_cases_file_runs_the_same() {
    let d = dir("seeded");
    let (a, b, c) = (d.join("a"), d.join("b"), d.join("c"));
    tailboom(&[&["sweep", "--out", s(&a)][..], &SAMPLE, &SHORT].concat());
    tailboom(&[&["sweep", "--out", s(&b)][..], &SAMPLE, &SHORT].concat());
    let sweep = text(&a.join("sweep.csv"));
    assert_eq!(sweep, text(&b.join("sweep.csv")));
    let lines: Vec<&str> = sweep.lines().collect();
    assert_eq!(lines.len(), 13);
    assert!(lines[0].starts_with("zeta,gamma,peak_tip_w,"));
    assert!(lines[1..].iter().all(|l| l.ends_with(',')), "a case failed: {sweep}");
    assert!(!a.join("sweep_map.png").exists(), "scattered draws make no map unless --map");

    // --cases-out writes the drawn cases and prints sweep.csv's header; running that file gives the same rows
    let cases = d.join("cases.csv");
    let header = tailboom(&[&["sweep", "--cases-out", s(&cases)][..], &SAMPLE, &SHORT].concat());
    assert_eq!(header.trim_end(), lines[0]);
    assert_eq!(text(&cases).lines().count(), 13);
    tailboom(&[&["sweep", "--cases", s(&cases), "--out", s(&c)][..], &SHORT].concat());
    assert_eq!(text(&c.join("sweep.csv")), sweep);

    // another seed, other cases
    let other = d.join("other.csv");
    let reseeded: Vec<&str> = SAMPLE.iter().map(|&x| if x == "5" { "6" } else { x }).collect();
    tailboom(&[&["sweep", "--cases-out", s(&other)][..], &reseeded].concat());
    assert_ne!(text(&other), text(&cases));
    std::fs::remove_dir_all(d).ok();
}

#[test]
fn rows_out_writes_the_rows_of_sweep_in_case_order() {
    let d = dir("rows");
    let cases = d.join("cases.csv");
    // zeta = 2 is refused by the FMU: a row with its error, in its place
    std::fs::write(&cases, "gamma,zeta\n-0.045,0.001\n-0.0374,0\n-0.03,2\n-0.02914,0.003\n-0.02,0\n").unwrap();
    let out = d.join("out");
    tailboom(&[&["sweep", "--cases", s(&cases), "--jobs", "2", "--out", s(&out)][..], &SHORT].concat());
    let rows = d.join("rows.csv");
    let said = run(&[&["sweep", "--cases", s(&cases), "--jobs", "2", "--rows-out", s(&rows)][..], &SHORT].concat());
    assert!(said.status.success());
    let stderr = String::from_utf8_lossy(&said.stderr);
    assert!(stderr.contains("tailboom rows: 5 cases (1 failed), work "), "{stderr}");
    let sweep = text(&out.join("sweep.csv"));
    assert_eq!(text(&rows), sweep);
    assert!(sweep.lines().nth(3).unwrap().contains("zeta = 2 is invalid"));
    // to stdout, the same bytes and nothing else
    let stdout = tailboom(&[&["sweep", "--cases", s(&cases), "--jobs", "1", "--rows-out", "-"][..], &SHORT].concat());
    assert_eq!(stdout, sweep);
    std::fs::remove_dir_all(d).ok();
}

#[test]
fn a_bad_sample_is_an_error_before_anything_runs() {
    let d = dir("bad");
    for (bad, said) in [
        (&["--sample", "3", "--dist", "zetaa=uniform(0,0.1)"][..], "zetaa"),
        (&["--sample", "3", "--dist", "zeta=uniform(0.1,0)"][..], "LO < HI"),
        (&["--sample", "3", "--dist", "zeta=lognormal(0,1)"][..], "unknown distribution"),
        (&["--sample", "3", "--dist", "rotor.N=normal(4,1)"][..], "not a Real parameter"),
        (&["--sample", "3"][..], "at least one --dist"),
        (&["--dist", "zeta=uniform(0,0.1)"][..], "go with --sample"),
        (&["--sample", "3", "--dist", "zeta=uniform(0,0.1)", "--grid", "gamma=0,1"][..], "give one of"),
    ] {
        let err = refused(&[&["sweep", "--out", s(&d)][..], bad].concat());
        assert!(err.contains(said), "{bad:?}: {err}");
        assert!(!d.join("sweep.csv").exists(), "{bad:?} ran");
    }
    std::fs::remove_dir_all(d).ok();
}

#[test]
fn serve_answers_chunk_after_chunk_with_the_rows_of_sweep() {
    use std::io::{BufRead, Read, Write};
    let d = dir("serve");
    let cases = "gamma,zeta\n-0.045,0.001\n-0.03,2\n-0.02914,0.003\n";
    std::fs::write(d.join("cases.csv"), cases).unwrap();
    let out = d.join("out");
    tailboom(&[&["sweep", "--cases", s(&d.join("cases.csv")), "--out", s(&out)][..], &SHORT].concat());
    let sweep = text(&out.join("sweep.csv"));
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_tailboom"))
        .args([&["sweep", "--serve", "--jobs", "1"][..], &SHORT].concat())
        .current_dir(common::root())
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let mut input = child.stdin.take().unwrap();
    let mut output = std::io::BufReader::new(child.stdout.take().unwrap());
    let mut ask = |chunk: &str| {
        write!(input, "chunk {}\n{chunk}", chunk.len()).unwrap();
        input.flush().unwrap();
        let mut head = String::new();
        output.read_line(&mut head).unwrap();
        let fields: Vec<String> = head.split_whitespace().map(String::from).collect();
        let mut body = vec![0; fields[1].parse().unwrap()];
        output.read_exact(&mut body).unwrap();
        (fields, String::from_utf8(body).unwrap())
    };
    let (head, rows) = ask(cases);
    assert_eq!((head[0].as_str(), head[2].as_str(), head[3].as_str()), ("rows", "3", "1"));
    assert_eq!(rows, sweep);
    // a misspelt column: an error for that chunk, and the process serves the next one
    let (head, message) = ask("zetaa\n1\n");
    assert_eq!(head[0], "error");
    assert!(message.contains("zetaa"), "{message}");
    let lines: Vec<&str> = sweep.lines().collect();
    let (_, rows) = ask("gamma,zeta\n-0.02914,0.003\n");
    assert_eq!(rows, format!("{}\n{}\n", lines[0], lines[3]));
    drop(ask);
    drop(input);
    assert!(child.wait().unwrap().success(), "--serve ends cleanly at the end of its input");
    std::fs::remove_dir_all(d).ok();
}
