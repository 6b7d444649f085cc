//! Spatial orders: points along a Hilbert curve over their bounding box, and the biased
//! randomized insertion order (BRIO; Amenta, Choi and Rote, 2003) built on it, in 2D and 3D.
//! Incremental Delaunay constructions insert in these orders so that each walk is short.

/// Bits per axis of the Hilbert curve that orders the insertions.
const HILBERT_BITS_2D: u32 = 16;

/// The index of the cell `(x, y)` (each below 2^HILBERT_BITS_2D) along a Hilbert curve.
fn hilbert_index_2d(mut x: u32, mut y: u32) -> u64 {
    let mut d: u64 = 0;
    let mut s: u32 = 1 << (HILBERT_BITS_2D - 1);
    while s > 0 {
        let rx = u32::from(x & s != 0);
        let ry = u32::from(y & s != 0);
        d += (s as u64) * (s as u64) * ((3 * rx) ^ ry) as u64;
        // Rotate the quadrant so that the curve continues.
        if ry == 0 {
            if rx == 1 {
                let full = (1u32 << HILBERT_BITS_2D) - 1;
                x = full - x;
                y = full - y;
            }
            std::mem::swap(&mut x, &mut y);
        }
        s >>= 1;
    }
    d
}

/// A biased randomized insertion order (Amenta, Choi and Rote): points in rounds (the last round
/// half of them, the one before a quarter, ...; a fixed hash decides, so the order is
/// deterministic), each round along the Hilbert curve. Random enough that points dense along curves
/// do not build long fans that later flip, local enough that walks stay short.
pub(crate) fn brio_order(coords: &[f64]) -> Vec<u32> {
    let hilbert = hilbert_order(coords);
    let rounds = brio_rounds(hilbert.len());
    let mut keyed: Vec<(u32, u32, u32)> =
        hilbert.iter().enumerate().map(|(k, &i)| (brio_round(i, rounds), k as u32, i)).collect();
    keyed.sort_unstable();
    keyed.into_iter().map(|(_, _, i)| i).collect()
}

/// The insertion order of [`triangulate`](crate::delaunay::triangulate): a scaffold of about one point in 16 (chosen by the same
/// fixed hash as [`brio_round`]) along the Hilbert curve, then the others along the Hilbert curve.
/// The scaffold keeps points dense along curves from building long fans that later flip (the
/// Hilbert order alone took 4-6x longer on 5k to 1M points along a closed curve, the crust's input);
/// the second pass stays as local as the plain Hilbert order, which BRIO's four rounds are not
/// (10-25% slower on uniform points).
pub(crate) fn scaffold_order(coords: &[f64]) -> Vec<u32> {
    let hilbert = hilbert_order(coords);
    let mut keyed: Vec<(u32, u32, u32)> =
        hilbert.iter().enumerate().map(|(k, &i)| (u32::from(brio_round(i, 5) != 0), k as u32, i)).collect();
    keyed.sort_unstable();
    keyed.into_iter().map(|(_, _, i)| i).collect()
}

/// The number of BRIO rounds for `n` points (1 to 4).
pub(crate) fn brio_rounds(n: usize) -> u32 {
    (usize::BITS - n.leading_zeros()).saturating_sub(6).clamp(1, 4)
}

/// The BRIO round of point `i` (0 first, `rounds - 1` holding about half the points), from a fixed
/// 64-bit mix of the index whose trailing zeros are geometrically distributed.
pub(crate) fn brio_round(i: u32, rounds: u32) -> u32 {
    let mut h = u64::from(i).wrapping_add(0x9e37_79b9_7f4a_7c15);
    h = (h ^ (h >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    h = (h ^ (h >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    h ^= h >> 31;
    rounds - 1 - h.trailing_zeros().min(rounds - 1)
}

/// The point indices in the order of a Hilbert curve over the points' bounding box (each axis
/// scaled by its own extent, 2^16 cells per axis).
pub(crate) fn hilbert_order(coords: &[f64]) -> Vec<u32> {
    let (mut x0, mut y0, mut x1, mut y1) = (f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY);
    for p in coords.chunks_exact(2) {
        x0 = x0.min(p[0]);
        y0 = y0.min(p[1]);
        x1 = x1.max(p[0]);
        y1 = y1.max(p[1]);
    }
    let cells = ((1u64 << HILBERT_BITS_2D) - 1) as f64;
    // Scale each axis by its own extent (halved first, so that 2^201-wide boxes do not overflow).
    let (sx, sy) = (0.5 * x1 - 0.5 * x0, 0.5 * y1 - 0.5 * y0);
    let cell = |v: f64, lo: f64, half: f64| {
        if half > 0.0 {
            (((0.5 * v - 0.5 * lo) / half) * cells).clamp(0.0, cells) as u32
        } else {
            0
        }
    };
    let mut order: Vec<(u64, u32)> = coords
        .chunks_exact(2)
        .enumerate()
        .map(|(i, p)| (hilbert_index_2d(cell(p[0], x0, sx), cell(p[1], y0, sy)), i as u32))
        .collect();
    order.sort_unstable();
    order.into_iter().map(|(_, i)| i).collect()
}

/// Bits per axis of the 3D Hilbert curve.
const HILBERT_BITS_3D: u32 = 21;

/// The index along a 3D Hilbert curve of the cell `x` (each coordinate below 2^HILBERT_BITS_3D), by
/// Skilling's transform ("Programming the Hilbert curve", 2004).
fn hilbert_index_3d(mut x: [u32; 3]) -> u64 {
    let m = 1u32 << (HILBERT_BITS_3D - 1);
    let mut q = m;
    while q > 1 {
        let p = q - 1;
        for i in 0..3 {
            if x[i] & q != 0 {
                x[0] ^= p;
            } else {
                let t = (x[0] ^ x[i]) & p;
                x[0] ^= t;
                x[i] ^= t;
            }
        }
        q >>= 1;
    }
    x[1] ^= x[0];
    x[2] ^= x[1];
    let mut t = 0;
    let mut q = m;
    while q > 1 {
        if x[2] & q != 0 {
            t ^= q - 1;
        }
        q >>= 1;
    }
    for v in x.iter_mut() {
        *v ^= t;
    }
    let mut h = 0u64;
    for b in (0..HILBERT_BITS_3D).rev() {
        for v in x {
            h = (h << 1) | u64::from((v >> b) & 1);
        }
    }
    h
}

/// The BRIO order of the points `ids`: rounds by a fixed hash of the index (the last round half of
/// the points), each along the Hilbert curve of the bounding box (each axis scaled by its extent).
pub(crate) fn brio_order_3d(pts: &[[f64; 3]], ids: &[u32]) -> Vec<u32> {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for &i in ids {
        let p = pts[i as usize];
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let cells = ((1u64 << HILBERT_BITS_3D) - 1) as f64;
    // Halved first, so that 2^202-wide boxes do not overflow.
    let half = [0.5 * hi[0] - 0.5 * lo[0], 0.5 * hi[1] - 0.5 * lo[1], 0.5 * hi[2] - 0.5 * lo[2]];
    let cell = |v: f64, k: usize| {
        if half[k] > 0.0 {
            (((0.5 * v - 0.5 * lo[k]) / half[k]) * cells).clamp(0.0, cells) as u32
        } else {
            0
        }
    };
    let rounds = brio_rounds(ids.len());
    let mut keyed: Vec<(u32, u64, u32)> = ids
        .iter()
        .map(|&i| {
            let p = pts[i as usize];
            (brio_round(i, rounds), hilbert_index_3d([cell(p[0], 0), cell(p[1], 1), cell(p[2], 2)]), i)
        })
        .collect();
    keyed.sort_unstable();
    keyed.into_iter().map(|(_, _, i)| i).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hilbert_is_a_bijection_on_a_small_grid() {
        let mut seen: Vec<u64> = Vec::new();
        let s = 1u32 << (HILBERT_BITS_3D - 2);
        for x in 0..4 {
            for y in 0..4 {
                for z in 0..4 {
                    seen.push(hilbert_index_3d([x * s, y * s, z * s]));
                }
            }
        }
        seen.sort_unstable();
        seen.dedup();
        assert_eq!(seen.len(), 64);
    }
}
