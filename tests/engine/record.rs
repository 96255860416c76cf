//! Unit checks of `railwear::engine::record` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

use railwear::engine::record::*;
use railwear::physics::measured::ProcessingParams;

fn params() -> ProcessingParams {
    let mut p = ProcessingParams::default();
    // 0.04 m longest band: 0.64 m segment + 1.5 m end zones = 2.14 m
    p.spectrum.longest_band_m = 0.04;
    p
}

fn csv(header: &str, n: usize, dx_mm: f64, sep: &str) -> String {
    let mut s = format!("# a test record\n{header}\n");
    for i in 0..n {
        s.push_str(&format!(
            "{}{sep}{}\n",
            i as f64 * dx_mm,
            (i as f64 * 0.3).sin()
        ));
    }
    s
}

#[test]
fn accepted_forms_parse_to_the_same_profile() {
    let a = parse_record(
        csv("distance_mm,displacement_um", 5000, 0.5, ",").as_bytes(),
        &params(),
    )
    .expect("csv");
    assert_eq!(a.len(), 5000);
    assert!((a.dx_m - 0.5e-3).abs() < 1e-15);
    assert!((a.heights_m[1] - 0.3f64.sin() * 1e-6).abs() < 1e-18);
    let b =
        parse_record(csv("x [mm]\tz [µm]", 5000, 0.5, "\t").as_bytes(), &params()).expect("tsv");
    assert_eq!(a, b);
    let semi = csv("x (mm); z (μm)", 5000, 0.5, ";").replace('.', ",");
    let c = parse_record(semi.as_bytes(), &params()).expect("semicolon, decimal comma");
    assert_eq!(a.len(), c.len());
    assert!((a.heights_m[7] - c.heights_m[7]).abs() < 1e-18);
}

fn error_of(text: &str) -> (usize, usize, String) {
    match parse_record(text.as_bytes(), &params()) {
        Ok(_) => (0, 0, "ok".into()),
        Err(e) => (e.line, e.column, format!("{:?}", e.kind)),
    }
}

#[test]
fn every_bad_file_class_names_line_and_column() {
    let good = csv("distance_mm,displacement_um", 5000, 0.5, ",");
    assert_eq!(error_of(&good).2, "ok");
    // missing unit: header is line 2 (after the comment)
    let e = error_of(&good.replace("displacement_um", "displacement"));
    assert_eq!((e.0, e.1), (2, 2));
    assert!(e.2.starts_with("MissingUnit"), "{e:?}");
    let e = error_of(&good.replace("distance_mm", "distance_in"));
    assert_eq!((e.0, e.1), (2, 1));
    assert!(e.2.starts_with("WrongUnit"), "{e:?}");
    // a non-number on data line 10 (file line 12), column 2
    let mut lines: Vec<String> = good.lines().map(str::to_string).collect();
    lines[11] = "4.5,abc".into();
    let e = error_of(&lines.join("\n"));
    assert_eq!((e.0, e.1), (12, 2));
    assert!(e.2.starts_with("NotANumber"), "{e:?}");
    // non-increasing distance at file line 20
    let mut l2: Vec<String> = good.lines().map(str::to_string).collect();
    l2[19] = "8.0,0.1".into();
    let e = error_of(&l2.join("\n"));
    assert_eq!((e.0, e.1), (20, 1));
    assert!(e.2.starts_with("NonIncreasing"), "{e:?}");
    // a gap: drop data lines 100..110
    let l3: Vec<&str> = good
        .lines()
        .enumerate()
        .filter(|(i, _)| !(100..110).contains(i))
        .map(|(_, l)| l)
        .collect();
    let e = error_of(&l3.join("\n"));
    assert_eq!((e.0, e.1), (101, 1));
    assert!(e.2.starts_with("Gap"), "{e:?}");
    // too short
    let short = csv("distance_mm,displacement_um", 100, 0.5, ",");
    let e = error_of(&short);
    assert_eq!((e.0, e.1), (102, 1));
    assert!(e.2.starts_with("TooShort"), "{e:?}");
    // wrong field count
    let mut l4: Vec<String> = good.lines().map(str::to_string).collect();
    l4[30] = "15,1,2".into();
    let e = error_of(&l4.join("\n"));
    assert_eq!((e.0, e.1), (31, 3));
    // infinite
    let mut l5: Vec<String> = good.lines().map(str::to_string).collect();
    l5[40] = "19,inf".into();
    let e = error_of(&l5.join("\n"));
    assert_eq!((e.0, e.1), (41, 2));
    assert!(e.2.starts_with("NotFinite"), "{e:?}");
    // too large: reported at the line where 8 MiB is crossed
    let big = "x_m,z_um\n".to_string() + &"0.0005,1\n".repeat(MAX_RECORD_BYTES / 9 + 2);
    let e = error_of(&big);
    assert!(e.2.starts_with("TooLarge"), "{e:?}");
    assert!(e.0 > 900_000, "{e:?}");
    // empty and not text
    assert_eq!(error_of("# only a comment\n").2, "MissingHeader");
    assert!(
        parse_record(&[0xff, 0xfe, 0x00], &params())
            .is_err_and(|e| e.kind == RecordErrorKind::NotText)
    );
}
