//! What the options structs share: the error naming an option, and (with the `serde` feature) the
//! reading of options from JS-style objects.
//!
//! Every options struct (`RefineOptions`, `Mesh3dOptions`, `SmoothOptions`, ...) has its names, its
//! defaults and its `check()` here in the core, so that the Rust API, the CLI and the npm package
//! accept and refuse the same values. Errors name the option as JavaScript writes it (camelCase:
//! `minAngle`, `radiusEdge`, `maxVolume`). With the `serde` feature the structs implement
//! `Deserialize` with those names, every field optional (its default) and an unknown name an
//! error naming it; counts are read from numbers (a non-negative integer, `Infinity` for "no
//! limit" where the count is a budget).

use crate::error::Error;

/// The error of an option `name` (camelCase) whose value `v` is not `expected`:
/// `name: v: expected ...`.
pub(crate) fn invalid(name: &'static str, v: f64, expected: &str) -> Error {
    Error::InvalidArgument { argument: name, message: format!("{}: expected {expected}", js_number(v)) }
}

/// A number as JavaScript prints it (Rust prints infinity as `inf`).
pub(crate) fn js_number(v: f64) -> String {
    match v {
        f64::INFINITY => "Infinity".into(),
        f64::NEG_INFINITY => "-Infinity".into(),
        _ => v.to_string(),
    }
}

#[cfg(feature = "serde")]
pub use reading::{count, field_names, finite_count};

#[cfg(feature = "serde")]
mod reading {
    use super::js_number;
    use serde::de::{self, Deserializer, Visitor};

    /// The largest count read from a number (`Infinity` and larger values become this).
    const MAX_COUNT: f64 = u32::MAX as f64;

    struct Count {
        infinity: bool,
    }

    impl Count {
        fn expected(&self) -> &'static str {
            if self.infinity {
                "a non-negative integer (Infinity: no limit)"
            } else {
                "a non-negative integer"
            }
        }
    }

    impl Visitor<'_> for Count {
        type Value = usize;
        fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
            f.write_str(self.expected())
        }
        fn visit_u64<E: de::Error>(self, v: u64) -> Result<usize, E> {
            Ok(v.min(u32::MAX as u64) as usize)
        }
        fn visit_i64<E: de::Error>(self, v: i64) -> Result<usize, E> {
            if v < 0 {
                return Err(E::custom(format!("{v}: expected {}", self.expected())));
            }
            self.visit_u64(v as u64)
        }
        fn visit_f64<E: de::Error>(self, v: f64) -> Result<usize, E> {
            let whole = v >= 0.0 && (v.fract() == 0.0 || (self.infinity && v == f64::INFINITY));
            if !whole {
                return Err(E::custom(format!("{}: expected {}", js_number(v), self.expected())));
            }
            Ok(v.min(MAX_COUNT) as usize)
        }
    }

    /// A count or budget: a non-negative integer, `Infinity` for no limit (for
    /// `#[serde(deserialize_with)]`).
    pub fn count<'de, D: Deserializer<'de>>(d: D) -> Result<usize, D::Error> {
        d.deserialize_f64(Count { infinity: true })
    }

    /// A count that must be finite (a non-negative integer).
    pub fn finite_count<'de, D: Deserializer<'de>>(d: D) -> Result<usize, D::Error> {
        d.deserialize_f64(Count { infinity: false })
    }

    /// The option names of an options struct, as its `Deserialize` reads them (camelCase), in
    /// declaration order; fields the binding sets itself (`#[serde(skip)]`, such as
    /// `RefineOptions::size`) are not among them.
    ///
    /// ```
    /// let names = crustmesh::options::field_names::<crustmesh::RefineOptions>();
    /// assert_eq!(names[0], "minAngle");
    /// ```
    pub fn field_names<T: de::DeserializeOwned>() -> &'static [&'static str] {
        let mut names: &'static [&'static str] = &[];
        let _ = T::deserialize(Names { out: &mut names });
        names
    }

    /// A deserializer that only records the field names a struct asks for.
    struct Names<'a> {
        out: &'a mut &'static [&'static str],
    }

    impl<'de> Deserializer<'de> for Names<'_> {
        type Error = de::value::Error;
        fn deserialize_any<V: Visitor<'de>>(self, _: V) -> Result<V::Value, Self::Error> {
            Err(de::Error::custom("field names only"))
        }
        fn deserialize_struct<V: Visitor<'de>>(
            self,
            _: &'static str,
            fields: &'static [&'static str],
            _: V,
        ) -> Result<V::Value, Self::Error> {
            *self.out = fields;
            Err(de::Error::custom("field names only"))
        }
        serde::forward_to_deserialize_any! {
            bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string bytes byte_buf option unit
            unit_struct newtype_struct seq tuple tuple_struct map enum identifier ignored_any
        }
    }
}
