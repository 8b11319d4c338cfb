//! Serde support for fixed-size arrays of any (const generic) length, without `alloc`.
//!
//! Serde implements its traits for `[T; N]` only for literal lengths up to 32, so a struct that is
//! generic over `N` cannot derive them. These helpers (de)serialise `[T; N]` as a tuple (a JSON
//! array) and reject sequences of the wrong length; [`nested`] does the same for `[[T; M]; N]`.

use core::fmt;
use core::marker::PhantomData;

use serde::de::{self, Deserialize, Deserializer, IgnoredAny, SeqAccess, Visitor};
use serde::ser::{Serialize, SerializeTuple, Serializer};

/// Serialises `[T; N]` as a tuple of `N` elements.
pub(crate) fn serialize<S, T, const N: usize>(array: &[T; N], s: S) -> Result<S::Ok, S::Error>
where
    S: Serializer,
    T: Serialize,
{
    let mut t = s.serialize_tuple(N)?;
    for x in array {
        t.serialize_element(x)?;
    }
    t.end()
}

/// Deserialises exactly `N` elements into `[T; N]`.
pub(crate) fn deserialize<'de, D, T, const N: usize>(d: D) -> Result<[T; N], D::Error>
where
    D: Deserializer<'de>,
    T: Deserialize<'de> + Copy + Default,
{
    d.deserialize_tuple(N, ArrayVisitor::<T, N>(PhantomData))
}

struct ArrayVisitor<T, const N: usize>(PhantomData<T>);

impl<'de, T, const N: usize> Visitor<'de> for ArrayVisitor<T, N>
where
    T: Deserialize<'de> + Copy + Default,
{
    type Value = [T; N];

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "an array of length {N}")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<[T; N], A::Error> {
        let mut out = [T::default(); N];
        for (i, slot) in out.iter_mut().enumerate() {
            *slot = seq.next_element()?.ok_or_else(|| de::Error::invalid_length(i, &self))?;
        }
        if seq.next_element::<IgnoredAny>()?.is_some() {
            return Err(de::Error::invalid_length(N + 1, &self));
        }
        Ok(out)
    }
}

/// A `[T; N]` that implements the serde traits itself (used as the element of [`nested`]).
#[derive(Clone, Copy)]
struct Row<T, const N: usize>([T; N]);

impl<T: Copy + Default, const N: usize> Default for Row<T, N> {
    fn default() -> Self {
        Self([T::default(); N])
    }
}

impl<T: Serialize, const N: usize> Serialize for Row<T, N> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        serialize(&self.0, s)
    }
}

impl<'de, T: Deserialize<'de> + Copy + Default, const N: usize> Deserialize<'de> for Row<T, N> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        deserialize(d).map(Self)
    }
}

/// (De)serialisation of a two-dimensional array `[[T; M]; N]` as an array of arrays.
pub(crate) mod nested {
    use super::*;

    /// Serialises `[[T; M]; N]` as `N` tuples of `M` elements.
    pub(crate) fn serialize<S, T, const M: usize, const N: usize>(
        array: &[[T; M]; N],
        s: S,
    ) -> Result<S::Ok, S::Error>
    where
        S: Serializer,
        T: Serialize,
    {
        let mut t = s.serialize_tuple(N)?;
        for row in array {
            t.serialize_element(&RowRef(row))?;
        }
        t.end()
    }

    /// Deserialises `N` rows of exactly `M` elements.
    pub(crate) fn deserialize<'de, D, T, const M: usize, const N: usize>(
        d: D,
    ) -> Result<[[T; M]; N], D::Error>
    where
        D: Deserializer<'de>,
        T: Deserialize<'de> + Copy + Default,
    {
        let rows: [Row<T, M>; N] = super::deserialize(d)?;
        let mut out = [[T::default(); M]; N];
        for (o, r) in out.iter_mut().zip(rows.iter()) {
            *o = r.0;
        }
        Ok(out)
    }

    struct RowRef<'a, T, const M: usize>(&'a [T; M]);

    impl<T: Serialize, const M: usize> Serialize for RowRef<'_, T, M> {
        fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
            super::serialize(self.0, s)
        }
    }
}
