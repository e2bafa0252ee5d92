//! URL-hash routing: `#<view key>`, optionally followed by `?key=value&key=value` with the
//! view's shareable parameters. Which keys exist is the views' business (`View::key`).

use std::str::FromStr;

/// Parameters as ordered key-value pairs.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Params(pub(crate) Vec<(String, String)>);

impl Params {
    /// Adds a pair.
    pub(crate) fn push(&mut self, key: &str, value: impl ToString) {
        self.0.push((key.to_owned(), value.to_string()));
    }

    /// Adds a float with a compact, exact-enough representation.
    pub(crate) fn push_f32(&mut self, key: &str, value: f32) {
        self.push(key, format_f32(value));
    }

    /// The raw value of `key`.
    #[must_use]
    pub(crate) fn raw(&self, key: &str) -> Option<&str> {
        self.0
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }

    /// The parsed value of `key`.
    #[must_use]
    pub(crate) fn get<T: FromStr>(&self, key: &str) -> Option<T> {
        self.raw(key).and_then(|v| v.parse().ok())
    }

    /// A finite float.
    #[must_use]
    pub(crate) fn f32(&self, key: &str) -> Option<f32> {
        self.get::<f32>(key).filter(|v| v.is_finite())
    }

    /// `n` comma-separated finite floats.
    #[must_use]
    pub(crate) fn floats<const N: usize>(&self, key: &str) -> Option<[f32; N]> {
        let raw = self.raw(key)?;
        let values: Vec<f32> = raw
            .split(',')
            .map(|s| s.trim().parse::<f32>())
            .collect::<Result<_, _>>()
            .ok()?;
        let arr: [f32; N] = values.try_into().ok()?;
        arr.iter().all(|v| v.is_finite()).then_some(arr)
    }
}

/// Formats a float with at most 5 significant decimals, trimming zeros.
#[must_use]
pub(crate) fn format_f32(v: f32) -> String {
    let s = format!("{v:.5}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".to_owned()
    } else {
        s.to_owned()
    }
}

/// Comma-joined floats.
#[must_use]
pub(crate) fn join_f32(values: &[f32]) -> String {
    values
        .iter()
        .map(|v| format_f32(*v))
        .collect::<Vec<_>>()
        .join(",")
}

/// A parsed hash.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Route {
    /// The view's key, as written (empty when the hash names none; the shell shows its first
    /// view for a key it does not know).
    pub(crate) view: String,
    /// The parameters after `?`.
    pub(crate) params: Params,
}

impl Route {
    /// Parses `#view?k=v&k=v` (the `#` is optional).
    #[must_use]
    pub(crate) fn parse(hash: &str) -> Self {
        let hash = hash.strip_prefix('#').unwrap_or(hash);
        let (view, query) = hash.split_once('?').unwrap_or((hash, ""));
        let params = query
            .split('&')
            .filter(|kv| !kv.is_empty())
            .map(|kv| {
                let (k, v) = kv.split_once('=').unwrap_or((kv, ""));
                (decode(k), decode(v))
            })
            .collect();
        Self {
            view: view.to_owned(),
            params: Params(params),
        }
    }

    /// The hash string, with `#`.
    #[must_use]
    pub(crate) fn format(&self) -> String {
        let mut s = format!("#{}", self.view);
        for (i, (k, v)) in self.params.0.iter().enumerate() {
            s.push(if i == 0 { '?' } else { '&' });
            s.push_str(&encode(k));
            s.push('=');
            s.push_str(&encode(v));
        }
        s
    }
}

fn encode(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for b in s.bytes() {
        if b.is_ascii_alphanumeric() || b"-_.,~".contains(&b) {
            out.push(b as char);
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    out
}

fn decode(s: &str) -> String {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%'
            && i + 2 < bytes.len()
            && let Some(v) = s
                .get(i + 1..i + 3)
                .and_then(|h| u8::from_str_radix(h, 16).ok())
        {
            out.push(v);
            i += 3;
            continue;
        }
        out.push(if bytes[i] == b'+' { b' ' } else { bytes[i] });
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trips() {
        let mut r = Route {
            view: "gimbal".to_owned(),
            params: Params::default(),
        };
        r.params.push("order", "XYZ-ext");
        r.params.push_f32("a", 0.5);
        r.params.push("angles", join_f32(&[1.0, -2.5, 0.0]));
        let s = r.format();
        assert_eq!(s, "#gimbal?order=XYZ-ext&a=0.5&angles=1,-2.5,0");
        assert_eq!(Route::parse(&s), r);
        assert_eq!(
            Route::parse(&s).params.floats::<3>("angles"),
            Some([1.0, -2.5, 0.0])
        );
    }
}
