//! URL-hash routing: `#<view key>`, optionally followed by `?key=value&key=value` with the
//! view's shareable parameters. Which keys exist is the views' business (`View::key`).

use std::str::FromStr;

use crate::input::{InputError, Limit, Notes, parse_f32};
// The URL's number format is the input module's (lossless); re-exported for the views.
pub(crate) use crate::input::{format_f32, join_f32};

/// Parameters as ordered key-value pairs.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Params(pub(crate) Vec<(String, String)>);

impl Params {
    /// Adds a pair.
    pub(crate) fn push(&mut self, key: &str, value: impl ToString) {
        self.0.push((key.to_owned(), value.to_string()));
    }

    /// Adds a float, written so that it reads back to the same bits.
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

    /// The float at `key`, checked as the widget for it checks a typed value: `None` when the
    /// key is absent; refused (with a note, `None`) when it is not a finite number; moved into
    /// `limit` (with a note) when outside it.
    #[must_use]
    pub(crate) fn f32_in(&self, key: &str, limit: Limit, notes: &mut Notes) -> Option<f32> {
        let v = match parse_f32(self.raw(key)?) {
            Ok(v) => v,
            Err(e) => {
                notes.add(key, format_args!("{e}, ignored"));
                return None;
            }
        };
        Some(clamp_noted(key, v, limit, notes))
    }

    /// `N` comma-separated floats at `key`, each checked as by [`Params::f32_in`]; the whole
    /// key is ignored (with a note) when one is not a finite number or the count is wrong.
    #[must_use]
    pub(crate) fn floats_in<const N: usize>(
        &self,
        key: &str,
        limit: Limit,
        notes: &mut Notes,
    ) -> Option<[f32; N]> {
        let raw = self.raw(key)?;
        let parts: Vec<&str> = raw.split(',').collect();
        if parts.len() != N {
            notes.add(
                key,
                format_args!("{} numbers where {N} are needed, ignored", parts.len()),
            );
            return None;
        }
        let mut out = [0.0; N];
        for (o, part) in out.iter_mut().zip(parts) {
            match parse_f32(part) {
                Ok(v) => *o = v,
                Err(e) => {
                    notes.add(key, format_args!("{e}, ignored"));
                    return None;
                }
            }
        }
        for o in &mut out {
            *o = clamp_noted(key, *o, limit, notes);
        }
        Some(out)
    }
}

/// `v` moved into `limit`, with a note when it was outside.
fn clamp_noted(key: &str, v: f32, limit: Limit, notes: &mut Notes) -> f32 {
    let c = limit.clamp(v);
    if c.to_bits() != v.to_bits() {
        let e = InputError::OutOfRange { value: v, limit };
        notes.add(key, format_args!("{e}, set to {}", format_f32(c)));
    }
    c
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
        let mut notes = Notes::default();
        let l = Limit::new("angle", -180.0, 180.0);
        assert_eq!(
            Route::parse(&s)
                .params
                .floats_in::<3>("angles", l, &mut notes),
            Some([1.0, -2.5, 0.0])
        );
        assert!(notes.0.is_empty());
    }

    #[test]
    fn hostile_values_are_refused_or_clamped_with_a_note() {
        let p = Route::parse("#x?a=NaN&b=1e30&c=-inf,0,0&d=1,2&e=abc&f=-5,0.5,1e-30").params;
        let l = Limit::new("v", -1.0, 1.0);
        let mut notes = Notes::default();
        assert_eq!(p.f32_in("a", l, &mut notes), None);
        assert_eq!(p.f32_in("b", l, &mut notes), Some(1.0));
        assert_eq!(p.floats_in::<3>("c", l, &mut notes), None);
        assert_eq!(p.floats_in::<3>("d", l, &mut notes), None);
        assert_eq!(p.f32_in("e", l, &mut notes), None);
        assert_eq!(p.f32_in("missing", l, &mut notes), None);
        assert_eq!(notes.0.len(), 5, "{notes:?}");
        let f = p.floats_in::<3>("f", l, &mut notes);
        assert_eq!(f, Some([-1.0, 0.5, 1e-30]));
        assert_eq!(notes.0.len(), 6);
        assert!(notes.0[5].contains("set to -1"), "{}", notes.0[5]);
    }
}
