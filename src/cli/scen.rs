//! `cosine-astar scen`: every problem of a Moving AI scenario file.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

use clap::{Args, ValueEnum};
use cosine_astar::admissible::{admissibility, reads_endpoints, Admissibility};
use cosine_astar::grid::Neighborhood;
use cosine_astar::movingai::{parse_scen, MAX_SCEN_BYTES};
use cosine_astar::planner::{plan_shared, Planned, PlannerOptions};
use cosine_astar::search::StepSearch;
use cosine_astar::{Error, Result};
use serde::Serialize;

use super::{emit, excerpt, finish, load_map, read_file, PlannerArgs};

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum Format {
    Jsonl,
    Text,
}

/// One problem's result, one JSON line. The keys are in alphabetical order, the order
/// of a JSON object map.
#[derive(Serialize)]
struct Record {
    admissible: bool,
    expanded: u64,
    found: bool,
    goal: [u32; 2],
    length: Option<f64>,
    micros: f64,
    problem: usize,
    reference: f64,
    start: [u32; 2],
}

impl Record {
    /// The record as one JSON line (with its newline) in `out`, replacing what was there:
    /// exactly the text `serde_json::to_string` gives (tests compare them), written
    /// without serialising the keys each time. The numbers go through serde_json's own
    /// writers, so they are formatted as it formats them.
    fn write_line(&self, out: &mut Vec<u8>) {
        fn number(out: &mut Vec<u8>, value: &impl Serialize) {
            // A number (or `null`) written into memory: serde_json fails only on I/O
            // errors and on map keys, neither possible here.
            let _ = serde_json::to_writer(&mut *out, value);
        }
        out.clear();
        out.extend_from_slice(if self.admissible {
            b"{\"admissible\":true,\"expanded\":"
        } else {
            b"{\"admissible\":false,\"expanded\":"
        });
        number(out, &self.expanded);
        out.extend_from_slice(if self.found {
            b",\"found\":true,\"goal\":["
        } else {
            b",\"found\":false,\"goal\":["
        });
        number(out, &self.goal[0]);
        out.push(b',');
        number(out, &self.goal[1]);
        out.extend_from_slice(b"],\"length\":");
        number(out, &self.length);
        out.extend_from_slice(b",\"micros\":");
        number(out, &self.micros);
        out.extend_from_slice(b",\"problem\":");
        number(out, &self.problem);
        out.extend_from_slice(b",\"reference\":");
        number(out, &self.reference);
        out.extend_from_slice(b",\"start\":[");
        number(out, &self.start[0]);
        out.push(b',');
        number(out, &self.start[1]);
        out.extend_from_slice(b"]}\n");
    }
}

/// Arguments of `scen`.
#[derive(Debug, Args)]
pub struct ScenArgs {
    /// The Moving AI scenario file (.scen).
    #[arg(value_name = "FILE.scen")]
    scen: PathBuf,
    /// The map to use [default: the map the scenario names, looked up beside the scenario].
    #[arg(long, value_name = "FILE.map")]
    map: Option<PathBuf>,
    #[command(flatten)]
    planner: PlannerArgs,
    /// Output: one JSON object per problem (jsonl) or a text line per problem. JSON keys:
    /// problem (0-based index of the problem in the file, blank lines and the version
    /// line not counted), start, goal, found, length, reference, expanded, micros, and
    /// admissible (whether the planner is guaranteed optimal on that problem).
    #[arg(long, value_enum, default_value = "jsonl")]
    format: Format,
}

/// Runs `scen`.
pub fn run(args: ScenArgs) -> Result<()> {
    let options = args.planner.options()?;
    let text = read_file(&args.scen, MAX_SCEN_BYTES, "a .scen file")?;
    let problems = parse_scen(&text).map_err(|e| match e {
        Error::Parse { line, message } => {
            Error::Io(format!("{}: line {line}: {message}", args.scen.display()))
        }
        other => other,
    })?;
    let Some(first) = problems.first() else {
        return Err(Error::Parameter(format!(
            "{} holds no problems",
            args.scen.display()
        )));
    };
    let map_path = match &args.map {
        Some(p) => p.clone(),
        None => locate_map(&args.scen, &first.map)?,
    };
    // One grid shared by every search, one search restarted for each problem while the
    // options stay the same: a problem costs what its search touches, not the map.
    let grid = Arc::new(load_map(&map_path)?);
    let mut planned: Option<(PlannerOptions, Planned)> = None;
    let (mut found, mut matched, mut expanded, mut total_micros) = (0usize, 0usize, 0u64, 0.0);
    let (mut unsure, mut first_reason) = (0usize, None);
    let mut out = std::io::BufWriter::new(std::io::stdout().lock());
    // One line's text, reused from problem to problem.
    let mut line = Vec::new();
    // The last verdict and its options, kept while they do not depend on the endpoints.
    let mut kept: Option<(PlannerOptions, Admissibility)> = None;
    for (index, problem) in problems.iter().enumerate() {
        problem
            .check_map(&grid)
            .map_err(|e| Error::Size(format!("problem {index}: {e}")))?;
        let options = args
            .planner
            .for_map(&options, &grid, problem.start, problem.goal);
        let clock = Instant::now();
        let (s, g) = (problem.start, problem.goal);
        let ready = match planned.as_mut() {
            Some((o, search)) if *o == options => search.restart(s, g),
            _ => plan_shared(Arc::clone(&grid), s, g, &options).map(|search| {
                planned = Some((options, search));
            }),
        };
        ready.map_err(|e| Error::Point(format!("problem {index}: {e}")))?;
        let Some((_, search)) = planned.as_mut() else {
            unreachable!("planned above")
        };
        // The length and counters are all a line needs: no path as points.
        search.finish();
        let (length, counters) = (search.length(), search.counters());
        let micros = clock.elapsed().as_secs_f64() * 1e6;
        total_micros += micros;
        found += length.is_some() as usize;
        expanded += counters.expanded;
        if length.is_some_and(|l| (l - problem.optimal).abs() <= 1e-4 * problem.optimal.max(1.0)) {
            matched += 1;
        }
        let verdict = match &kept {
            Some((o, verdict)) if *o == options && !reads_endpoints(&options) => verdict,
            _ => {
                let verdict = admissibility(&grid, problem.start, problem.goal, &options);
                &kept.insert((options, verdict)).1
            }
        };
        if !verdict.admissible {
            unsure += 1;
            first_reason.get_or_insert_with(|| verdict.reason.clone());
        }
        let line = match args.format {
            Format::Jsonl => {
                let record = Record {
                    admissible: verdict.admissible,
                    expanded: counters.expanded,
                    found: length.is_some(),
                    goal: [g.x, g.y],
                    length,
                    micros,
                    problem: index,
                    reference: problem.optimal,
                    start: [s.x, s.y],
                };
                record.write_line(&mut line);
                out.write_all(&line)
                    .map_err(|e| Error::Io(format!("cannot write to stdout: {e}")))?;
                continue;
            }
            Format::Text => format!(
                "{index:>6}  ({},{}) -> ({},{})  {}  reference {:.4}  expanded {}  {micros:.1} µs{}\n",
                s.x,
                s.y,
                g.x,
                g.y,
                length.map_or("no path".to_string(), |l| format!("length {l:.4}")),
                problem.optimal,
                counters.expanded,
                if verdict.admissible {
                    ""
                } else {
                    "  (not guaranteed optimal)"
                }
            ),
        };
        emit(&mut out, &line, "stdout")?;
    }
    finish(&mut out, "stdout")?;
    drop(out);
    let n = problems.len();
    // The search (its queue's hundreds of arrays) and the problems live to the end of
    // the process, which returns their memory at once: freed one by one they cost the
    // 512² scenario's first 300 problems 1.5 instructions an expanded cell.
    std::mem::forget(planned);
    std::mem::forget(problems);
    let mut summary = format!(
        "{n} problems on {}: {found} found, {matched} equal to the reference length, mean {:.1} expanded, mean {:.1} µs; planner {}",
        map_path.display(),
        expanded as f64 / n as f64,
        total_micros / n as f64,
        args.planner.describe(&options)
    );
    if let Some(reason) = first_reason {
        summary += &format!(
            "\nwarning: not guaranteed optimal on {unsure} of {n} problems (\"admissible\": false): {reason}"
        );
    }
    if options.neighborhood == Neighborhood::Four {
        summary += "\nnote: Moving AI reference lengths are 8-connected (--neighborhood 8); 4-connected paths are longer";
    }
    summary.push('\n');
    let mut err = std::io::stderr().lock();
    emit(&mut err, &summary, "stderr")?;
    finish(&mut err, "stderr")
}

/// The map a scenario names, looked up beside the scenario file (also by its bare name).
fn locate_map(scen: &Path, name: &str) -> Result<PathBuf> {
    let dir = scen.parent().unwrap_or(Path::new("."));
    let named = Path::new(name);
    let candidates = [
        dir.join(named),
        dir.join(named.file_name().unwrap_or(named.as_os_str())),
    ];
    candidates
        .iter()
        .find(|p| p.is_file())
        .cloned()
        .ok_or_else(|| {
            Error::Io(format!(
                "the map `{}` named by {} was not found beside it (looked for {}); pass --map",
                excerpt(name),
                scen.display(),
                candidates[0].display()
            ))
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The hand-written line is serde_json's text of the record, for found and
    /// unfound problems, both verdicts, and numbers of every shape.
    #[test]
    fn a_record_line_is_serde_jsons_text() {
        let mut line = Vec::new();
        for (i, (length, micros, reference)) in [
            (Some(40.0), 86.154, 37.07106781),
            (None, 0.912, 0.0),
            (Some(1e21), 12.558000000000002, 5.0),
            (Some(0.1 + 0.2), 1e-7, 1234567.5),
            (Some(f64::NAN), f64::INFINITY, 3.0),
        ]
        .into_iter()
        .enumerate()
        {
            let record = Record {
                admissible: i % 2 == 0,
                expanded: [0, 75, u64::MAX, 1055, 8][i],
                found: length.is_some(),
                goal: [i as u32, u32::MAX],
                length,
                micros,
                problem: i * 1000,
                reference,
                start: [0, 7 * i as u32],
            };
            record.write_line(&mut line);
            let expected = serde_json::to_string(&record).unwrap() + "\n";
            assert_eq!(String::from_utf8(line.clone()).unwrap(), expected);
        }
    }
}
