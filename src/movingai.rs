//! Moving AI benchmark files: `.map` grids (read and write) and `.map.scen` scenarios.
//!
//! A `.map` file is a header (`type octile`, `height H`, `width W`, `map`) followed by H
//! rows of W characters. `.`, `G` and `S` are free; `@`, `O`, `T` and `W` are blocked.
//! A scenario file starts with `version 1` and lists one problem a line, tab-separated:
//! bucket, map name, map width, map height, start x, start y, goal x, goal y, optimal
//! length (8-connected, diagonals √2, no corner cutting).

use crate::error::{Error, Result};
use crate::grid::{Grid, Point, MAX_SIDE};

/// The largest `.map` text worth reading: a 4096×4096 map with CRLF line ends
/// (4096 × 4098 bytes, about 16.8 MB) and 64 KiB for its header and blank lines.
/// Readers should refuse a larger input before reading it whole.
pub const MAX_MAP_BYTES: u64 = MAX_SIDE as u64 * (MAX_SIDE as u64 + 2) + 65_536;

/// The largest `.scen` text worth reading: 16 MiB, about 250 000 problems (the Moving AI
/// scenarios hold a few thousand each); every problem is a search.
pub const MAX_SCEN_BYTES: u64 = 16 * 1024 * 1024;

/// `s` fit for a one-line message: control characters (and other characters that do
/// not print, such as a byte-order mark) escaped as `\u{..}`, and cut after `max`
/// characters with "…".
///
/// ```
/// use cosine_astar::movingai::excerpt;
/// assert_eq!(excerpt("a\tb\u{1b}[2J", 60), "a\\tb\\u{1b}[2J");
/// assert_eq!(excerpt(&"x".repeat(100), 5), "xxxxx…");
/// ```
pub fn excerpt(s: &str, max: usize) -> String {
    let mut out = String::new();
    for (i, c) in s.chars().enumerate() {
        if i == max {
            out.push('…');
            break;
        }
        if c.is_control()
            || matches!(c, '\u{feff}' | '\u{200b}'..='\u{200f}' | '\u{2028}'..='\u{202e}')
        {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    out
}

/// How much of an input line an error message repeats.
const ECHO: usize = 60;

/// `text` without a leading UTF-8 byte-order mark.
fn strip_bom(text: &str) -> &str {
    text.strip_prefix('\u{feff}').unwrap_or(text)
}

/// Parses the text of a Moving AI `.map` file. A leading UTF-8 byte-order mark is
/// skipped; what a message repeats of the input is escaped and cut (see [`excerpt`]).
///
/// ```
/// use cosine_astar::movingai::{parse_map, write_map};
/// let text = "type octile\nheight 2\nwidth 3\nmap\n.@.\nT..\n";
/// let grid = parse_map(text).unwrap();
/// assert_eq!((grid.width(), grid.height(), grid.blocked_count()), (3, 2, 2));
/// assert_eq!(write_map(&grid), "type octile\nheight 2\nwidth 3\nmap\n.@.\n@..\n");
/// ```
pub fn parse_map(text: &str) -> Result<Grid> {
    let text = strip_bom(text);
    // A NUL byte (or bytes that are no UTF-8, decoded as U+FFFD) never is in a text map:
    // saying so beats echoing the bytes as escapes. One vectorised pass for a NUL or
    // U+FFFD's first byte (0xEF, which a few other chars share; then the chars are looked
    // for): `str::contains` with both chars decodes every char and cost a 512² map 2.6 M
    // instructions, more than its parse.
    let bytes = text.as_bytes();
    if memchr::memchr2(0, 0xEF, bytes).is_some()
        && (memchr::memchr(0, bytes).is_some() || text.contains('\u{fffd}'))
    {
        return Err(Error::Parse {
            line: 1,
            message: "this is a binary file, not a text .map file (Moving AI maps are plain text)"
                .into(),
        });
    }
    parse_map_text(text)
}

/// [`parse_map`] after the byte-order mark and the look for binary bytes.
fn parse_map_text(text: &str) -> Result<Grid> {
    // Lines with their ends, so that the rows can be read from the byte after the header.
    let mut lines = text.split_inclusive('\n').enumerate();
    let mut offset = 0;
    let mut header_lines = 0;
    let (mut height, mut width) = (None, None);
    let mut typed = false;
    loop {
        let Some((n, line)) = lines.next().map(|(i, raw)| {
            offset += raw.len();
            header_lines = i + 1;
            (i + 1, raw.trim_end())
        }) else {
            return Err(Error::Parse {
                line: text.lines().count() + 1,
                message: "the file ended before the `map` line".into(),
            });
        };
        let mut words = line.split_whitespace();
        match (words.next(), words.next(), words.next()) {
            (None, ..) => {}
            (Some("map"), None, _) => break,
            (Some("type"), Some(_), None) => typed = true,
            (Some(key @ ("height" | "width")), Some(value), None) => {
                let v: u32 = value.parse().map_err(|_| Error::Parse {
                    line: n,
                    message: format!(
                        "expected a whole number after `{key}`, got `{}`",
                        excerpt(value, ECHO)
                    ),
                })?;
                if key == "height" {
                    height = Some(v)
                } else {
                    width = Some(v)
                }
            }
            _ => {
                return Err(Error::Parse {
                    line: n,
                    message: format!(
                        "expected `type octile`, `height N`, `width N` or `map`, got `{}`",
                        excerpt(line, ECHO)
                    ),
                })
            }
        }
    }
    let missing = |what: &str| Error::Parse {
        line: 1,
        message: format!("the header has no `{what}` line"),
    };
    if !typed {
        return Err(missing("type"));
    }
    let height = height.ok_or_else(|| missing("height"))?;
    let width = width.ok_or_else(|| missing("width"))?;
    let mut grid = Grid::new(width, height)?;
    let mut blocked = Vec::with_capacity(grid.len());
    let mut rows = 0;
    // Appends a row's walls and says whether every byte was known terrain (if not,
    // appends nothing): one pass of comparisons without branches, which the compiler
    // turns into vector instructions (many bytes an instruction; a pass to check and a
    // pass to convert cost twice as much).
    // A row of `.` and `@` only (most maps) first, two comparisons a byte, then any
    // known terrain.
    let push_known = |blocked: &mut Vec<bool>, row: &[u8]| {
        let start = blocked.len();
        blocked.resize(start + row.len(), false);
        let mut unknown = 0u8;
        for (d, &b) in blocked[start..].iter_mut().zip(row) {
            let wall = b == b'@';
            *d = wall;
            unknown |= u8::from(!(wall | (b == b'.')));
        }
        if unknown != 0 {
            unknown = 0;
            for (d, &b) in blocked[start..].iter_mut().zip(row) {
                let wall = (b == b'@') | (b == b'O') | (b == b'T') | (b == b'W');
                *d = wall;
                unknown |= u8::from(!(wall | (b == b'.') | (b == b'G') | (b == b'S')));
            }
        }
        if unknown != 0 {
            blocked.truncate(start);
        }
        unknown == 0
    };
    let w = width as usize;
    let mut rest = &text[offset..];
    let mut n = header_lines;
    while !rest.is_empty() {
        n += 1;
        // The usual row: `width` cells of known terrain, ASCII, then "\n" or "\r\n":
        // found where it must end, without a search for the line's end (a row of known
        // terrain holds no line end), read as bytes.
        let b = rest.as_bytes();
        if rows < height && b.len() > w {
            let end = match b[w] {
                b'\n' => Some(w + 1),
                b'\r' if b.get(w + 1) == Some(&b'\n') => Some(w + 2),
                _ => None,
            };
            if let Some(end) = end.filter(|_| push_known(&mut blocked, &b[..w])) {
                rows += 1;
                rest = &rest[end..];
                continue;
            }
        }
        // Anything else, one line at a time: the path below names the fault.
        let (raw, tail) = match rest.find('\n') {
            Some(i) => rest.split_at(i + 1),
            None => (rest, ""),
        };
        rest = tail;
        let line = raw.trim_end();
        if rows == height {
            if line.is_empty() {
                continue;
            }
            return Err(Error::Parse {
                line: n,
                message: format!("the map has more than the {height} rows its header gives"),
            });
        }
        if line.len() == w && push_known(&mut blocked, line.as_bytes()) {
            rows += 1;
            continue;
        }
        let count = line.chars().count();
        if count != width as usize {
            return Err(Error::Parse {
                line: n,
                message: format!("expected a row of {width} cells, got {count}"),
            });
        }
        for (col, ch) in line.chars().enumerate() {
            blocked.push(match ch {
                '.' | 'G' | 'S' => false,
                '@' | 'O' | 'T' | 'W' => true,
                other => {
                    return Err(Error::Parse {
                        line: n,
                        message: format!(
                            "unknown terrain `{}` in column {}: expected one of . G S @ O T W",
                            excerpt(other.encode_utf8(&mut [0; 4]), ECHO),
                            col + 1
                        ),
                    })
                }
            });
        }
        rows += 1;
    }
    if rows < height {
        return Err(Error::Parse {
            line: text.lines().count() + 1,
            message: format!("the map has {rows} rows, its header says {height}"),
        });
    }
    grid = Grid::from_cells(width, height, blocked)?;
    Ok(grid)
}

/// The Moving AI `.map` text of `grid` (`.` free, `@` blocked).
pub fn write_map(grid: &Grid) -> String {
    let (w, h) = (grid.width() as usize, grid.height() as usize);
    let mut out = String::with_capacity(40 + (w + 1) * h);
    out += &format!("type octile\nheight {h}\nwidth {w}\nmap\n");
    for row in grid.cells().chunks(w) {
        out.extend(row.iter().map(|&b| if b { '@' } else { '.' }));
        out.push('\n');
    }
    out
}

/// One problem of a scenario file.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Problem {
    /// The bucket (difficulty group) of the problem.
    pub bucket: u32,
    /// The map file the problem is on, as named in the scenario.
    pub map: String,
    /// The map's width as given in the scenario.
    pub width: u32,
    /// The map's height as given in the scenario.
    pub height: u32,
    /// Start cell.
    pub start: Point,
    /// Goal cell.
    pub goal: Point,
    /// The reference optimal length (8-connected octile).
    pub optimal: f64,
}

impl Problem {
    /// Checks that the problem's map size is `grid`'s. (Its endpoints were checked
    /// against that size by [`parse_scen`]; whether they are free is the planner's check.)
    pub fn check_map(&self, grid: &Grid) -> Result<()> {
        if (grid.width(), grid.height()) != (self.width, self.height) {
            return Err(Error::Size(format!(
                "the scenario gives {} as {}×{}, but the map is {}×{}",
                excerpt(&self.map, ECHO),
                self.width,
                self.height,
                grid.width(),
                grid.height()
            )));
        }
        Ok(())
    }
}

/// `str::trim`, with a shortcut for a field that starts and ends with a visible ASCII
/// character (never white space, so `trim` would return it whole): the usual case.
#[inline]
fn trim(s: &str) -> &str {
    match s.as_bytes() {
        [first, .., last] if first.is_ascii_graphic() && last.is_ascii_graphic() => s,
        [only] if only.is_ascii_graphic() => s,
        _ => s.trim(),
    }
}

/// Parses the text of a Moving AI `.scen` file (a leading byte-order mark is skipped).
///
/// ```
/// use cosine_astar::movingai::parse_scen;
/// let problems = parse_scen("version 1\n0\tm.map\t4\t4\t0\t0\t3\t1\t3.41421356\n").unwrap();
/// assert_eq!(problems[0].goal.x, 3);
/// ```
pub fn parse_scen(text: &str) -> Result<Vec<Problem>> {
    let text = strip_bom(text);
    let mut lines = text.lines().enumerate().map(|(i, l)| (i + 1, l.trim_end()));
    match lines.next() {
        Some((_, l))
            if l.split_whitespace().collect::<Vec<_>>() == ["version", "1"]
                || l.split_whitespace().collect::<Vec<_>>() == ["version", "1.0"] => {}
        other => {
            return Err(Error::Parse {
                line: 1,
                message: format!(
                    "expected `version 1`, got `{}`",
                    excerpt(other.map(|(_, l)| l).unwrap_or(""), ECHO)
                ),
            })
        }
    }
    let mut problems = Vec::new();
    for (n, line) in lines {
        if line.trim().is_empty() {
            continue;
        }
        // The nine fields, in place (no vector per line); `count` counts them all. The
        // tabs are found by one pass over the bytes (as `line.split('\t')`, whose search
        // per field costs more than these short fields' bytes); a tab is ASCII, so each
        // piece starts and ends on a character boundary.
        let mut fields = [""; 9];
        let mut count = 0;
        let bytes = line.as_bytes();
        let mut start = 0;
        for i in 0..=bytes.len() {
            if bytes.get(i).is_none_or(|&b| b == b'\t') {
                if let Some(slot) = fields.get_mut(count) {
                    *slot = &line[start..i];
                }
                count += 1;
                start = i + 1;
            }
        }
        if count != 9 {
            return Err(Error::Parse {
                line: n,
                message: format!(
                    "expected 9 tab-separated fields (bucket, map, width, height, start x, start y, goal x, goal y, optimal length), got {count}"
                ),
            });
        }
        let int = |i: usize, what: &str| -> Result<u32> {
            trim(fields[i]).parse().map_err(|_| Error::Parse {
                line: n,
                message: format!(
                    "expected a whole number for {what}, got `{}`",
                    excerpt(fields[i], ECHO)
                ),
            })
        };
        let problem = Problem {
            bucket: int(0, "the bucket")?,
            map: trim(fields[1]).to_string(),
            width: int(2, "the width")?,
            height: int(3, "the height")?,
            start: Point::new(int(4, "start x")?, int(5, "start y")?),
            goal: Point::new(int(6, "goal x")?, int(7, "goal y")?),
            optimal: match trim(fields[8]).parse::<f64>() {
                Ok(v) if v.is_finite() && v >= 0.0 => v,
                _ => {
                    return Err(Error::Parse {
                        line: n,
                        message: format!(
                            "expected a length ≥ 0 for the optimal length, got `{}`",
                            excerpt(fields[8], ECHO)
                        ),
                    })
                }
            },
        };
        for (p, role) in [(problem.start, "start"), (problem.goal, "goal")] {
            if p.x >= problem.width || p.y >= problem.height {
                return Err(Error::Parse {
                    line: n,
                    message: format!(
                        "{role} {p} lies outside the {}×{} map",
                        problem.width, problem.height
                    ),
                });
            }
        }
        problems.push(problem);
    }
    Ok(problems)
}
