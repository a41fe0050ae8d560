//! CSV text as numerical tools read it back: shortest round-trip numbers, quoted strings. A
//! leaf: knows nothing else.

/// The shortest text that parses back to the same `f64`, in plain notation where that stays
/// short and in exponent notation otherwise.
pub fn number(x: f64) -> String {
    let mut s = String::new();
    push_number(&mut s, x);
    s
}

/// [`number`] appended to `out`, without allocating: results are written a row a second.
pub fn push_number(out: &mut String, x: f64) {
    if x.is_finite() {
        let mut buffer = ryu::Buffer::new();
        let s = buffer.format_finite(x);
        out.push_str(s.strip_suffix(".0").unwrap_or(s));
    } else if x.is_nan() {
        out.push_str("nan");
    } else if x > 0.0 {
        out.push_str("inf");
    } else {
        out.push_str("-inf");
    }
}

/// A field quoted when it holds a separator, quote or line break.
pub fn field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_owned()
    }
}

/// Appends a value of any FMI type as a CSV field: a Real as [`push_number`], an Integer in
/// decimal, a Boolean as `true`/`false`, a String quoted as [`field`] needs.
pub fn push_value(line: &mut String, v: &cosim::Value) {
    match v {
        cosim::Value::Real(x) => push_number(line, *x),
        cosim::Value::Integer(x) => line.push_str(&x.to_string()),
        cosim::Value::Boolean(x) => line.push_str(if *x { "true" } else { "false" }),
        cosim::Value::String(s) => line.push_str(&field(s)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_round_trip_bit_for_bit() {
        for x in [
            0.1,
            1e-300,
            -0.0020610942203,
            6378137.0,
            5e15,
            -3.25e-7,
            1.0 / 3.0,
        ] {
            let back: f64 = number(x).parse().unwrap();
            assert_eq!(back.to_bits(), x.to_bits(), "{x}");
        }
        assert_eq!(number(3600.0), "3600");
        assert_eq!(number(-0.5), "-0.5");
        assert_eq!(number(1e-300), "1e-300");
        assert_eq!(number(f64::NAN), "nan");
        assert_eq!(number(f64::NEG_INFINITY), "-inf");
    }

    #[test]
    fn fields_with_commas_are_quoted() {
        assert_eq!(field("a,b"), "\"a,b\"");
        assert_eq!(field("say \"hi\""), "\"say \"\"hi\"\"\"");
        assert_eq!(field("plain"), "plain");
    }
}
