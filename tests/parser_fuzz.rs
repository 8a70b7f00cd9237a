//! Random bytes, and random near-valid files, fed to the `.map` and `.scen` parsers: they
//! never panic, and every error is one printable line that repeats at most a short,
//! escaped excerpt of the input.
//!
//! `./tasks.sh test` runs the default number of cases (a few seconds); for a longer run:
//! `PROPTEST_CASES=200000 cargo test --release --test parser_fuzz`.

// Native only: `wasm-pack test` compiles every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use cosine_astar::movingai::{parse_map, parse_scen, write_map};
use cosine_astar::Error;
use proptest::prelude::*;

/// The error is one line without control characters and of bounded length.
fn check_error(e: &Error) -> Result<(), TestCaseError> {
    let m = e.to_string();
    prop_assert!(
        !m.chars().any(char::is_control),
        "control character in {m:?}"
    );
    prop_assert!(
        m.chars().count() < 400,
        "{} characters: {m:?}",
        m.chars().count()
    );
    Ok(())
}

/// Bytes, mostly from the alphabet the parsers look at, so that they get far.
fn bytes() -> impl Strategy<Value = Vec<u8>> {
    let useful = prop_oneof![
        4 => prop::sample::select(b".@TGSOW \t\n\r0123456789xmapheighwdtyocvrsn-+.e".to_vec()),
        1 => any::<u8>(),
    ];
    prop::collection::vec(useful, 0..400)
}

/// A well-formed map text with one random edit (a byte changed, inserted or removed).
fn near_map() -> impl Strategy<Value = String> {
    (
        1u32..12,
        1u32..12,
        any::<u64>(),
        any::<usize>(),
        any::<u8>(),
        0u8..3,
        any::<bool>(),
    )
        .prop_map(|(w, h, seed, at, byte, edit, bom)| {
            let grid = cosine_astar::grid::Grid::random(w, h, 0.3, seed, &[])
                .unwrap_or_else(|_| cosine_astar::grid::Grid::new(w, h).unwrap());
            let mut b = write_map(&grid).into_bytes();
            let at = at % (b.len() + 1);
            match edit {
                0 if at < b.len() => b[at] = byte,
                1 => b.insert(at, byte),
                _ if at < b.len() => {
                    b.remove(at);
                }
                _ => {}
            }
            let mut s = String::from_utf8_lossy(&b).into_owned();
            if bom {
                s.insert(0, '\u{feff}');
            }
            s
        })
}

/// A well-formed scenario line or a random mutation of one.
fn near_scen() -> impl Strategy<Value = String> {
    let field = prop_oneof![
        Just(String::new()),
        (0u64..5000).prop_map(|v| v.to_string()),
        Just("-1".to_string()),
        Just("99999999999".to_string()),
        Just("1.5".to_string()),
        Just("nan".to_string()),
        Just("inf".to_string()),
        "[ -~]{0,12}",
        "\\PC{0,6}",
    ];
    prop::collection::vec(prop::collection::vec(field, 7..11), 0..6).prop_map(|lines| {
        let mut s = String::from("version 1\n");
        for f in lines {
            s += &f.join("\t");
            s.push('\n');
        }
        s
    })
}

proptest! {
    #[test]
    fn random_bytes_never_panic_the_map_parser(b in bytes()) {
        let text = String::from_utf8_lossy(&b);
        if let Err(e) = parse_map(&text) {
            check_error(&e)?;
        }
    }

    #[test]
    fn random_bytes_never_panic_the_scen_parser(b in bytes()) {
        let text = String::from_utf8_lossy(&b);
        if let Err(e) = parse_scen(&text) {
            check_error(&e)?;
        }
        // Behind a valid first line too.
        if let Err(e) = parse_scen(&format!("version 1\n{text}")) {
            check_error(&e)?;
        }
    }

    #[test]
    fn near_valid_maps_parse_or_fail_cleanly(text in near_map()) {
        match parse_map(&text) {
            // What parses writes back to text that parses to the same grid.
            Ok(grid) => prop_assert_eq!(parse_map(&write_map(&grid)).unwrap(), grid),
            Err(e) => check_error(&e)?,
        }
    }

    #[test]
    fn near_valid_scenarios_parse_or_fail_cleanly(text in near_scen()) {
        match parse_scen(&text) {
            Ok(problems) => {
                for p in problems {
                    prop_assert!(p.start.x < p.width && p.start.y < p.height);
                    prop_assert!(p.goal.x < p.width && p.goal.y < p.height);
                    prop_assert!(p.optimal.is_finite() && p.optimal >= 0.0);
                }
            }
            Err(e) => check_error(&e)?,
        }
    }
}

/// The fields of a scenario line as `parse_scen` read them before it split them in place:
/// `split('\t')` into a vector, each field `trim`med (the reference for the property below).
fn reference_fields(text: &str) -> Vec<Option<Vec<String>>> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    text.lines()
        .skip(1)
        .map(str::trim_end)
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let fields: Vec<&str> = l.split('\t').collect();
            (fields.len() == 9).then(|| fields.iter().map(|f| f.trim().to_string()).collect())
        })
        .collect()
}

proptest! {
    /// `parse_scen` reads the fields exactly as the reference does: a file parses when
    /// every line has nine fields that are numbers where numbers belong, and then to the
    /// reference's values; a line of another field count is an error naming that count.
    #[test]
    fn scenario_fields_are_split_and_trimmed_as_before(text in near_scen(), pad in "[ \t\u{a0}\u{3000}]{0,2}") {
        let text = text.replace("\t1\t", &format!("\t{pad}1{pad}\t"));
        let expected = reference_fields(&text);
        match parse_scen(&text) {
            Ok(problems) => {
                prop_assert_eq!(problems.len(), expected.len());
                for (p, f) in problems.iter().zip(&expected) {
                    let f = f.as_ref().expect("a line of 9 fields");
                    prop_assert_eq!(&p.map, &f[1]);
                    prop_assert_eq!(p.bucket, f[0].parse::<u32>().unwrap());
                    prop_assert_eq!(p.start.x, f[4].parse::<u32>().unwrap());
                    prop_assert_eq!(p.goal.y, f[7].parse::<u32>().unwrap());
                    prop_assert_eq!(p.optimal, f[8].parse::<f64>().unwrap());
                }
            }
            Err(e) => {
                let m = e.to_string();
                if let Some(bad) = expected.iter().position(Option::is_none) {
                    if m.contains("tab-separated fields") {
                        let line = text.strip_prefix('\u{feff}').unwrap_or(&text).lines().skip(1)
                            .map(str::trim_end).filter(|l| !l.trim().is_empty()).nth(bad).unwrap();
                        let count = line.split('\t').count();
                        prop_assert!(m.ends_with(&format!("got {count}")), "{m}");
                    }
                }
                check_error(&e)?;
            }
        }
    }
}

/// A scenario file of valid lines (endpoints inside the map, padded fields), in which each
/// field may be replaced by a near-miss: the files the property below accepts are common.
fn mostly_valid_scen() -> impl Strategy<Value = String> {
    let pad = "[ \t\u{a0}\u{3000}]{0,1}";
    let line = (
        (0u32..100, "[a-z]{1,6}\\.map", 1u32..600, 1u32..600),
        (
            any::<u32>(),
            any::<u32>(),
            any::<u32>(),
            any::<u32>(),
            0.0f64..1e4,
        ),
        prop::collection::vec((0usize..40, "[ -~]{0,3}"), 0..2),
        pad,
    )
        .prop_map(|((bucket, map, w, h), (sx, sy, gx, gy, len), edits, pad)| {
            let mut f = [
                bucket.to_string(),
                map,
                w.to_string(),
                h.to_string(),
                (sx % w).to_string(),
                (sy % h).to_string(),
                (gx % w).to_string(),
                (gy % h).to_string(),
                len.to_string(),
            ];
            // A near-miss: a field replaced (a tab inside it changes the field count).
            for (at, junk) in edits {
                if let Some(field) = f.get_mut(at) {
                    *field = junk;
                }
            }
            f.iter()
                .map(|v| format!("{pad}{v}{pad}"))
                .collect::<Vec<_>>()
                .join("\t")
        });
    prop::collection::vec(line, 0..5).prop_map(|lines| {
        let mut s = String::from("version 1\n");
        for l in lines {
            s += &l;
            s.push('\n');
        }
        s
    })
}

/// Whether a scenario file is valid by the plain reading of the format (the parser before
/// its one-pass field split): every line nine `split('\t')` fields, `trim`med, the numbers
/// parse, the length is finite and ≥ 0, and both endpoints lie inside the map.
fn reference_accepts(text: &str) -> bool {
    reference_fields(text).iter().all(|line| {
        let Some(f) = line else { return false };
        let int = |i: usize| f[i].parse::<u32>().ok();
        let (Some(_), Some(w), Some(h), Some(sx), Some(sy), Some(gx), Some(gy)) =
            (int(0), int(2), int(3), int(4), int(5), int(6), int(7))
        else {
            return false;
        };
        let len_ok = f[8].parse::<f64>().is_ok_and(|v| v.is_finite() && v >= 0.0);
        len_ok && sx < w && gx < w && sy < h && gy < h
    })
}

proptest! {
    /// `parse_scen` accepts exactly the files the plain reading accepts, with its values.
    #[test]
    fn scenario_files_are_accepted_exactly_as_before(text in mostly_valid_scen()) {
        let expected = reference_fields(&text);
        match parse_scen(&text) {
            Ok(problems) => {
                prop_assert!(reference_accepts(&text), "accepted a file the reference rejects: {text:?}");
                prop_assert_eq!(problems.len(), expected.len());
                for (p, f) in problems.iter().zip(&expected) {
                    let f = f.as_ref().expect("a line of 9 fields");
                    prop_assert_eq!(
                        (p.bucket, p.map.as_str(), p.width, p.height),
                        (f[0].parse::<u32>().unwrap(), f[1].as_str(), f[2].parse::<u32>().unwrap(), f[3].parse::<u32>().unwrap())
                    );
                    prop_assert_eq!(
                        (p.start.x, p.start.y, p.goal.x, p.goal.y),
                        (f[4].parse::<u32>().unwrap(), f[5].parse::<u32>().unwrap(), f[6].parse::<u32>().unwrap(), f[7].parse::<u32>().unwrap())
                    );
                    prop_assert_eq!(p.optimal, f[8].parse::<f64>().unwrap());
                }
            }
            Err(e) => {
                prop_assert!(!reference_accepts(&text), "rejected a valid file ({e}): {text:?}");
                check_error(&e)?;
            }
        }
    }
}

/// The mostly valid files are valid often enough for the property above to test acceptance.
#[test]
fn mostly_valid_files_are_often_valid() {
    use proptest::strategy::ValueTree;
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    let strategy = mostly_valid_scen();
    let (mut valid, mut nonempty_valid) = (0, 0);
    for _ in 0..400 {
        let text = strategy.new_tree(&mut runner).unwrap().current();
        if reference_accepts(&text) {
            valid += 1;
            if text.lines().count() > 1 {
                nonempty_valid += 1;
            }
        }
    }
    assert!(
        valid > 100 && nonempty_valid > 50,
        "{valid} valid, {nonempty_valid} with lines, of 400"
    );
}

/// Fields padded with white space, ASCII or not, are trimmed as `str::trim` does.
#[test]
fn padded_scenario_fields_are_trimmed() {
    let text = "version 1\n 7 \t m.map\u{3000}\t4\t4\t\u{a0}0\t0\t3\t1\t3.5 \n\n2\tb.map\t4\t4\t1\t2\t3\t0\t1e0\r\n";
    let p = parse_scen(text).unwrap();
    assert_eq!(p.len(), 2);
    assert_eq!(
        (p[0].bucket, p[0].map.as_str(), p[0].start.x, p[0].optimal),
        (7, "m.map", 0, 3.5)
    );
    assert_eq!(
        (p[1].map.as_str(), p[1].start.y, p[1].optimal),
        ("b.map", 2, 1.0)
    );
    let e = parse_scen("version 1\n0\tm\t4\t4\t0\t0\t3\t1\t3\tx\ty\n").unwrap_err();
    assert!(e.to_string().ends_with("got 11"), "{e}");
}

#[test]
fn a_byte_order_mark_is_skipped() {
    let grid = parse_map("\u{feff}type octile\nheight 1\nwidth 2\nmap\n.@\n").unwrap();
    assert_eq!(grid.blocked_count(), 1);
    let p = parse_scen("\u{feff}version 1\n0\tm.map\t2\t1\t0\t0\t1\t0\t1\n").unwrap();
    assert_eq!(p.len(), 1);
}
