//! Error-free transformations and exact arithmetic on them: Knuth's two-sum, Dekker's split and
//! product (no fused multiply-add, so the same bits on every target, wasm32 included),
//! Shewchuk's nonoverlapping expansions, and double-word ("double-double") arithmetic. Every
//! exact predicate of [`super::predicates`] and [`super::power`] is built from these, and they
//! are written only here.
//!
//! # References
//!
//! - J. R. Shewchuk, *Adaptive precision floating-point arithmetic and fast robust geometric
//!   predicates*, Discrete & Computational Geometry 18, 1997.
//! - M. Joldes, J.-M. Muller and V. Popescu, *Tight and rigorous error bounds for basic building
//!   blocks of double-word arithmetic*, ACM TOMS 44, 2017.

/// `a + b` as `(rounded, error)`, exactly: `rounded + error == a + b` (Knuth's two-sum).
#[inline(always)]
pub fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let x = a + b;
    let bv = x - a;
    let av = x - bv;
    (x, (a - av) + (b - bv))
}

/// `a + b` as `(rounded, error)`, exactly, when `|a| >= |b|` or `a` is zero (Dekker's fast
/// two-sum).
#[inline(always)]
pub fn fast_two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    (s, b - (s - a))
}

/// `a - b` as `(rounded, error)`, exactly (Shewchuk's two-diff).
#[inline(always)]
pub fn two_diff(a: f64, b: f64) -> (f64, f64) {
    let x = a - b;
    let bv = a - x;
    let av = x + bv;
    (x, (a - av) + (bv - b))
}

/// Dekker's split of a double into two halves of at most 26 significant bits: `hi + lo == a`.
#[inline(always)]
pub fn split(a: f64) -> (f64, f64) {
    let c = 134_217_729.0 * a; // 2^27 + 1
    let hi = c - (c - a);
    (hi, a - hi)
}

/// `a * b` as `(rounded, error)`, exactly (Dekker's product on [`split`]s).
#[inline(always)]
pub fn two_product(a: f64, b: f64) -> (f64, f64) {
    let x = a * b;
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    let err = al * bl - (((x - ah * bh) - al * bh) - ah * bl);
    (x, err)
}

/// The exact sign of a sum of doubles: accumulate them into a nonoverlapping expansion (Shewchuk's
/// grow-expansion) whose largest component carries the sign.
pub fn expansion_sign(terms: &[f64]) -> i32 {
    let mut expansion: Vec<f64> = Vec::with_capacity(terms.len());
    for &t in terms {
        let mut q = t;
        for e in expansion.iter_mut() {
            let (sum, err) = two_sum(q, *e);
            *e = err;
            q = sum;
        }
        expansion.push(q);
        expansion.retain(|v| *v != 0.0);
    }
    // Components grow in magnitude towards the end; the last nonzero one decides the sign.
    match expansion.last() {
        Some(v) if *v > 0.0 => 1,
        Some(v) if *v < 0.0 => -1,
        _ => 0,
    }
}

/// A nonoverlapping expansion: an exact sum of doubles, in increasing magnitude, zeros removed.
#[derive(Debug, Clone)]
pub struct Expansion(pub Vec<f64>);

impl Expansion {
    /// The exact difference `a - b`.
    pub fn difference(a: f64, b: f64) -> Expansion {
        let (x, y) = two_sum(a, -b);
        Expansion([y, x].into_iter().filter(|&v| v != 0.0).collect())
    }

    /// Adds one double (Shewchuk's Grow-Expansion with zero elimination).
    pub fn grow(&self, b: f64) -> Expansion {
        let mut q = b;
        let mut out = Vec::with_capacity(self.0.len() + 1);
        for &e in &self.0 {
            let (x, h) = two_sum(q, e);
            if h != 0.0 {
                out.push(h);
            }
            q = x;
        }
        if q != 0.0 {
            out.push(q);
        }
        Expansion(out)
    }

    /// The exact sum of two expansions.
    pub fn add(&self, other: &Expansion) -> Expansion {
        other.0.iter().fold(self.clone(), |acc, &b| acc.grow(b))
    }

    /// The exact difference of two expansions.
    pub fn sub(&self, other: &Expansion) -> Expansion {
        other.0.iter().fold(self.clone(), |acc, &b| acc.grow(-b))
    }

    /// Multiplies by one double (Shewchuk's Scale-Expansion with zero elimination).
    pub fn scale(&self, b: f64) -> Expansion {
        let mut out = Vec::with_capacity(2 * self.0.len());
        let Some((&first, rest)) = self.0.split_first() else { return Expansion(out) };
        let (mut q, h) = two_product(first, b);
        if h != 0.0 {
            out.push(h);
        }
        for &e in rest {
            let (big, small) = two_product(e, b);
            let (s, h) = two_sum(q, small);
            if h != 0.0 {
                out.push(h);
            }
            let (s2, h2) = two_sum(big, s);
            if h2 != 0.0 {
                out.push(h2);
            }
            q = s2;
        }
        if q != 0.0 {
            out.push(q);
        }
        Expansion(out)
    }

    /// The exact product of two expansions.
    pub fn mul(&self, other: &Expansion) -> Expansion {
        other.0.iter().fold(Expansion(Vec::new()), |acc, &b| acc.add(&self.scale(b)))
    }

    /// The sign of the sum: that of its largest component.
    pub fn sign(&self) -> f64 {
        self.0.last().map_or(0.0, |&v| v.signum())
    }
}

/// Double-word arithmetic (a value is `hi + lo` with `|lo| <= u |hi|`), error-free transformations
/// without FMA (Dekker's product, so the same on every target, wasm32 included).
pub(crate) mod dw {
    use super::split;

    #[derive(Clone, Copy)]
    pub(crate) struct Dw(f64, f64);

    #[inline(always)]
    fn two_sum(a: f64, b: f64) -> Dw {
        let (s, e) = super::two_sum(a, b);
        Dw(s, e)
    }

    #[inline(always)]
    fn fast_two_sum(a: f64, b: f64) -> Dw {
        let (s, e) = super::fast_two_sum(a, b);
        Dw(s, e)
    }

    /// The exact difference `a - b`.
    #[inline(always)]
    fn diff(a: f64, b: f64) -> Dw {
        two_sum(a, -b)
    }

    /// AccurateDWPlusDW (Joldes, Muller, Popescu 2017, Algorithm 6): relative error below 3 u^2.
    #[inline(always)]
    fn add(x: Dw, y: Dw) -> Dw {
        let s = two_sum(x.0, y.0);
        let t = two_sum(x.1, y.1);
        let c = s.1 + t.0;
        let v = fast_two_sum(s.0, c);
        let w = t.1 + v.1;
        fast_two_sum(v.0, w)
    }

    #[inline(always)]
    fn neg(x: Dw) -> Dw {
        Dw(-x.0, -x.1)
    }

    #[inline(always)]
    fn sub(x: Dw, y: Dw) -> Dw {
        add(x, neg(y))
    }

    /// A double word with the split of its high word (Dekker), computed once for all its products.
    #[derive(Clone, Copy)]
    struct Sp(Dw, f64, f64);

    #[inline(always)]
    fn sp(x: Dw) -> Sp {
        let (h, l) = split(x.0);
        Sp(x, h, l)
    }

    /// DWTimesDW1 (Joldes, Muller, Popescu 2017, Algorithm 10): relative error below 7 u^2. The
    /// exact product of the high words by Dekker's algorithm, on the precomputed splits.
    #[inline(always)]
    fn mul(x: Sp, y: Sp) -> Dw {
        let p = x.0 .0 * y.0 .0;
        let err = ((p - x.1 * y.1) - x.2 * y.1) - x.1 * y.2;
        let cl1 = x.2 * y.2 - err;
        let cl2 = x.0 .0 * y.0 .1 + x.0 .1 * y.0 .0;
        let cl3 = cl1 + cl2;
        fast_two_sum(p, cl3)
    }

    /// The `robust::insphere(pa, pb, pc, pd, pe)` determinant in double-word arithmetic (its high
    /// word; see `insphere_sign` for the error bound).
    #[inline(never)]
    pub(crate) fn insphere(pa: [f64; 3], pb: [f64; 3], pc: [f64; 3], pd: [f64; 3], pe: [f64; 3]) -> f64 {
        let d = |p: [f64; 3], k: usize| sp(diff(p[k], pe[k]));
        let (aex, bex, cex, dex) = (d(pa, 0), d(pb, 0), d(pc, 0), d(pd, 0));
        let (aey, bey, cey, dey) = (d(pa, 1), d(pb, 1), d(pc, 1), d(pd, 1));
        let (aez, bez, cez, dez) = (d(pa, 2), d(pb, 2), d(pc, 2), d(pd, 2));
        let minor = |x1: Sp, y2: Sp, x2: Sp, y1: Sp| sp(sub(mul(x1, y2), mul(x2, y1)));
        let ab = minor(aex, bey, bex, aey);
        let bc = minor(bex, cey, cex, bey);
        let cd = minor(cex, dey, dex, cey);
        let da = minor(dex, aey, aex, dey);
        let ac = minor(aex, cey, cex, aey);
        let bd = minor(bex, dey, dex, bey);
        let abc = sp(add(sub(mul(aez, bc), mul(bez, ac)), mul(cez, ab)));
        let bcd = sp(add(sub(mul(bez, cd), mul(cez, bd)), mul(dez, bc)));
        let cda = sp(add(add(mul(cez, da), mul(dez, ac)), mul(aez, cd)));
        let dab = sp(add(add(mul(dez, ab), mul(aez, bd)), mul(bez, da)));
        let lift = |x: Sp, y: Sp, z: Sp| sp(add(add(mul(x, x), mul(y, y)), mul(z, z)));
        let (alift, blift, clift, dlift) =
            (lift(aex, aey, aez), lift(bex, bey, bez), lift(cex, cey, cez), lift(dex, dey, dez));
        let det = add(sub(mul(dlift, abc), mul(clift, dab)), sub(mul(blift, cda), mul(alift, bcd)));
        det.0 + det.1
    }
}
