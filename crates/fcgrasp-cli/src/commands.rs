//! The commands: read input, call the library, write the reports.

use std::fs;
use std::io::Write as _;
use std::path::{Path, PathBuf};

use fcgrasp::{plan, Plan, PlanOptions, Polygon};

use crate::args::{Cli, Command, DemoArgs, FormatArg, PlanArgs, SearchArgs, DEFAULT_MU};
use crate::demo;
use crate::error::{CliError, InputError};
use crate::gripper::resolve_gripper;
use crate::input::parse_polygon;
use crate::output::{compact_number_lists, plan_json, plan_text};
use crate::svg::{render, SvgOptions};

/// Runs one command.
pub fn run(cli: Cli) -> Result<(), CliError> {
    match cli.command {
        Command::Plan(args) => plan_file(&args),
        Command::Demo(args) => run_demo(&args),
        Command::Generate(args) => crate::generate::run_generate(&args),
    }
}

/// Reads and validates a polygon file, printing its notes to standard error.
pub fn load_polygon(path: &Path, cli_mu: Option<f64>) -> Result<Polygon, CliError> {
    let bytes = fs::read(path).map_err(|source| CliError::Read {
        path: path.to_path_buf(),
        source,
    })?;
    let input_error = |source: InputError| CliError::Input {
        path: path.to_path_buf(),
        source,
    };
    let text = String::from_utf8(bytes).map_err(|e| {
        input_error(InputError::Shape(format!(
            "not UTF-8 text (invalid byte at offset {})",
            e.utf8_error().valid_up_to()
        )))
    })?;
    let input = parse_polygon(&text).map_err(input_error)?;
    if let (Some(_), Some(mu)) = (&input.friction, cli_mu) {
        note(
            path,
            &format!("the file gives friction; --friction {mu} is not used"),
        );
    }
    let polygon = input
        .into_polygon(cli_mu.unwrap_or(DEFAULT_MU))
        .map_err(input_error)?;
    for n in polygon.notes() {
        note(path, &n.to_string());
    }
    Ok(polygon)
}

/// Writes one line to standard error; a closed standard error is ignored (never a panic, as
/// `eprintln!` would).
pub fn stderr_line(line: &str) {
    let mut err = std::io::stderr().lock();
    let _ = writeln!(err, "{line}");
}

/// Writes `text` to standard output.
pub fn stdout_text(text: &str) -> Result<(), CliError> {
    let mut stdout = std::io::stdout().lock();
    stdout
        .write_all(text.as_bytes())
        .and_then(|()| stdout.flush())
        .map_err(CliError::Stdout)
}

/// Writes `fcgrasp: note: FILE: message` to standard error.
pub fn note(path: &Path, message: &str) {
    stderr_line(&format!("fcgrasp: note: {}: {message}", path.display()));
}

/// Plans with the library, in a pool of `threads` threads if given.
pub fn run_search(
    polygon: &Polygon,
    options: &PlanOptions,
    threads: Option<u32>,
) -> Result<Plan, CliError> {
    let result = match threads {
        None => plan(polygon, options),
        Some(n) => {
            let threads = n as usize;
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .map_err(|e| CliError::ThreadPool {
                    threads,
                    message: e.to_string(),
                })?;
            pool.install(|| plan(polygon, options))
        }
    };
    if result.stats.rejected_by_verification > 0 {
        stderr_line(&format!(
            "fcgrasp: warning: {} grasps failed the independent force-closure check and were dropped (this is a bug)",
            result.stats.rejected_by_verification
        ));
    }
    Ok(result)
}

fn plan_file(args: &PlanArgs) -> Result<(), CliError> {
    let options = search_options(&args.search, args.top)?;
    let polygon = load_polygon(&args.file, args.friction)?;
    let result = run_search(&polygon, &options, args.search.threads)?;
    let title = args.file.display().to_string();
    report(&title, &polygon, &result, &options, args.search.format)?;
    if let Some(svg) = &args.svg {
        let picture = render(
            &polygon,
            &result.grasps,
            &SvgOptions {
                title: &title,
                search: options,
                ..SvgOptions::default()
            },
        );
        write_file(svg, &picture)?;
    }
    Ok(())
}

fn run_demo(args: &DemoArgs) -> Result<(), CliError> {
    let options = search_options(&args.search, args.top)?;
    let polygon = demo::polygon();
    let result = run_search(&polygon, &options, args.search.threads)?;
    let title = demo::TITLE;
    report(title, &polygon, &result, &options, args.search.format)?;
    let labels = demo::labels();
    let story = demo::story(&polygon, &result.grasps);
    let notes: Vec<&str> = story.notes.iter().map(String::as_str).collect();
    let options = SvgOptions {
        title,
        labels: &labels,
        outlines: &story.outlines,
        notes: &notes,
        search: options,
    };
    write_file(&args.svg, &render(&polygon, &result.grasps, &options))?;
    if args.search.format == FormatArg::Text {
        stdout_text(&format!(
            "{}\npicture: {}\n",
            story.notes.join(" "),
            args.svg.display()
        ))?;
    }
    Ok(())
}

/// The library's options from the search arguments: the gripper from the flags and the
/// gripper file, the best `top` grasps.
fn search_options(search: &SearchArgs, top: u32) -> Result<PlanOptions, CliError> {
    let gripper = resolve_gripper(&search.gripper)?;
    Ok(search.plan_options(top, gripper))
}

fn report(
    title: &str,
    polygon: &Polygon,
    result: &Plan,
    options: &PlanOptions,
    format: FormatArg,
) -> Result<(), CliError> {
    let text = match format {
        FormatArg::Text => plan_text(title, result, polygon.scale(), options),
        FormatArg::Json => {
            let doc = plan_json(result, polygon.notes());
            let pretty = serde_json::to_string_pretty(&doc)
                .expect("plain structs of numbers and strings serialise");
            let mut s = compact_number_lists(&pretty);
            s.push('\n');
            s
        }
    };
    stdout_text(&text)
}

fn write_file(path: &PathBuf, contents: &str) -> Result<(), CliError> {
    fs::write(path, contents).map_err(|source| CliError::Write {
        path: path.clone(),
        source,
    })
}
