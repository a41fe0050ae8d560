//! GNSS outages as the receiver takes them: `outage_start`/`outage_duration` and a list of
//! `start:duration` pairs in s, comma-separated (`"1800:60,2400:30"`), checked once here for
//! the receiver FMU (its parameter check) and the app that reports the outages alike: a
//! malformed, empty or negative item and overlapping outages are refused, naming the item by
//! its number and the character it starts at.

/// One outage: from `start` for `duration`, s.
pub type Outage = (f64, f64);

/// A refusal of the `outages` text, naming the item and where it is.
fn item_error(k: usize, at: usize, item: &str, why: &str) -> String {
    format!(
        "parameter \"outages\": item {k} \"{item}\" (at character {at}) {why} (expected \
         start:duration pairs in s, both ≥ 0, comma-separated, e.g. \"1800:60,2400:30\")"
    )
}

/// Parses the `outages` list: `start:duration` pairs in s, comma-separated; an empty or blank
/// text is no outage. Each item is checked (start:duration, both finite numbers ≥ 0, none
/// empty: `"10:5,,20:5"` is refused) and no two overlap.
pub fn parse(text: &str) -> Result<Vec<Outage>, String> {
    if text.trim().is_empty() {
        return Ok(Vec::new());
    }
    let mut out: Vec<(Outage, usize, usize, &str)> = Vec::new();
    let mut offset = 0;
    for (i, raw) in text.split(',').enumerate() {
        let k = i + 1;
        let item = raw.trim();
        let lead = raw.len() - raw.trim_start().len();
        // 1-based, in characters.
        let at = text[..offset + lead].chars().count() + 1;
        offset += raw.len() + 1;
        if item.is_empty() {
            return Err(format!(
                "parameter \"outages\": item {k} (at character {at}) is empty (expected \
                 start:duration pairs in s, comma-separated, e.g. \"1800:60,2400:30\")"
            ));
        }
        let (s, d) = item
            .split_once(':')
            .ok_or_else(|| item_error(k, at, item, "is not start:duration"))?;
        let num = |x: &str| {
            x.trim()
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite() && *v >= 0.0)
        };
        let (Some(s), Some(d)) = (num(s), num(d)) else {
            return Err(item_error(
                k,
                at,
                item,
                "has a value that is not a number ≥ 0",
            ));
        };
        if let Some((_, j, _, other)) = out.iter().find(|(o, ..)| overlap(*o, (s, d))) {
            return Err(format!(
                "parameter \"outages\": item {k} \"{item}\" (at character {at}) overlaps item \
                 {j} \"{other}\"; give overlapping outages as one"
            ));
        }
        out.push(((s, d), k, at, item));
    }
    Ok(out.into_iter().map(|(o, ..)| o).collect())
}

/// Whether two outages share a time: [s, s + d) intervals, touching is not overlapping, and one
/// of no length overlaps nothing.
pub fn overlap(a: Outage, b: Outage) -> bool {
    a.1 > 0.0 && b.1 > 0.0 && a.0 < b.0 + b.1 && b.0 < a.0 + a.1
}

/// All the outages of a receiver: the one of `outage_start`/`outage_duration` (when its
/// duration is > 0) and the list ([`parse`]), those of positive duration; refused when the
/// list is, or when one of its items overlaps the first outage.
pub fn all(start: f64, duration: f64, list: &str) -> Result<Vec<Outage>, String> {
    let listed = parse(list)?;
    if let Some(k) = listed.iter().position(|o| overlap(*o, (start, duration))) {
        return Err(format!(
            "parameter \"outages\": item {} \"{}\" overlaps the outage of outage_start and \
             outage_duration ({start} s for {duration} s); give overlapping outages as one",
            k + 1,
            list.split(',').nth(k).unwrap_or("").trim()
        ));
    }
    let mut v = vec![(start, duration)];
    v.extend(listed);
    v.retain(|&(_, d)| d > 0.0);
    Ok(v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn items_parse_and_blank_is_none() {
        assert_eq!(
            parse(" 1800:60, 2400:30 ").unwrap(),
            vec![(1800.0, 60.0), (2400.0, 30.0)]
        );
        assert_eq!(parse("").unwrap(), vec![]);
        assert_eq!(parse("  ").unwrap(), vec![]);
        // Touching is not overlapping: the fix at 15 s is in the second.
        assert_eq!(parse("10:5,15:5").unwrap().len(), 2);
    }

    #[test]
    fn bad_items_are_named_by_number_and_character() {
        let e = parse("10:5,,20:5").unwrap_err();
        assert!(
            e.starts_with("parameter \"outages\": item 2 (at character 6) is empty"),
            "{e}"
        );
        let e = parse("10:5,").unwrap_err();
        assert!(e.contains("item 2 (at character 6) is empty"), "{e}");
        let e = parse("10:5, 1800-60").unwrap_err();
        assert!(
            e.contains("item 2 \"1800-60\" (at character 7) is not start:duration"),
            "{e}"
        );
        let e = parse("5:-1").unwrap_err();
        assert!(
            e.contains("item 1 \"5:-1\" (at character 1) has a value"),
            "{e}"
        );
        let e = parse("10:5,12:5").unwrap_err();
        assert!(
            e.contains("item 2 \"12:5\" (at character 6) overlaps item 1 \"10:5\""),
            "{e}"
        );
        // Order does not hide an overlap.
        assert!(parse("100:10,20:5,95:6").unwrap_err().contains("item 3"));
    }

    #[test]
    fn the_list_may_not_overlap_the_first_outage() {
        assert_eq!(
            all(10.0, 5.0, "20:5").unwrap(),
            vec![(10.0, 5.0), (20.0, 5.0)]
        );
        assert_eq!(all(0.0, 0.0, "").unwrap(), vec![]);
        let e = all(10.0, 5.0, "1:1,12:5").unwrap_err();
        assert!(
            e.contains("item 2 \"12:5\" overlaps the outage of outage_start"),
            "{e}"
        );
        // No first outage (duration 0): nothing to overlap.
        assert_eq!(all(10.0, 0.0, "10:5").unwrap(), vec![(10.0, 5.0)]);
    }
}
