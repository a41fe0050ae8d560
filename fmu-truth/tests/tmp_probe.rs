#[test]
fn probe() {
    for lon in [180.0, 178.854, 179.9, 170.0] {
        let text = format!(
            "[start]\nlat_deg = 80\nlon_deg = 0\nalt = 10000\n[[leg]]\ntype = \"great_circle\"\nto_lat_deg = 80\nto_lon_deg = {lon}\nspeed = 250\n"
        );
        let m = truth::mission::Mission::from_toml(&text).unwrap();
        let t0 = std::time::Instant::now();
        let tr = truth::trajectory::build(&m, schuler_nav::gravity::GravityModel::Wgs84).unwrap();
        let j = serde_json::to_value(&tr).unwrap();
        let segs = j["segments"].as_array().unwrap();
        let mut min = f64::MAX;
        let mut at = 0.0;
        for s in segs {
            let l = s["t1"].as_f64().unwrap() - s["t0"].as_f64().unwrap();
            if l < min {
                min = l;
                at = s["t0"].as_f64().unwrap();
            }
        }
        println!(
            "lon {lon}: {} segments, shortest {min} at {at}, {:?}",
            tr.segment_count(),
            t0.elapsed()
        );
    }
}
