//! Moving AI `.map` and `.scen` files, well-formed and malformed.

// Native only: `wasm-pack test` compiles every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use cosine_astar::grid::{Grid, Point};
use cosine_astar::movingai::{parse_map, parse_scen, write_map};
use cosine_astar::Error;

const MAP: &str = "type octile\r\nheight 3\r\nwidth 4\r\nmap\r\n.G@S\r\nOTW.\r\n....\r\n";

#[test]
fn reads_every_terrain_and_crlf() {
    let g = parse_map(MAP).unwrap();
    assert_eq!((g.width(), g.height()), (4, 3));
    let blocked: Vec<bool> = g.cells().to_vec();
    assert_eq!(
        blocked,
        [false, false, true, false, true, true, true, false, false, false, false, false]
    );
}

#[test]
fn write_then_read_is_the_identity() {
    let keep = [Point::new(0, 0), Point::new(29, 19)];
    let g = Grid::random(30, 20, 0.3, 9, &keep).unwrap();
    assert_eq!(parse_map(&write_map(&g)).unwrap(), g);
}

fn parse_error(text: &str) -> (usize, String) {
    match parse_map(text) {
        Err(Error::Parse { line, message }) => (line, message),
        other => panic!("expected a parse error, got {other:?}"),
    }
}

#[test]
fn malformed_maps_name_the_line_and_what_was_expected() {
    let (line, m) = parse_error("type octile\nheight 2\nwidth 3\nmap\n...\n.x.\n");
    assert_eq!(line, 6);
    assert!(m.contains("unknown terrain `x` in column 2"), "{m}");

    let (line, m) = parse_error("type octile\nheight 2\nwidth 3\nmap\n...\n..\n");
    assert_eq!(line, 6);
    assert!(m.contains("expected a row of 3 cells, got 2"), "{m}");

    let (line, m) = parse_error("type octile\nheight 2\nwidth 3\nmap\n...\n");
    assert_eq!(line, 6);
    assert!(m.contains("has 1 rows, its header says 2"), "{m}");

    let (line, m) = parse_error("type octile\nheight two\nwidth 3\nmap\n");
    assert_eq!(line, 2);
    assert!(m.contains("expected a whole number after `height`"), "{m}");

    let (_, m) = parse_error("type octile\nwidth 3\nmap\n...\n");
    assert!(m.contains("no `height` line"), "{m}");

    let (line, m) = parse_error("type octile\nheight 1\nwidth 3\nmap\n...\n...\n");
    assert_eq!(line, 6);
    assert!(m.contains("more than the 1 rows"), "{m}");

    let (line, m) = parse_error("hello\n");
    assert_eq!(line, 1);
    assert!(m.contains("expected `type octile`"), "{m}");

    let (_, m) = parse_error("type octile\nheight 1\nwidth 1\n");
    assert!(m.contains("ended before the `map` line"), "{m}");

    assert!(matches!(
        parse_map("type octile\nheight 0\nwidth 3\nmap\n"),
        Err(Error::Size(_))
    ));
    assert!(matches!(
        parse_map("type octile\nheight 5000\nwidth 3\nmap\n"),
        Err(Error::Size(_))
    ));
}

#[test]
fn reads_scenarios() {
    let text = "version 1\n0\tarena.map\t4\t3\t0\t0\t3\t2\t3.82842712\n\n1\tarena.map\t4\t3\t3\t0\t0\t2\t4.41421356\n";
    let p = parse_scen(text).unwrap();
    assert_eq!(p.len(), 2);
    assert_eq!(p[1].bucket, 1);
    assert_eq!(p[1].map, "arena.map");
    assert_eq!(
        (p[1].start, p[1].goal),
        (Point::new(3, 0), Point::new(0, 2))
    );
    assert!((p[0].optimal - 3.82842712).abs() < 1e-12);
    let grid = Grid::new(4, 3).unwrap();
    assert!(p[0].check_map(&grid).is_ok());
    let e = p[0].check_map(&Grid::new(5, 3).unwrap()).unwrap_err();
    assert!(e.to_string().contains("as 4×3, but the map is 5×3"), "{e}");
}

#[test]
fn malformed_scenarios_name_the_line() {
    let cases = [
        ("version 2\n", 1, "expected `version 1`"),
        (
            "version 1\n0\ta.map\t4\t3\t0\t0\t3\n",
            2,
            "expected 9 tab-separated fields",
        ),
        (
            "version 1\n0\ta.map\t4\t3\t0\tzero\t3\t2\t1\n",
            2,
            "start y",
        ),
        (
            "version 1\n0\ta.map\t4\t3\t0\t0\t3\t2\tfar\n",
            2,
            "optimal length",
        ),
        (
            "version 1\n0\ta.map\t4\t3\t0\t0\t4\t2\t1\n",
            2,
            "goal (4, 2) lies outside",
        ),
    ];
    for (text, want_line, want) in cases {
        match parse_scen(text) {
            Err(Error::Parse { line, message }) => {
                assert_eq!(line, want_line, "{text:?}");
                assert!(message.contains(want), "{message}");
            }
            other => panic!("{text:?}: expected a parse error, got {other:?}"),
        }
    }
}

#[test]
fn a_binary_file_is_called_one_and_its_bytes_are_not_echoed() {
    // NUL bytes, and bytes that are no UTF-8 (read as U+FFFD), as a browser's File.text() gives them.
    for text in [
        "\0\u{1}\u{2}\u{3}\u{fffd}\u{fffd}\0\n\r",
        "type octile\nheight 1\nwidth 1\nmap\n\0\n",
        // Where the rest of the file would parse: in the `type` word, which takes any word.
        "type oc\0tile\nheight 1\nwidth 1\nmap\n.\n",
        "type oc\u{fffd}tile\nheight 1\nwidth 1\nmap\n.\n",
    ] {
        let (line, message) = parse_error(text);
        assert_eq!(line, 1, "{message}");
        assert!(
            message.contains("binary file, not a text .map"),
            "{message}"
        );
        assert!(!message.contains("\\u{"), "{message}");
    }
    // Other chars whose UTF-8 starts with U+FFFD's first byte (0xEF) are text.
    assert!(parse_map("type oc\u{f000}tile\nheight 1\nwidth 1\nmap\n.\n").is_ok());
}
