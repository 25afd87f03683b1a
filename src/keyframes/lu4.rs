//! The keyframe program's 4 x 4 linear solve: LU with partial pivoting, written out for the
//! fixed size. It takes the same steps in the same order as nalgebra's `LU` (the pivot is the
//! first entry of largest magnitude at or below the diagonal; a zero column is skipped; the
//! multipliers are the column times the pivot's reciprocal; the triangular solves go column by
//! column), so it returns the same bits, without the generic code's cost.

/// The solution `x` of `a x = b`, or `None` when the factorisation meets a zero pivot (the
/// matrix is singular). `a` is indexed `[row][column]`.
// Indexed loops on purpose: see the first comment.
#[allow(clippy::needless_range_loop)]
pub(super) fn solve(mut a: [[f64; 4]; 4], mut b: [f64; 4]) -> Option<[f64; 4]> {
    // Every loop runs over all four indices with a test on the index, so that the compiler
    // unrolls them and settles the tests.
    let mut swaps = [usize::MAX; 4];
    for i in 0..4 {
        let mut piv = i;
        let mut largest = a[i][i].abs();
        for r in 0..4 {
            if r > i && a[r][i].abs() > largest {
                largest = a[r][i].abs();
                piv = r;
            }
        }
        let diag = a[piv][i];
        if diag == 0.0 {
            continue;
        }
        if piv != i {
            swaps[i] = piv;
            a.swap(i, piv);
        }
        let inv = 1.0 / diag;
        for r in 0..4 {
            if r > i {
                a[r][i] *= inv;
            }
        }
        for c in 0..4 {
            if c > i {
                let u = a[i][c];
                for r in 0..4 {
                    if r > i {
                        a[r][c] += -u * a[r][i];
                    }
                }
            }
        }
    }
    for (i, &piv) in swaps.iter().enumerate() {
        if piv != usize::MAX {
            b.swap(i, piv);
        }
    }
    for i in 0..4 {
        let coeff = b[i];
        for r in 0..4 {
            if r > i {
                b[r] += -coeff * a[r][i];
            }
        }
    }
    for i in (0..4).rev() {
        let diag = a[i][i];
        if diag == 0.0 {
            return None;
        }
        let coeff = b[i] / diag;
        b[i] = coeff;
        for r in 0..4 {
            if r < i {
                b[r] += -coeff * a[r][i];
            }
        }
    }
    Some(b)
}

#[cfg(test)]
mod tests {
    use nalgebra::{Matrix4, Vector4};
    use rand::{Rng, SeedableRng};

    use super::*;

    /// nalgebra's answer, for comparison.
    fn reference(a: [[f64; 4]; 4], b: [f64; 4]) -> Option<[f64; 4]> {
        let m = Matrix4::from_fn(|r, c| a[r][c]);
        let x = m.lu().solve(&Vector4::from(b))?;
        Some([x[0], x[1], x[2], x[3]])
    }

    fn bits(x: Option<[f64; 4]>) -> Option<[u64; 4]> {
        x.map(|v| v.map(f64::to_bits))
    }

    /// The same bits as nalgebra's LU on the program's kind of matrices (sums of outer products
    /// of rows plus a damping, with zero blocks when the place is a point), on random full
    /// matrices, and on singular ones with zero columns and ties of pivots.
    #[test]
    fn the_same_bits_as_nalgebra() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(17);
        let mut singular = 0;
        for case in 0..20_000 {
            let mut a = [[0.0; 4]; 4];
            let mut b = [0.0; 4];
            match case % 4 {
                0 => {
                    for row in &mut a {
                        for v in row.iter_mut() {
                            *v = rng.random_range(-2.0..2.0);
                        }
                    }
                }
                1 | 2 => {
                    let point = case % 4 == 2;
                    for _ in 0..rng.random_range(0..6) {
                        let mut j: [f64; 4] = std::array::from_fn(|_| rng.random_range(-1.0..1.0));
                        if point {
                            j[2] = 0.0;
                            j[3] = 0.0;
                        }
                        for r in 0..4 {
                            for c in 0..4 {
                                a[r][c] += j[r] * j[c];
                            }
                        }
                    }
                    let lambda = 10f64.powi(rng.random_range(-9..7));
                    for (k, row) in a.iter_mut().enumerate() {
                        row[k] += lambda;
                    }
                }
                _ => {
                    // Small integers: ties of pivot magnitudes, zero columns, singular systems.
                    for row in &mut a {
                        for v in row.iter_mut() {
                            *v = f64::from(rng.random_range(-2i32..=2));
                        }
                    }
                }
            }
            for v in &mut b {
                *v = rng.random_range(-3.0..3.0);
            }
            let (ours, theirs) = (solve(a, b), reference(a, b));
            singular += usize::from(theirs.is_none());
            assert_eq!(bits(ours), bits(theirs), "{a:?} {b:?}");
        }
        assert!(singular > 50, "{singular}");
    }
}
