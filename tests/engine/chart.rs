//! Unit checks of `railwear::chart` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

use plotters::prelude::*;
use railwear::chart::*;
use railwear::physics::bands::BAND_COUNT;

#[test]
fn linear_ticks_carry_no_trailing_zeros() {
    assert_eq!(linear_tick(600.0), "600");
    assert_eq!(linear_tick(0.25), "0.25");
    assert_eq!(linear_tick(12.5), "12.5");
    assert_eq!(linear_tick(-0.0001), "0");
    assert_eq!(linear_tick(1.0 / 3.0), "0.333");
    assert_eq!(linear_tick(-160.0), "-160");
    assert_eq!(linear_tick(10.0), "10");
    assert_eq!(linear_tick(140_400.0), "140,400");
    assert_eq!(linear_tick(-1234.5), "-1,234.5");
    assert_eq!(significant_tick(6.309_573), "6.31");
    assert_eq!(significant_tick(12.589), "12.6");
    assert_eq!(significant_tick(1000.0), "1000");
    assert_eq!(significant_tick(20.0), "20");
    assert_eq!(significant_tick(0.050_12), "0.0501");
}

fn panel(series: Vec<Series>) -> Panel {
    Panel {
        caption: "caption <&>".into(),
        x_axis: XAxis::Wavelength,
        x_desc: "Wavelength (m)".into(),
        y_desc: "Level (dB)".into(),
        series,
        markers: vec![Marker {
            x: 3.0,
            label: "pp".into(),
            colour: 1,
        }],
        y_floor: None,
        legend: LegendCorner::default(),
        overlay: Default::default(),
    }
}

#[test]
fn renders_one_polyline_per_series_and_escapes_text() {
    let series = (0..3)
        .map(|k| Series {
            label: format!("s{k} <script>"),
            points: (0..BAND_COUNT)
                .map(|i| (i as f64, (i + k) as f64))
                .collect(),
            colour: gradient(k as f64 / 2.0),
        })
        .collect();
    let fig = Figure {
        name: "t".into(),
        title: "title".into(),
        panels: vec![panel(series)],
    };
    let nominal: Vec<f64> = (0..BAND_COUNT)
        .map(|i| 0.25 * 10f64.powf(-0.1 * i as f64))
        .collect();
    let svg = render_svg(&fig, &nominal, 500, 400).expect("renders");
    assert!(svg.starts_with("<svg"), "{}", &svg[..40.min(svg.len())]);
    assert_eq!(curve_lines(&svg), 3 + 3, "3 curves + 3 legend lines");
    assert!(!svg.contains("<script>"));
    assert!(svg.contains("&lt;script&gt;"));
}

#[test]
fn gradient_ends_and_clamps() {
    assert_eq!(colour(gradient(0.0)), RGBColor(49, 130, 189));
    assert_eq!(colour(gradient(1.0)), RGBColor(215, 48, 39));
    assert_eq!(gradient(2.0), gradient(1.0));
    assert_eq!(gradient(f64::NAN), gradient(0.0));
    assert_eq!(colour(3), PALETTE[3]);
}

#[test]
fn empty_panel_renders() {
    let fig = Figure {
        name: "e".into(),
        title: String::new(),
        panels: vec![panel(vec![])],
    };
    let svg = render_svg(&fig, &[], 400, 300).expect("renders");
    assert!(svg.contains("caption &lt;&amp;&gt;"));
}
