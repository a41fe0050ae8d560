//! Lexical rules: structured variable names (FMI 2.0.4 §2.2.9), C identifiers, XML characters
//! and `xs:dateTime`.

/// Whether `name` follows `variableNamingConvention="structured"`:
/// `identifier | "der(" identifier ["," unsignedInteger] ")"`.
pub(crate) fn is_structured_name(name: &str) -> bool {
    let mut p = Parser {
        s: name.as_bytes(),
        i: 0,
    };
    let ok = if p.eat_str("der(") {
        p.identifier() && (!p.eat(b',') || p.unsigned_integer()) && p.eat(b')')
    } else {
        p.identifier()
    };
    ok && p.i == p.s.len()
}

struct Parser<'a> {
    s: &'a [u8],
    i: usize,
}

impl Parser<'_> {
    fn peek(&self) -> Option<u8> {
        self.s.get(self.i).copied()
    }

    fn eat(&mut self, b: u8) -> bool {
        if self.peek() == Some(b) {
            self.i += 1;
            true
        } else {
            false
        }
    }

    fn eat_str(&mut self, s: &str) -> bool {
        if self.s[self.i..].starts_with(s.as_bytes()) {
            self.i += s.len();
            true
        } else {
            false
        }
    }

    /// `bName [arrayIndices] {"." bName [arrayIndices]}`
    fn identifier(&mut self) -> bool {
        loop {
            if !self.b_name() {
                return false;
            }
            if self.peek() == Some(b'[') && !self.array_indices() {
                return false;
            }
            if !self.eat(b'.') {
                return true;
            }
        }
    }

    /// `nondigit {digit | nondigit} | qName`
    fn b_name(&mut self) -> bool {
        match self.peek() {
            Some(b'\'') => self.q_name(),
            Some(b) if is_nondigit(b) => {
                while self
                    .peek()
                    .is_some_and(|b| is_nondigit(b) || b.is_ascii_digit())
                {
                    self.i += 1;
                }
                true
            }
            _ => false,
        }
    }

    /// `"'" (qChar | escape) {qChar | escape} "'"`
    fn q_name(&mut self) -> bool {
        self.i += 1;
        let start = self.i;
        loop {
            match self.peek() {
                Some(b'\'') if self.i > start => {
                    self.i += 1;
                    return true;
                }
                Some(b'\\') => {
                    self.i += 1;
                    match self.peek() {
                        Some(
                            b'\'' | b'"' | b'?' | b'\\' | b'a' | b'b' | b'f' | b'n' | b'r' | b't'
                            | b'v',
                        ) => self.i += 1,
                        _ => return false,
                    }
                }
                Some(b) if is_q_char(b) => self.i += 1,
                _ => return false,
            }
        }
    }

    /// `"[" unsignedInteger {"," unsignedInteger} "]"`
    fn array_indices(&mut self) -> bool {
        self.i += 1;
        loop {
            if !self.unsigned_integer() {
                return false;
            }
            if self.eat(b']') {
                return true;
            }
            if !self.eat(b',') {
                return false;
            }
        }
    }

    fn unsigned_integer(&mut self) -> bool {
        let start = self.i;
        while self.peek().is_some_and(|b| b.is_ascii_digit()) {
            self.i += 1;
        }
        self.i > start
    }
}

fn is_nondigit(b: u8) -> bool {
    b == b'_' || b.is_ascii_alphabetic()
}

fn is_q_char(b: u8) -> bool {
    is_nondigit(b) || b.is_ascii_digit() || b"!#$%&()*+,-./:;<>=?@[]^{}|~ ".contains(&b)
}

/// `modelIdentifier` prefixes C function names and names the shared library.
pub(crate) fn is_c_identifier(s: &str) -> bool {
    let mut bytes = s.bytes();
    bytes.next().is_some_and(is_nondigit) && bytes.all(|b| is_nondigit(b) || b.is_ascii_digit())
}

/// The first character XML 1.0 cannot carry at all (not even as a character reference).
pub(crate) fn illegal_xml_char(s: &str) -> Option<char> {
    s.chars().find(|&c| {
        !matches!(c,
            '\t' | '\n' | '\r'
            | '\u{20}'..='\u{D7FF}'
            | '\u{E000}'..='\u{FFFD}'
            | '\u{10000}'..='\u{10FFFF}')
    })
}

/// `xs:normalizedString` excludes tab, line feed and carriage return.
pub(crate) fn is_normalized_string(s: &str) -> bool {
    !s.contains(['\t', '\n', '\r'])
}

/// `xs:dateTime`: `[-]YYYY-MM-DDThh:mm:ss[.fff][Z|(+|-)hh:mm]`, with field ranges checked.
pub(crate) fn is_date_time(s: &str) -> bool {
    let s = s.strip_prefix('-').unwrap_or(s);
    let Some((date, time)) = s.split_once('T') else {
        return false;
    };
    let mut parts = date.splitn(3, '-');
    let (Some(y), Some(mo), Some(d)) = (parts.next(), parts.next(), parts.next()) else {
        return false;
    };
    if y.len() < 4 || (y.len() > 4 && y.starts_with('0')) || mo.len() != 2 || d.len() != 2 {
        return false;
    }
    let (Some(year), Some(month), Some(day)) = (digits(y), digits(mo), digits(d)) else {
        return false;
    };
    if year == 0 {
        return false;
    }
    let leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
    let month_days = match month {
        1 | 3 | 5 | 7 | 8 | 10 | 12 => 31,
        4 | 6 | 9 | 11 => 30,
        2 if leap => 29,
        2 => 28,
        _ => return false,
    };
    if day == 0 || day > month_days {
        return false;
    }

    let (clock, zone) = match time.find(['Z', '+', '-']) {
        Some(i) => time.split_at(i),
        None => (time, ""),
    };
    if !(zone.is_empty() || zone == "Z" || is_zone_offset(&zone[1..])) {
        return false;
    }
    let (hms, fraction) = match clock.split_once('.') {
        Some((hms, f)) => (hms, Some(f)),
        None => (clock, None),
    };
    if fraction.is_some_and(|f| digits(f).is_none()) {
        return false;
    }
    let Some([h, m, sec]) = fields(hms, ':') else {
        return false;
    };
    let (Some(h), Some(m), Some(sec)) = (two_digits(h), two_digits(m), two_digits(sec)) else {
        return false;
    };
    let fraction_zero = fraction.is_none_or(|f| f.bytes().all(|b| b == b'0'));
    (h < 24 && m < 60 && sec < 60) || (h == 24 && m == 0 && sec == 0 && fraction_zero)
}

fn is_zone_offset(s: &str) -> bool {
    let Some([h, m]) = fields(s, ':') else {
        return false;
    };
    matches!((two_digits(h), two_digits(m)), (Some(h), Some(m)) if (h < 14 && m < 60) || (h == 14 && m == 0))
}

/// Exactly `N` fields separated by `sep`.
fn fields<const N: usize>(s: &str, sep: char) -> Option<[&str; N]> {
    let mut out = [""; N];
    let mut parts = s.split(sep);
    for slot in &mut out {
        *slot = parts.next()?;
    }
    parts.next().is_none().then_some(out)
}

fn two_digits(s: &str) -> Option<u64> {
    if s.len() == 2 { digits(s) } else { None }
}

fn digits(s: &str) -> Option<u64> {
    if s.is_empty() || !s.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    s.parse().ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn structured_names() {
        for ok in [
            "x",
            "_a1",
            "imu.gyro.bias[2]",
            "a[1,2].b",
            "der(pos.x)",
            "der(x,2)",
            "'a b'.c",
            "'it\\'s'",
        ] {
            assert!(is_structured_name(ok), "{ok}");
        }
        for bad in [
            "", "1x", "a.", ".a", "a[]", "a[1", "a b", "der(x", "der()", "''", "a[-1]", "x-y",
        ] {
            assert!(!is_structured_name(bad), "{bad}");
        }
    }

    #[test]
    fn date_times() {
        for ok in [
            "2024-05-01T12:00:00Z",
            "2024-02-29T23:59:59.125+01:00",
            "2024-05-01T12:00:00",
            "2024-05-01T24:00:00-05:30",
        ] {
            assert!(is_date_time(ok), "{ok}");
        }
        for bad in [
            "2024-05-01",
            "2023-02-29T00:00:00Z",
            "2024-13-01T00:00:00Z",
            "2024-05-01T12:00Z",
            "2024-05-01 12:00:00Z",
            "2024-05-01T12:00:00+1:00",
            "2024-05-01T24:00:01Z",
        ] {
            assert!(!is_date_time(bad), "{bad}");
        }
    }

    #[test]
    fn lexical_helpers() {
        assert!(is_c_identifier("Truth_1"));
        assert!(!is_c_identifier("1truth"));
        assert!(!is_c_identifier("ins-fmu"));
        assert!(!is_c_identifier(""));
        assert_eq!(illegal_xml_char("ok\tline\n"), None);
        assert_eq!(illegal_xml_char("nul\u{0}"), Some('\u{0}'));
        assert_eq!(illegal_xml_char("\u{FFFF}"), Some('\u{FFFF}'));
    }
}
