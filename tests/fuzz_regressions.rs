//! The inputs the fuzz targets found (tests/data/fuzz/<target>/), run through the same checks
//! as the targets (fuzz/checks.rs): each must now be handled without a panic.

#[path = "../fuzz/checks.rs"]
mod checks;

use std::path::Path;

fn each_input(target: &str, check: fn(&[u8])) -> usize {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/fuzz")
        .join(target);
    let mut n = 0;
    for entry in std::fs::read_dir(&dir).expect("the folder exists") {
        let path = entry.expect("lists").path();
        if path.extension().is_some_and(|e| e == "md") {
            continue;
        }
        let data = std::fs::read(&path).expect("reads");
        check(&data);
        n += 1;
    }
    n
}

#[test]
fn toml_reader_inputs() {
    each_input("toml_reader", checks::toml_reader);
}

#[test]
fn g_reader_inputs() {
    each_input("g_reader", checks::g_reader);
}

#[test]
fn plan_reader_inputs() {
    each_input("plan_reader", checks::plan_reader);
}

#[test]
fn demo_reader_inputs() {
    each_input("demo_reader", checks::demo_reader);
}

/// The checks themselves hold for the project's own files, which the fuzz corpora start from.
#[test]
fn the_checks_pass_on_the_seed_files() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let read = |p: &str| std::fs::read(root.join(p)).expect("reads");
    checks::toml_reader(&read("puzzles/four-blocks.toml"));
    checks::plan_reader(&read("tests/data/free-cube-plan.json"));
    checks::demo_reader(&read("puzzles/demos/p6-wall.toml"));
    let scene = std::fs::read_to_string(root.join("tests/data/rai/robotic-dialect.g"))
        .expect("reads")
        .replace("Include: <arena-base.g>", "Include: <b.g>");
    let base = std::fs::read_to_string(root.join("tests/data/rai/arena-base.g")).expect("reads");
    checks::g_reader(format!("{scene}\n%%\n{base}").as_bytes());
}
