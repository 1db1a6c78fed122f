//! `babble figure` and `babble sweep` as a user runs them: every figure with `--quick`, its four
//! files, their contents, one number per claim we can check cheaply, the report, and bad input.

mod common;

use std::path::Path;
use std::sync::OnceLock;

use common::{babble, stderr};

const IDS: [&str; 18] = [
    "fig2",
    "fig3",
    "fig5",
    "fig6",
    "fig7a",
    "fig7b",
    "fig7c",
    "fig8a",
    "fig8b",
    "fig8c",
    "fig9",
    "fig10a",
    "fig10b",
    "fig11",
    "fig12a",
    "fig12b",
    "solvers",
    "conventions",
];

/// One `figure all --quick --report` run shared by the tests that read its output.
fn all_quick() -> &'static Path {
    static DIR: OnceLock<tempfile::TempDir> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = tempfile::tempdir().expect("tempdir");
        let out = dir.path().join("figures");
        let report = dir.path().join("report.md");
        let o = babble(&[
            "figure",
            "all",
            "--quick",
            "--out",
            out.to_str().expect("utf-8"),
            "--report",
            report.to_str().expect("utf-8"),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        dir
    })
    .path()
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Rows of a CSV with a header, as maps from column to text.
fn csv_rows(text: &str) -> (Vec<String>, Vec<Vec<String>>) {
    let mut records = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_reader(text.as_bytes())
        .into_records()
        .map(|r| {
            r.expect("CSV")
                .iter()
                .map(str::to_string)
                .collect::<Vec<_>>()
        });
    let header = records.next().expect("a header");
    let rows = records.collect::<Vec<_>>();
    for r in &rows {
        assert_eq!(r.len(), header.len(), "row {r:?}");
    }
    (header, rows)
}

#[test]
fn list_names_every_figure() {
    let o = babble(&["figure", "--list"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8_lossy(&o.stdout);
    for id in IDS {
        assert!(text.lines().any(|l| l.starts_with(id)), "{id} in {text}");
    }
}

#[test]
fn every_figure_writes_png_svg_csv_and_toml_that_parse() {
    let out = all_quick().join("figures");
    for id in IDS {
        let png = image::open(out.join(format!("{id}.png")))
            .unwrap_or_else(|e| panic!("{id}.png: {e}"))
            .to_rgb8();
        assert!(
            png.width() >= 800 && png.height() >= 400,
            "{id}: {:?}",
            png.dimensions()
        );
        // Not blank: a good share of the pixels is not white.
        let inked = png
            .pixels()
            .filter(|p| p.0.iter().any(|c| *c < 200))
            .count();
        assert!(
            inked * 50 > (png.width() * png.height()) as usize,
            "{id} looks blank"
        );
        let svg = read(&out.join(format!("{id}.svg")));
        assert!(
            svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"),
            "{id}.svg"
        );
        assert!(svg.contains(id), "{id}.svg carries its title");
        let toml: toml::Table = read(&out.join(format!("{id}.toml")))
            .parse()
            .unwrap_or_else(|e| panic!("{id}.toml: {e}"));
        let runs = toml["run"].as_array().expect("[[run]] tables");
        assert!(!runs.is_empty(), "{id}");
        for run in runs {
            assert!(
                run.get("seed").is_some() && run.get("epochs").is_some(),
                "{id}"
            );
        }
        let (header, rows) = csv_rows(&read(&out.join(format!("{id}.csv"))));
        assert!(!rows.is_empty(), "{id}.csv has data");
        assert!(header.len() >= 4, "{id}: {header:?}");
    }
}

/// The mean over trials of `error_mean_m` per (value, epoch), in file order.
fn mean_curves(csv: &str) -> Vec<(String, Vec<(u64, f64)>)> {
    let (header, rows) = csv_rows(csv);
    assert_eq!(
        header,
        [
            "value",
            "trial",
            "epoch",
            "samples",
            "error_mean_m",
            "error_rms_m",
            "elapsed_secs"
        ]
    );
    // (value, [(epoch, sum of errors, trials)]).
    type Sums = Vec<(u64, f64, usize)>;
    let mut curves: Vec<(String, Sums)> = Vec::new();
    for r in rows {
        let epoch: u64 = r[2].parse().expect("epoch");
        let error: f64 = r[4].parse().expect("error");
        assert!(error.is_finite() && error >= 0.0);
        if curves.last().is_none_or(|(v, _)| *v != r[0]) {
            curves.push((r[0].clone(), Vec::new()));
        }
        let points = &mut curves.last_mut().expect("a curve").1;
        match points.iter_mut().find(|(t, _, _)| *t == epoch) {
            Some(p) => {
                p.1 += error;
                p.2 += 1;
            }
            None => points.push((epoch, error, 1)),
        }
    }
    curves
        .into_iter()
        .map(|(v, ps)| {
            (
                v,
                ps.into_iter().map(|(t, e, n)| (t, e / n as f64)).collect(),
            )
        })
        .collect()
}

#[test]
fn sweep_figures_hold_one_curve_per_value() {
    let out = all_quick().join("figures");
    let expect: [(&str, &[&str]); 4] = [
        ("fig7a", &["0.05", "0.1", "0.15", "0.2", "0.5", "1.0"]),
        ("fig7c", &["2", "5", "10", "20", "50"]),
        (
            "fig12a",
            &["0.0", "0.01", "0.02", "0.04", "0.06", "0.08", "0.1"],
        ),
        ("solvers", &["gradient", "least-squares"]),
    ];
    for (id, values) in expect {
        let curves = mean_curves(&read(&out.join(format!("{id}.csv"))));
        let labels: Vec<&str> = curves.iter().map(|(v, _)| v.as_str()).collect();
        assert_eq!(labels, values, "{id}");
        let svg = read(&out.join(format!("{id}.svg")));
        assert!(svg.contains("performance error (cm)"), "{id}: axis label");
        let json: serde_json::Value =
            serde_json::from_str(&read(&out.join(format!("{id}.json")))).expect("json");
        assert_eq!(json["values"].as_array().map(Vec::len), Some(values.len()));
    }
    let svg = read(&out.join("fig7a.svg"));
    for legend in ["R = 0.05 rad", "R = 1.0 rad"] {
        assert!(svg.contains(legend), "fig7a legend {legend}");
    }
}

#[test]
fn fig7a_quick_error_falls_and_the_smallest_range_is_slowest() {
    let curves = mean_curves(&read(&all_quick().join("figures/fig7a.csv")));
    let first_below = |curve: &[(u64, f64)], threshold: f64| {
        curve
            .iter()
            .find(|(_, e)| *e <= threshold)
            .map_or(u64::MAX, |(t, _)| *t)
    };
    for (value, curve) in &curves {
        let (start, end) = (curve[0].1, curve[curve.len() - 1].1);
        assert!(end < start / 10.0, "R = {value}: {start} → {end}");
    }
    let times: Vec<u64> = curves.iter().map(|(_, c)| first_below(c, 0.1)).collect();
    let slowest = times.iter().copied().max().expect("values");
    assert_eq!(times[0], slowest, "R = 0.05 reaches 10 cm last: {times:?}");
    assert!(
        times[0] > times[5],
        "R = 1.0 is faster than R = 0.05: {times:?}"
    );
}

#[test]
fn snapshot_figures_hold_their_series() {
    let out = all_quick().join("figures");
    let expect: [(&str, usize, &[&str]); 4] = [
        ("fig2", 2, &["sample", "estimate", "home"]),
        ("fig5", 4, &["sample", "estimate", "home"]),
        ("fig6", 2, &["estimate", "home"]),
        (
            "fig9",
            2,
            &["target grid", "reached grid", "posture 0", "home posture"],
        ),
    ];
    for (id, min_panels, series) in expect {
        let (header, rows) = csv_rows(&read(&out.join(format!("{id}.csv"))));
        assert_eq!(header, ["panel", "series", "x", "y"]);
        let panels = rows
            .iter()
            .map(|r| r[0].parse::<usize>().expect("panel"))
            .max()
            .expect("rows")
            + 1;
        assert!(panels >= min_panels, "{id}: {panels} panels");
        for s in series {
            assert!(rows.iter().any(|r| r[1] == *s), "{id} has series {s}");
        }
    }
    // The estimate is a curve of postures: in fig5 it spans more of joint space at the end
    // (tuning) than at the start (initial).
    let (_, rows) = csv_rows(&read(&out.join("fig5.csv")));
    let extent = |panel: &str| {
        let q1: Vec<f64> = rows
            .iter()
            .filter(|r| r[0] == panel && r[1] == "estimate")
            .map(|r| r[2].parse().expect("q1"))
            .collect();
        q1.iter().copied().fold(f64::MIN, f64::max) - q1.iter().copied().fold(f64::MAX, f64::min)
    };
    assert!(
        extent("3") > 5.0 * extent("0").max(1e-3),
        "{} vs {}",
        extent("3"),
        extent("0")
    );
}

/// Fig. 11 names every joint of the humanoid, says which move the hand, and its ranges are
/// the spread of g_i over X*: the hand's joints move, and the report checks the fixed ones.
#[test]
fn fig11_lists_each_joints_use_and_the_report_checks_it() {
    let (header, rows) = csv_rows(&read(&all_quick().join("figures/fig11.csv")));
    assert_eq!(
        header,
        [
            "joint",
            "name",
            "moves_effector",
            "home",
            "min",
            "max",
            "range"
        ]
    );
    assert_eq!(rows.len(), 15);
    assert_eq!(rows.iter().filter(|r| r[2] == "true").count(), 9);
    let range = |r: &Vec<String>| r[6].parse::<f64>().expect("range");
    let used = rows
        .iter()
        .filter(|r| r[2] == "true" && range(r) > 0.1)
        .count();
    assert!(
        used >= 6,
        "the hip and right arm are used after 3000 epochs: {rows:?}"
    );
    let text = read(&all_quick().join("report.md"));
    assert!(
        text.contains("irrelevant degrees of freedom stay approximately fixed")
            && text.contains("| NECK_Y | no |"),
        "the report has fig11's checks and joint table"
    );
}

#[test]
fn several_ids_make_those_figures_and_a_report_of_them() {
    let dir = tempfile::tempdir().expect("tempdir");
    let (out, report) = (dir.path().join("f"), dir.path().join("r.md"));
    let o = babble(&[
        "figure",
        "fig3",
        "fig2",
        "fig3",
        "--quick",
        "--out",
        out.to_str().expect("utf-8"),
        "--report",
        report.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(out.join("fig2.png").is_file() && out.join("fig3.png").is_file());
    let text = read(&report);
    assert!(
        text.contains("`babble figure fig3 fig2 --quick"),
        "as asked, each once"
    );
    assert!(text.contains("\n## fig2\n") && !text.contains("\n## fig5\n"));
}

#[test]
fn report_covers_every_figure_and_links_existing_images() {
    let text = read(&all_quick().join("report.md"));
    assert!(
        text.contains("--quick"),
        "the report says it is not the paper's scale"
    );
    for id in IDS {
        assert!(text.contains(&format!("\n## {id}\n")), "section {id}");
        let link = format!("({}.png)", Path::new("figures").join(id).display());
        assert!(text.contains(&link), "{id} image link {link}");
    }
    assert!(text.contains("✓"), "some claim holds");
}

#[test]
fn conventions_figure_runs_every_combination_and_the_report_compares_them() {
    let out = all_quick().join("figures");
    let (header, rows) = csv_rows(&read(&out.join("conventions.csv")));
    assert_eq!(header[0], "value");
    for combination in [
        "bounded+weight_sum",
        "bounded+samples",
        "peak+weight_sum",
        "peak+samples",
    ] {
        for experiment in ["height-R1", "position-R1", "noise-0", "noise-4"] {
            let label = format!("{combination}:{experiment}");
            assert!(
                rows.iter().any(|r| r[0] == label),
                "conventions.csv has {label}"
            );
        }
    }
    let toml = read(&out.join("conventions.toml"));
    assert!(toml.contains("variation_amplitude = \"peak\""));
    assert!(toml.contains("gradient_scale = \"samples\""));
    let text = read(&all_quick().join("report.md"));
    let section = &text[text.find("\n## conventions\n").expect("section")..];
    // The defaults lead the table, and every combination is checked against the paper's words.
    assert!(section.contains("| bounded + weight_sum |"), "{section}");
    for c in ["peak + samples", "bounded + samples", "peak + weight_sum"] {
        assert!(section.contains(&format!("**{c}: Fig. 12a:")), "{c}");
    }
    assert!(section.contains("Deciding claims that hold: bounded + weight_sum"));
}

#[test]
fn figure_set_applies_to_every_config_and_rejects_bad_keys() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().to_str().expect("utf-8");
    let o = babble(&[
        "figure",
        "fig7b",
        "--quick",
        "--trials",
        "1",
        "--set",
        "gradient_scale=samples",
        "--out",
        out,
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let toml = read(&dir.path().join("fig7b.toml"));
    assert_eq!(
        toml.matches("gradient_scale = \"samples\"").count(),
        5,
        "{toml}"
    );
    let bad = babble(&[
        "figure",
        "fig7b",
        "--quick",
        "--set",
        "gradient_scale=mean",
        "--out",
        out,
    ]);
    assert_eq!(bad.status.code(), Some(2));
    let e = stderr(&bad);
    assert!(
        e.contains("gradient_scale") && e.contains("weight_sum, samples"),
        "{e}"
    );
    assert_eq!(e.trim().lines().count(), 1, "{e}");
}

#[test]
fn a_second_run_reuses_the_data_and_force_reruns() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().to_str().expect("utf-8");
    let args = ["figure", "fig7b", "--quick", "--trials", "1", "--out", out];
    let first = babble(&args);
    assert!(first.status.success(), "{}", stderr(&first));
    let csv = read(&dir.path().join("fig7b.csv"));
    let again = babble(&args);
    assert!(String::from_utf8_lossy(&again.stdout).contains("redrawn"));
    assert_eq!(read(&dir.path().join("fig7b.csv")), csv);
    // Cached data cut short, or with one error changed, no longer matches the summary written
    // with it: the figure is run again rather than redrawn from it. (A rerun repeats the data;
    // only the last column, the wall time, differs.)
    let data = |csv: &str| -> Vec<String> {
        csv.lines()
            .map(|l| l.rsplit_once(',').map_or(l, |(data, _)| data).to_string())
            .collect()
    };
    let lines: Vec<&str> = csv.lines().collect();
    let truncated = lines[..lines.len() - 3].join("\n") + "\n";
    std::fs::write(dir.path().join("fig7b.csv"), truncated).expect("write");
    let after_truncation = babble(&args);
    assert!(
        after_truncation.status.success(),
        "{}",
        stderr(&after_truncation)
    );
    assert!(!String::from_utf8_lossy(&after_truncation.stdout).contains("redrawn"));
    assert_eq!(
        data(&read(&dir.path().join("fig7b.csv"))),
        data(&csv),
        "rerun, same data"
    );
    let last = lines.last().expect("rows");
    let mut fields: Vec<String> = last.split(',').map(String::from).collect();
    let error: f64 = fields[4].parse().expect("error_mean_m");
    fields[4] = (2.0 * error).to_string();
    let now = read(&dir.path().join("fig7b.csv"));
    let now_last = now.lines().last().expect("rows").to_string();
    let mut now_fields: Vec<String> = now_last.split(',').map(String::from).collect();
    now_fields[4] = fields[4].clone();
    std::fs::write(
        dir.path().join("fig7b.csv"),
        now.replace(&now_last, &now_fields.join(",")),
    )
    .expect("write");
    let after_edit = babble(&args);
    assert!(!String::from_utf8_lossy(&after_edit.stdout).contains("redrawn"));
    assert_eq!(data(&read(&dir.path().join("fig7b.csv"))), data(&csv));
    let mut forced = args.to_vec();
    forced.push("--force");
    let rerun = babble(&forced);
    assert!(!String::from_utf8_lossy(&rerun.stdout).contains("redrawn"));
    // Another seed is another experiment: run, not reused.
    let mut seeded = args.to_vec();
    seeded.extend(["--seed", "7"]);
    let other = babble(&seeded);
    assert!(!String::from_utf8_lossy(&other.stdout).contains("redrawn"));
    assert_ne!(read(&dir.path().join("fig7b.csv")), csv);
}

#[test]
fn sweep_writes_csv_and_summary_per_value() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("sweep");
    let o = babble(&[
        "sweep",
        "--preset",
        "fig7-height",
        "--set",
        "epochs=300",
        "--set",
        "trials=2",
        "--param",
        "range_rad",
        "--values",
        "0.1,0.5",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let (header, rows) = csv_rows(&read(&out.join("sweep.csv")));
    assert_eq!(
        header,
        [
            "value",
            "trial",
            "epoch",
            "samples",
            "error_mean_m",
            "error_rms_m"
        ]
    );
    assert!(
        rows.iter()
            .any(|r| r[0] == "0.1" && r[1] == "1" && r[2] == "300")
    );
    assert!(
        rows.iter()
            .any(|r| r[0] == "0.5" && r[1] == "0" && r[2] == "0")
    );
    let summary: serde_json::Value =
        serde_json::from_str(&read(&out.join("summary.json"))).expect("json");
    assert_eq!(summary["param"], "range_rad");
    let values = summary["values"].as_array().expect("values");
    assert_eq!(values.len(), 2);
    for v in values {
        let s = &v["final_error_m"];
        let (min, mean, max) = (
            s["min"].as_f64().expect("min"),
            s["mean"].as_f64().expect("mean"),
            s["max"].as_f64().expect("max"),
        );
        assert!(min <= mean && mean <= max && min > 0.0, "{v}");
    }
}

#[test]
fn bad_figure_and_sweep_input_is_one_line_status_2_and_no_output() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("out");
    let out_s = out.to_str().expect("utf-8");
    let cases: [(&[&str], &str); 8] = [
        (
            &["figure", "fig99", "--out", out_s],
            "unknown figure `fig99`",
        ),
        (
            &[
                "sweep",
                "--preset",
                "fig7-height",
                "--param",
                "task",
                "--values",
                "height",
                "--out",
                out_s,
            ],
            "one sweep per task",
        ),
        (
            &[
                "run",
                "--preset",
                "fig7-height",
                "--seed",
                "18446744073709551615",
                "--out",
                out_s,
            ],
            "18446744073709551615 is too large; whole numbers go up to 9223372036854775807",
        ),
        (
            &["figure", "fig7a", "--trials", "0", "--out", out_s],
            "--trials",
        ),
        (&["figure", "fig7a"], "--out"),
        (
            &[
                "sweep",
                "--preset",
                "fig7-height",
                "--param",
                "range",
                "--values",
                "1",
                "--out",
                out_s,
            ],
            "unknown key `range`",
        ),
        (
            &[
                "sweep",
                "--preset",
                "fig7-height",
                "--param",
                "range_rad",
                "--values",
                "0.1,nan",
                "--out",
                out_s,
            ],
            "range_rad",
        ),
        (
            &[
                "sweep",
                "--preset",
                "nope",
                "--param",
                "range_rad",
                "--values",
                "0.1",
                "--out",
                out_s,
            ],
            "unknown preset",
        ),
    ];
    for (args, expect) in cases {
        let o = babble(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        let message = stderr(&o);
        assert!(
            message.contains(expect),
            "{args:?}: `{message}` should mention `{expect}`"
        );
        assert!(!out.exists(), "{args:?} left output behind");
    }
}

#[test]
fn quick_keeps_the_epochs_and_trials_the_user_sets() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().to_str().expect("utf-8");
    let o = babble(&[
        "figure",
        "fig7b",
        "--quick",
        "--set",
        "trials=1",
        "--set",
        "epochs=100",
        "--out",
        out,
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let toml = read(&dir.path().join("fig7b.toml"));
    assert_eq!(toml.matches("\nepochs = 100\n").count(), 5, "{toml}");
    assert_eq!(toml.matches("\ntrials = 1\n").count(), 5, "{toml}");
}

#[test]
fn a_report_into_a_missing_directory_is_refused_before_any_figure_runs() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("figures");
    let report = dir.path().join("missing").join("report.md");
    let o = babble(&[
        "figure",
        "fig7b",
        "--quick",
        "--trials",
        "1",
        "--out",
        out.to_str().expect("utf-8"),
        "--report",
        report.to_str().expect("utf-8"),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(
        e.contains("report.md") && e.contains("does not exist"),
        "{e}"
    );
    assert_eq!(e.trim().lines().count(), 1, "{e}");
    assert!(!out.exists(), "figures were written");
    // A report beside the figures, in a directory the command creates, still works.
    let nested = dir.path().join("new").join("figures");
    let beside = dir.path().join("new").join("report.md");
    let o = babble(&[
        "figure",
        "fig7b",
        "--quick",
        "--trials",
        "1",
        "--out",
        nested.to_str().expect("utf-8"),
        "--report",
        beside.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(beside.is_file());
}

/// The snapshot figures' key sits in a strip below the panels: fig5's names its marks and shows
/// the height colour scale, from the darkest to the brightest end, where no panel draws.
#[test]
fn snapshot_figures_carry_their_key_below_the_panels() {
    let out = all_quick().join("figures");
    let png = image::open(out.join("fig5.png"))
        .expect("fig5.png")
        .to_rgb8();
    let (w, h) = png.dimensions();
    let strip = |pixel: &dyn Fn(&image::Rgb<u8>) -> bool| {
        (h - 40..h)
            .flat_map(|y| (0..w).map(move |x| (x, y)))
            .filter(|&(x, y)| pixel(png.get_pixel(x, y)))
            .count()
    };
    let dark = strip(&|p| p[0] < 90 && p[1] < 30 && p[2] > 60);
    let bright = strip(&|p| p[0] > 220 && p[1] > 200 && p[2] < 90);
    let samples = strip(&|p| p.0 == [0, 158, 115]);
    assert!(
        dark > 20 && bright > 20,
        "colour bar: {dark} dark, {bright} bright pixels"
    );
    assert!(samples > 0, "the samples' glyph");
    let svg = read(&out.join("fig5.svg"));
    for name in ["samples", "home posture", "effector height (m)"] {
        assert!(svg.contains(name), "{name} in the key");
    }
    assert!(!svg.contains("src/"), "no source path in the figure");
}
