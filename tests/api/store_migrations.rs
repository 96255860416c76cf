//! Unit checks of `railwear::service::store::migrations` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

use railwear::service::store::migrations::*;

fn files(dir: &str) -> Vec<String> {
    let path = format!("{}/migrations/{dir}", env!("CARGO_MANIFEST_DIR"));
    let mut out: Vec<String> = std::fs::read_dir(&path)
        .expect("the migrations folder exists")
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".sql"))
        .collect();
    out.sort();
    out
}

fn listed(list: &[(i64, &str, &str)]) -> Vec<String> {
    let mut out: Vec<String> = list
        .iter()
        .map(|(v, n, _)| format!("{v}_{n}.sql"))
        .collect();
    out.sort();
    out
}

#[test]
fn the_lists_name_exactly_the_migration_files() {
    assert_eq!(listed(SQLITE), files("sqlite"));
    assert_eq!(listed(POSTGRES), files("postgres"));
}

#[test]
fn the_migrator_keeps_version_order() {
    let m = migrator(SQLITE);
    let versions: Vec<i64> = m.migrations.iter().map(|m| m.version).collect();
    let mut sorted = versions.clone();
    sorted.sort_unstable();
    assert_eq!(versions, sorted);
    assert_eq!(versions.len(), SQLITE.len());
}
