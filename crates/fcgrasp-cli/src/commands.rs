//! The commands: read input, call the library, write the reports.

use std::fs;
use std::io::Write as _;
use std::path::{Path, PathBuf};

use fcgrasp::planar::{plan, Plan, Polygon};
use fcgrasp::spatial;
use fcgrasp::spatial::{plan_mesh, scene, FaceOptions, MeshOptions, TriangleMesh};
use fcgrasp::{NarrowGrasps, PlanOptions, Torsion};
use fcgrasp_draw::{render, render_mesh, MeshSvgOptions, SvgOptions};
use fcgrasp_io::{
    json_text, load_mesh, mesh_plan_json, parse_polygon, plan_json, read_input, write_scene_ply,
    InputError, MeshFormat,
};

use crate::args::{Cli, Command, DemoArgs, FormatArg, PlanArgs, SearchArgs, DEFAULT_MU};
use crate::demo;
use crate::error::CliError;
use crate::gripper::resolve_gripper;
use crate::report::{mesh_plan_text, narrow_sentence, plan_text};

/// Runs one command.
pub fn run(cli: Cli) -> Result<(), CliError> {
    match cli.command {
        Command::Plan(args) => plan_file(&args),
        Command::Demo(args) => run_demo(&args),
        Command::Generate(args) => crate::generate::run_generate(&args),
    }
}

/// Reads a UTF-8 JSON text file within the bounds of [`read_input`]; errors name the file.
pub fn read_text(path: &Path) -> Result<String, CliError> {
    let bytes = read_input(path, fcgrasp_io::InputKind::Json).map_err(|e| {
        let path = path.to_path_buf();
        match e {
            InputError::Io(source) => CliError::Read { path, source },
            source => CliError::Input { path, source },
        }
    })?;
    String::from_utf8(bytes).map_err(|e| CliError::NotUtf8 {
        path: path.to_path_buf(),
        offset: e.utf8_error().valid_up_to(),
    })
}

/// Reads and validates a polygon file, printing its notes to standard error.
pub fn load_polygon(path: &Path, cli_mu: Option<f64>) -> Result<Polygon, CliError> {
    let text = read_text(path)?;
    let input_error = |source| CliError::Polygon {
        path: path.to_path_buf(),
        source,
    };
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

/// Warns about grasps the library's own independent check dropped (never expected).
fn warn_rejected(rejected: usize) {
    if rejected > 0 {
        stderr_line(&format!(
            "fcgrasp: warning: {rejected} grasps failed the independent force-closure check and were dropped (this is a bug)"
        ));
    }
}

/// Plans with the library and warns about rejected grasps.
pub fn run_search(polygon: &Polygon, options: &PlanOptions) -> Plan {
    let result = plan(polygon, options);
    warn_rejected(result.stats.rejected_by_verification);
    result
}

/// What `fcgrasp plan` reads, by the file's extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum InputKind {
    /// `.json`, or no extension (e.g. `/dev/stdin`).
    Polygon,
    Mesh(MeshFormat),
}

impl InputKind {
    fn of(path: &Path) -> Result<InputKind, CliError> {
        let Some(ext) = path.extension() else {
            return Ok(InputKind::Polygon);
        };
        if ext.eq_ignore_ascii_case("json") {
            return Ok(InputKind::Polygon);
        }
        MeshFormat::from_path(path)
            .map(InputKind::Mesh)
            .ok_or_else(|| CliError::UnknownExtension {
                path: path.to_path_buf(),
                extension: format!(".{}", ext.to_string_lossy()),
            })
    }
}

fn plan_file(args: &PlanArgs) -> Result<(), CliError> {
    match InputKind::of(&args.file)? {
        InputKind::Polygon => plan_polygon_file(args),
        InputKind::Mesh(_) => plan_mesh_file(args),
    }
}

fn plan_polygon_file(args: &PlanArgs) -> Result<(), CliError> {
    let mesh_only: Vec<&str> = [
        ("--allow-open", args.allow_open),
        ("--scene", args.scene.is_some()),
        ("--torsion", args.torsion.is_some()),
    ]
    .into_iter()
    .filter_map(|(name, given)| given.then_some(name))
    .collect();
    if !mesh_only.is_empty() {
        return Err(CliError::Usage(format!(
            "{} only for triangle meshes (.obj, .stl, .off, .ply); {} is a polygon file",
            options_phrase(&mesh_only),
            args.file.display()
        )));
    }
    let options = search_options(&args.search, args.top)?;
    let polygon = load_polygon(&args.file, args.friction)?;
    let result = run_search(&polygon, &options);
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

/// `--a is` / `--a and --b are`.
fn options_phrase<S: AsRef<str>>(names: &[S]) -> String {
    let names: Vec<&str> = names.iter().map(AsRef::as_ref).collect();
    match names.split_last() {
        Some((last, [])) => format!("{last} is"),
        Some((last, rest)) => format!("{} and {last} are", rest.join(", ")),
        None => String::new(),
    }
}

/// `fcgrasp plan` on a triangle mesh.
fn plan_mesh_file(args: &PlanArgs) -> Result<(), CliError> {
    let torsion = match args.torsion {
        None => Torsion::DEFAULT,
        Some(kappa) => Torsion::try_new(kappa).map_err(|_| {
            CliError::Usage(format!("--torsion {kappa} must be finite and non-negative"))
        })?,
    };
    let gripper = resolve_gripper(&args.search.gripper)?;
    let options = args.search.plan_options(args.top, gripper, torsion);
    let mesh = load_mesh(
        &args.file,
        MeshOptions {
            allow_open: args.allow_open,
            ..MeshOptions::default()
        },
    )?;
    for n in mesh.notes() {
        note(&args.file, &n.to_string());
    }
    let mu = args.friction.unwrap_or(DEFAULT_MU);
    let face_options = FaceOptions::uniform(mu);
    let (faces, result) =
        plan_mesh(&mesh, &face_options, &options).map_err(|source| CliError::MeshFaces {
            path: args.file.clone(),
            source,
        })?;
    warn_rejected(result.stats.rejected_by_verification);
    let title = args.file.display().to_string();
    report_mesh(&title, &mesh, &result, &options, args.search.format)?;
    if let Some(svg) = &args.svg {
        let picture = render_mesh(
            &mesh,
            &faces,
            &result.grasps,
            &MeshSvgOptions {
                title: &title,
                friction: mu,
                search: options,
            },
        );
        write_file(svg, &picture)?;
    }
    if let Some(out) = &args.scene {
        let scene = scene(&mesh, &result.grasps);
        let write_error = |source| CliError::Write {
            path: out.clone(),
            source,
        };
        let file = fs::File::create(out).map_err(write_error)?;
        let mut w = std::io::BufWriter::new(file);
        write_scene_ply(&mut w, &scene)
            .and_then(|()| w.flush())
            .map_err(write_error)?;
    }
    Ok(())
}

fn report_mesh(
    title: &str,
    mesh: &TriangleMesh,
    result: &spatial::Plan,
    options: &PlanOptions,
    format: FormatArg,
) -> Result<(), CliError> {
    let triangles = mesh.triangles().len();
    let s = &result.stats;
    write_report(
        format,
        || mesh_plan_text(title, result, mesh.scale(), triangles, options),
        || {
            note_narrow(title, s.narrow, s.min_width, result.grasps.len(), options);
            json_text(&mesh_plan_json(result, triangles, mesh.notes()))
        },
    )
}

/// Writes a report to standard output: the `text` table or the `json` document.
fn write_report(
    format: FormatArg,
    text: impl FnOnce() -> String,
    json: impl FnOnce() -> String,
) -> Result<(), CliError> {
    stdout_text(&match format {
        FormatArg::Text => text(),
        FormatArg::Json => json(),
    })
}

/// With JSON on standard output (whose document has no place for it), says on standard error
/// that grasps narrower than the minimum width were discarded, when the plan is not full.
fn note_narrow(title: &str, narrow: NarrowGrasps, min_width: f64, found: usize, o: &PlanOptions) {
    if let Some(sentence) = narrow_sentence(narrow, min_width, found, o.top_k) {
        stderr_line(&format!("fcgrasp: note: {title}: {sentence}"));
    }
}

fn run_demo(args: &DemoArgs) -> Result<(), CliError> {
    let options = search_options(&args.search, args.top)?;
    let polygon = demo::polygon();
    let result = run_search(&polygon, &options);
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
    Ok(search.plan_options(top, gripper, Torsion::DEFAULT))
}

fn report(
    title: &str,
    polygon: &Polygon,
    result: &Plan,
    options: &PlanOptions,
    format: FormatArg,
) -> Result<(), CliError> {
    let s = &result.stats;
    write_report(
        format,
        || plan_text(title, result, polygon.scale(), options),
        || {
            note_narrow(title, s.narrow, s.min_width, result.grasps.len(), options);
            json_text(&plan_json(result, polygon.notes()))
        },
    )
}

fn write_file(path: &PathBuf, contents: &str) -> Result<(), CliError> {
    fs::write(path, contents).map_err(|source| CliError::Write {
        path: path.clone(),
        source,
    })
}
