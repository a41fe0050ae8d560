//! What a flight and a batch give, as data: the types `fly` and `batch` fill and `report`
//! draws. Both sides import this; it imports neither (nor the engine), only the flight
//! contract's plain types ([`crate::contract`]).

pub mod aided;
pub mod allan;
pub mod batch;
pub mod flight;

use serde_json::{Value as Json, json};

/// A number for JSON: non-finite ones as `null`.
pub fn num(x: f64) -> Json {
    if x.is_finite() { json!(x) } else { Json::Null }
}

/// How an earlier `summary.json` in a result folder differs from the new one in the setup
/// `keys` ("scenario london-glasgow (now london-amsterdam), seed 3 (now 1)"), so that a run
/// replacing the results of another setup says what it replaced; `None` when they agree.
pub fn replaced_setup(old: &Json, new: &Json, keys: &[&str]) -> Option<String> {
    let shown = |v: Option<&Json>| match v {
        None | Some(Json::Null) => "none".to_owned(),
        Some(Json::String(s)) => s.clone(),
        Some(v) => v.to_string(),
    };
    let differ: Vec<String> = keys
        .iter()
        .filter(|k| shown(old.get(**k)) != shown(new.get(**k)))
        .map(|k| {
            format!(
                "{} {} (now {})",
                k.replace('_', " "),
                shown(old.get(*k)),
                shown(new.get(*k))
            )
        })
        .collect();
    (!differ.is_empty()).then(|| differ.join(", "))
}

/// The `summary.json` in `dir`, if there is one that is JSON.
pub fn earlier_summary(dir: &std::path::Path) -> Option<Json> {
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).ok()?).ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_replaced_setup_names_what_differs() {
        let old = json!({"scenario": "london-glasgow", "seed": 3, "grade": "navigation", "x": 1});
        let new = json!({"scenario": "london-amsterdam", "seed": 1, "grade": "navigation", "x": 2});
        let keys = ["scenario", "grade", "seed", "stop_time"];
        assert_eq!(
            replaced_setup(&old, &new, &keys).unwrap(),
            "scenario london-glasgow (now london-amsterdam), seed 3 (now 1)"
        );
        assert_eq!(replaced_setup(&new, &new, &keys), None);
        let batch =
            json!({"scenario": "london-amsterdam", "seed": 1, "grade": "navigation", "runs": 10});
        assert_eq!(
            replaced_setup(&batch, &new, &["runs"]).unwrap(),
            "runs 10 (now none)"
        );
    }
}
