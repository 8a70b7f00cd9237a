//! `parse_map` reads a row by where it must end (`width` cells of known terrain, then the
//! line end) and every other row one line at a time: both give the same grid, and the
//! errors name the same lines, whatever the line ends, trailing blanks or faults.

use cosine_astar::movingai::parse_map;
use cosine_astar::Error;

const ROWS: [&str; 4] = ["..@.T", "@....", ".G.S.", "O..W."];

fn expected() -> Vec<bool> {
    ROWS.iter()
        .flat_map(|r| r.bytes().map(|b| matches!(b, b'@' | b'O' | b'T' | b'W')))
        .collect()
}

fn text(rows: &[&str], end: &str, last_end: bool) -> String {
    let mut t = format!(
        "type octile{end}height {}{end}width 5{end}map{end}",
        rows.len()
    );
    for (i, r) in rows.iter().enumerate() {
        t += r;
        if i + 1 < rows.len() || last_end {
            t += end;
        }
    }
    t
}

fn line_of(e: Error) -> usize {
    match e {
        Error::Parse { line, .. } => line,
        other => panic!("not a parse error: {other}"),
    }
}

#[test]
fn every_way_of_writing_the_rows_gives_the_same_grid() {
    for end in ["\n", "\r\n"] {
        for last_end in [true, false] {
            let g = parse_map(&text(&ROWS, end, last_end)).unwrap();
            assert_eq!(g.cells(), expected().as_slice(), "{end:?} {last_end}");
        }
        // Trailing blanks on a row, blank lines after the last one, a BOM.
        let blanks: Vec<String> = ROWS.iter().map(|r| format!("{r}  \t")).collect();
        let blanks: Vec<&str> = blanks.iter().map(|s| s.as_str()).collect();
        let g = parse_map(&text(&blanks, end, true)).unwrap();
        assert_eq!(g.cells(), expected().as_slice());
        let g = parse_map(&(text(&ROWS, end, true) + end + end)).unwrap();
        assert_eq!(g.cells(), expected().as_slice());
        let g = parse_map(&format!("\u{feff}{}", text(&ROWS, end, true))).unwrap();
        assert_eq!(g.cells(), expected().as_slice());
    }
}

#[test]
fn faults_name_their_line() {
    // The header is 4 lines: rows are lines 5 to 8.
    let mut rows = ROWS;
    rows[2] = ".G.X.";
    let e = parse_map(&text(&rows, "\n", true)).unwrap_err();
    assert_eq!(line_of(e), 7);
    // A short row, a long row, a row of multi-byte characters of the right count.
    rows = ROWS;
    rows[1] = "@...";
    assert_eq!(line_of(parse_map(&text(&rows, "\n", true)).unwrap_err()), 6);
    rows[1] = "@.....";
    assert_eq!(
        line_of(parse_map(&text(&rows, "\r\n", true)).unwrap_err()),
        6
    );
    rows[1] = "@..é.";
    let e = parse_map(&text(&rows, "\n", true)).unwrap_err();
    assert_eq!(line_of(e.clone()), 6, "{e}");
    assert!(e.to_string().contains("column 4"), "{e}");
    // A lone carriage return inside a row is not a line end.
    rows[1] = "@.\r..";
    assert_eq!(line_of(parse_map(&text(&rows, "\n", true)).unwrap_err()), 6);
    // A row too many, and a row too few.
    let mut more = ROWS.to_vec();
    more.push(".....");
    let t = text(&more, "\n", true).replace("height 5", "height 4");
    assert_eq!(line_of(parse_map(&t).unwrap_err()), 9);
    let t = text(&ROWS[..3], "\n", true).replace("height 3", "height 4");
    let e = parse_map(&t).unwrap_err();
    assert!(e.to_string().contains("3 rows"), "{e}");
}
