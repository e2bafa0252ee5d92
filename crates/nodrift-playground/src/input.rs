//! One set of input checks for the URL hash, the widgets and the conversions view's paste box.
//!
//! Each quantity has one [`Limit`], defined once next to the view that uses it; the widget
//! gets its range and its text parser from the limit ([`drag`], [`Limit::slider`]) and the
//! hash parser checks against the same limit ([`crate::route::Params::f32_in`]). What makes a
//! rotation or a matrix valid is the core's business (its `Result`s); this module only knows
//! numbers: finite, inside a range, written so that they read back to the same bits.

/// A closed range a quantity must lie in, with the name the messages give it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Limit {
    /// The quantity's name in messages ("scale", "key angle").
    pub(crate) name: &'static str,
    /// Smallest allowed value.
    pub(crate) min: f32,
    /// Largest allowed value.
    pub(crate) max: f32,
}

/// Why a number was refused or changed.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum InputError {
    /// Not a number at all ("abc", "").
    NotANumber(String),
    /// NaN or an infinity (also a decimal too large for f32, which parses to infinity).
    NonFinite(String),
    /// A finite number outside the limit.
    OutOfRange {
        /// The value given.
        value: f32,
        /// The limit it broke.
        limit: Limit,
    },
}

impl core::fmt::Display for InputError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Self::NotANumber(s) => write!(f, "\"{s}\" is not a number"),
            Self::NonFinite(s) => write!(f, "\"{s}\" is not a finite number"),
            Self::OutOfRange { value, limit } => write!(
                f,
                "{} {} is outside {} to {}",
                limit.name,
                format_f32(*value),
                format_f32(limit.min),
                format_f32(limit.max)
            ),
        }
    }
}

impl Limit {
    /// A limit named `name` from `min` to `max`.
    #[must_use]
    pub(crate) const fn new(name: &'static str, min: f32, max: f32) -> Self {
        Self { name, min, max }
    }

    /// `v` if it is finite and inside the limit.
    ///
    /// # Errors
    ///
    /// [`InputError::NonFinite`] or [`InputError::OutOfRange`].
    pub(crate) fn check(self, v: f32) -> Result<f32, InputError> {
        if !v.is_finite() {
            return Err(InputError::NonFinite(v.to_string()));
        }
        if v < self.min || v > self.max {
            return Err(InputError::OutOfRange {
                value: v,
                limit: self,
            });
        }
        Ok(v)
    }

    /// `v` moved into the limit (a finite `v` only).
    #[must_use]
    pub(crate) fn clamp(self, v: f32) -> f32 {
        v.clamp(self.min, self.max)
    }

    /// The range for an egui widget.
    #[must_use]
    pub(crate) fn range(self) -> core::ops::RangeInclusive<f32> {
        self.min..=self.max
    }

    /// A slider over the limit whose typed text goes through [`parse_f32`]: a text that is not
    /// a finite number leaves the value as it was; a number outside the limit is moved into
    /// it, as a link's value is ([`crate::route::Params::f32_in`]).
    pub(crate) fn slider(self, value: &mut f32) -> egui::Slider<'_> {
        egui::Slider::new(value, self.range()).custom_parser(move |s| parser(self, s))
    }
}

/// What the widgets' text parser returns: a finite number moved into the limit, or nothing
/// (egui then keeps the old value).
fn parser(limit: Limit, s: &str) -> Option<f64> {
    parse_f32(s).ok().map(|v| f64::from(limit.clamp(v)))
}

/// A drag value over the limit; typed text as for [`Limit::slider`].
pub(crate) fn drag(value: &mut f32, limit: Limit) -> egui::DragValue<'_> {
    egui::DragValue::new(value)
        .range(limit.range())
        .custom_parser(move |s| parser(limit, s))
}

/// Parses one decimal number. `NaN`, `inf` and decimals beyond f32's range are refused.
///
/// # Errors
///
/// [`InputError::NotANumber`] or [`InputError::NonFinite`].
pub(crate) fn parse_f32(s: &str) -> Result<f32, InputError> {
    parse_finite(s, f32::is_finite)
}

/// Parses one decimal number as f64; as [`parse_f32`].
///
/// # Errors
///
/// [`InputError::NotANumber`] or [`InputError::NonFinite`].
pub(crate) fn parse_f64(s: &str) -> Result<f64, InputError> {
    parse_finite(s, f64::is_finite)
}

/// A number of type `T`, refused unless `finite` (a decimal beyond the type's range parses as
/// an infinity).
fn parse_finite<T: core::str::FromStr + Copy>(
    s: &str,
    finite: fn(T) -> bool,
) -> Result<T, InputError> {
    let t = s.trim();
    let v: T = t
        .parse()
        .map_err(|_| InputError::NotANumber(t.to_owned()))?;
    if finite(v) {
        Ok(v)
    } else {
        Err(InputError::NonFinite(t.to_owned()))
    }
}

/// The shortest text that parses back to exactly `v`: Rust's `{}` and `{:e}` are both
/// shortest-round-trip; the plain one is taken unless the exponent form is more than two
/// characters shorter (`0.001` and `1000`, but `1e-30` rather than 32 characters of zeros,
/// and `1e7`). `-0` stays `-0`: the URL keeps the bits.
#[must_use]
pub(crate) fn format_f32(v: f32) -> String {
    shorter(format!("{v}"), format!("{v:e}"))
}

/// [`format_f32`] for f64.
#[must_use]
pub(crate) fn format_f64(v: f64) -> String {
    shorter(format!("{v}"), format!("{v:e}"))
}

fn shorter(plain: String, exp: String) -> String {
    if exp.len() + 2 < plain.len() {
        exp
    } else {
        plain
    }
}

/// Comma-joined [`format_f32`]s.
#[must_use]
pub(crate) fn join_f32(values: &[f32]) -> String {
    values
        .iter()
        .map(|v| format_f32(*v))
        .collect::<Vec<_>>()
        .join(",")
}

/// Notes about a link's values that were refused or moved into their limits, for the view to
/// show next to its controls (a link never changes the state silently).
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Notes(pub(crate) Vec<String>);

impl Notes {
    /// Adds a note about `key`.
    pub(crate) fn add(&mut self, key: &str, text: impl core::fmt::Display) {
        self.0.push(format!("link: {key}: {text}"));
    }

    /// Shows the notes (nothing when there are none).
    pub(crate) fn ui(&self, ui: &mut egui::Ui) {
        for n in &self.0 {
            ui.colored_label(crate::style::NOTE, n);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A small deterministic generator (xorshift), so the property tests need no crate.
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> u64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            self.0
        }
    }

    #[test]
    fn every_finite_f32_round_trips_through_its_text() {
        let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
        let mut checked = 0;
        for _ in 0..200_000 {
            let v = f32::from_bits(rng.next() as u32);
            if !v.is_finite() {
                continue;
            }
            let s = format_f32(v);
            let back = parse_f32(&s).unwrap_or_else(|e| panic!("{v:e}: {s:?}: {e}"));
            assert_eq!(back.to_bits(), v.to_bits(), "{v:e} written as {s:?}");
            checked += 1;
        }
        assert!(checked > 190_000);
        for v in [
            0.0,
            -0.0,
            1e-30,
            1e-7,
            f32::MIN_POSITIVE,
            1e-45,
            f32::MAX,
            3e38,
            0.1,
            1.7,
        ] {
            assert_eq!(parse_f32(&format_f32(v)).map(f32::to_bits), Ok(v.to_bits()));
        }
    }

    #[test]
    fn every_finite_f64_round_trips_through_its_text() {
        let mut rng = Rng(0xD1B5_4A32_D192_ED03);
        for _ in 0..100_000 {
            let v = f64::from_bits(rng.next());
            if !v.is_finite() {
                continue;
            }
            let s = format_f64(v);
            assert_eq!(parse_f64(&s).map(f64::to_bits), Ok(v.to_bits()), "{s}");
        }
    }

    #[test]
    fn texts_are_short() {
        assert_eq!(format_f32(1e-30), "1e-30");
        assert_eq!(format_f32(1e-7), "1e-7");
        assert_eq!(format_f32(1.7), "1.7");
        assert_eq!(format_f32(100.0), "100");
        assert_eq!(format_f32(1e7), "1e7");
        assert_eq!(format_f32(0.001), "0.001");
        assert_eq!(format_f32(1000.0), "1000");
        assert_eq!(format_f32(1e5), "1e5");
        assert_eq!(format_f32(0.0573), "0.0573");
        assert_eq!(format_f32(3e38), "3e38");
        assert_eq!(format_f32(0.0), "0");
        assert_eq!(format_f32(-0.0), "-0");
        assert_eq!(format_f64(1e7), "1e7");
        assert_eq!(join_f32(&[1.0, -2.5, 0.0]), "1,-2.5,0");
    }

    #[test]
    fn non_finite_and_garbage_are_refused() {
        for s in ["NaN", "nan", "inf", "-inf", "infinity", "1e39", "-1e39"] {
            assert!(matches!(parse_f32(s), Err(InputError::NonFinite(_))), "{s}");
        }
        for s in ["", "abc", "1,2", "0x10"] {
            assert!(
                matches!(parse_f32(s), Err(InputError::NotANumber(_))),
                "{s}"
            );
        }
        assert_eq!(parse_f32(" 2.5 "), Ok(2.5));
    }

    #[test]
    fn limits_check_and_name_the_range() {
        let l = Limit::new("scale", 0.001, 1000.0);
        assert_eq!(l.check(2.0), Ok(2.0));
        assert_eq!(l.check(0.001), Ok(0.001));
        let e = l
            .check(-5.0)
            .map_or_else(|e| e.to_string(), |v| v.to_string());
        assert_eq!(e, "scale -5 is outside 0.001 to 1000");
        assert!(l.check(1e30).is_err());
        assert!(l.check(f32::NAN).is_err());
        assert_eq!(l.clamp(1e30), 1000.0);
        assert_eq!(parser(l, "inf"), None);
        assert_eq!(parser(l, "3"), Some(3.0));
        assert_eq!(parser(l, "1e30"), Some(1000.0));
        assert_eq!(parser(l, "-5"), Some(f64::from(0.001_f32)));
        assert_eq!(parser(l, "NaN"), None);
    }
}
