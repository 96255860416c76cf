//! Identifies the linear-3D wear transfer tables of the default wear parameters for the three
//! trains' wheels (the bin of each static load and one either side) and writes them to
//! `src/physics/wear_transfer_default.json`, which `physics::wear_filter` embeds.
//! `cargo run --release --example wear_transfer_table`
use railwear::physics::parallel::map_indexed;
use railwear::physics::vehicle::TrainKind;
use railwear::physics::wear::WearParams;
use railwear::physics::wear_filter::{CommittedTransfer, identify_transfer, load_bin};

fn main() {
    let wear = WearParams::default();
    let mut jobs = Vec::new();
    for kind in TrainKind::ALL {
        let train = kind.train();
        let bin = load_bin(train.static_load_n);
        for b in [bin - 1, bin, bin + 1] {
            if !jobs.contains(&(train.wheel_radius_m, b)) {
                jobs.push((train.wheel_radius_m, b));
            }
        }
    }
    let tables = map_indexed(jobs.len(), 2, |i| {
        let (radius_m, bin) = jobs[i];
        CommittedTransfer {
            radius_m,
            load_bin: bin,
            table: identify_transfer(&wear, radius_m, bin),
        }
    });
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/src/physics/wear_transfer_default.json"
    );
    let text = serde_json::to_string(&tables).expect("tables serialise");
    std::fs::write(path, text + "\n").expect("write the tables");
    eprintln!("{} tables written to {path}", tables.len());
}
