//! Small dense linear algebra on preallocated nalgebra matrices, so that a step allocates
//! nothing (nalgebra's decompositions of dynamic matrices allocate their results).

use nalgebra::storage::{RawStorage, RawStorageMut};
use nalgebra::{ArrayStorage, DMatrix, Dim, Matrix, Matrix3, Matrix4, SMatrix};

use super::scalar::Arithmetic;

/// out = alpha a b + beta out, by plain loops: nalgebra's gemm hands matrices above a small
/// size to matrixmultiply, which allocates packing buffers on every call.
pub(crate) fn multiply<R1, C1, S1, R2, C2, S2, R3, C3, S3>(
    out: &mut Matrix<f64, R3, C3, S3>,
    alpha: f64,
    a: &Matrix<f64, R1, C1, S1>,
    b: &Matrix<f64, R2, C2, S2>,
    beta: f64,
) where
    R1: Dim,
    C1: Dim,
    S1: RawStorage<f64, R1, C1>,
    R2: Dim,
    C2: Dim,
    S2: RawStorage<f64, R2, C2>,
    R3: Dim,
    C3: Dim,
    S3: RawStorageMut<f64, R3, C3>,
{
    debug_assert_eq!(a.ncols(), b.nrows());
    for j in 0..out.ncols() {
        for i in 0..out.nrows() {
            let mut sum = 0.0;
            for k in 0..a.ncols() {
                sum += a[(i, k)] * b[(k, j)];
            }
            out[(i, j)] = alpha * sum + if beta == 0.0 { 0.0 } else { beta * out[(i, j)] };
        }
    }
}

/// Solves a X = b in place by Gaussian elimination with partial pivoting: `a` is destroyed,
/// `b` becomes X. Returns false (leaving garbage) when `a` is singular to working precision.
pub(crate) fn lu_solve_in_place(a: &mut DMatrix<f64>, b: &mut DMatrix<f64>) -> bool {
    let n = a.nrows();
    debug_assert_eq!(a.ncols(), n);
    debug_assert_eq!(b.nrows(), n);
    let scale = a.amax();
    if scale.is_nan() || scale <= 0.0 || !scale.is_finite() {
        return false;
    }
    for column in 0..n {
        let mut pivot = column;
        for row in column + 1..n {
            if a[(row, column)].abs() > a[(pivot, column)].abs() {
                pivot = row;
            }
        }
        if a[(pivot, column)].abs() <= 1e-13 * scale {
            return false;
        }
        if pivot != column {
            a.swap_rows(pivot, column);
            b.swap_rows(pivot, column);
        }
        let diagonal = a[(column, column)];
        for row in column + 1..n {
            let factor = a[(row, column)] / diagonal;
            if factor == 0.0 {
                continue;
            }
            for k in column..n {
                a[(row, k)] -= factor * a[(column, k)];
            }
            for k in 0..b.ncols() {
                b[(row, k)] -= factor * b[(column, k)];
            }
        }
    }
    for k in 0..b.ncols() {
        for row in (0..n).rev() {
            let mut value = b[(row, k)];
            for j in row + 1..n {
                value -= a[(row, j)] * b[(j, k)];
            }
            b[(row, k)] = value / a[(row, row)];
        }
    }
    true
}

/// The product a b of a 3 x 3 matrix and a 3 x C one (C = 1: a vector), each entry summed
/// in nalgebra's order, (a_i0 b_0j + a_i1 b_1j) + a_i2 b_2j, so that the bits are its own.
/// Always inlined: nalgebra's generic product is too large for LLVM to inline into a
/// dispatched lane kernel (general/dispatch.rs), where it would run as baseline code.
#[inline(always)]
pub(crate) fn product<T: Arithmetic, const C: usize>(
    a: &Matrix3<T>,
    b: &SMatrix<T, 3, C>,
) -> SMatrix<T, 3, C> {
    // Columns of rows, the array storage's layout, in plain loops: nalgebra's from_fn and
    // std's array::from_fn are not inlined there either.
    let mut columns = [[T::zero(); 3]; C];
    for (c, column) in columns.iter_mut().enumerate() {
        for (r, entry) in column.iter_mut().enumerate() {
            *entry = a[(r, 0)] * b[(0, c)] + a[(r, 1)] * b[(1, c)] + a[(r, 2)] * b[(2, c)];
        }
    }
    SMatrix::from_data(ArrayStorage(columns))
}

/// Cholesky factorisation in place (lower triangle holds L); false if not positive definite.
/// Works on any square matrix or view (the per-finger blocks are views of 4 x 4 matrices).
/// In lanes, false when any lane's matrix is not.
#[inline(always)]
pub(crate) fn cholesky_in_place<T: Arithmetic, R: Dim, C: Dim, S: RawStorageMut<T, R, C>>(
    a: &mut Matrix<T, R, C, S>,
) -> bool {
    let n = a.nrows();
    for j in 0..n {
        let mut diagonal = a[(j, j)];
        for k in 0..j {
            diagonal -= a[(j, k)] * a[(j, k)];
        }
        // Not positive, or NaN.
        if !diagonal.is_positive() {
            return false;
        }
        let root = diagonal.square_root();
        a[(j, j)] = root;
        for i in j + 1..n {
            let mut value = a[(i, j)];
            for k in 0..j {
                value -= a[(i, k)] * a[(j, k)];
            }
            a[(i, j)] = value / root;
        }
    }
    true
}

/// [`cholesky_solve`] with a factor in the leading b.len() x b.len() block of 4 x 4 storage
/// (a finger's): one copy per length up to four, so that the loops have fixed bounds.
#[inline(always)]
pub(crate) fn cholesky_solve_small<T: Arithmetic>(factor: &Matrix4<T>, b: &mut [T]) {
    match b.len() {
        0 => {}
        1 => cholesky_solve_fixed::<T, 1>(factor, b),
        2 => cholesky_solve_fixed::<T, 2>(factor, b),
        3 => cholesky_solve_fixed::<T, 3>(factor, b),
        _ => cholesky_solve_fixed::<T, 4>(factor, b),
    }
}

fn cholesky_solve_fixed<T: Arithmetic, const N: usize>(factor: &Matrix4<T>, b: &mut [T]) {
    if let Some(b) = b.first_chunk_mut::<N>() {
        cholesky_solve(&factor.fixed_view::<N, N>(0, 0), b);
    }
}

/// Solves L L^T x = b in place with the factor of [`cholesky_in_place`] in the leading
/// b.len() x b.len() block of `factor`.
#[inline]
pub(crate) fn cholesky_solve<T: Arithmetic, R: Dim, C: Dim, S: RawStorage<T, R, C>>(
    factor: &Matrix<T, R, C, S>,
    b: &mut [T],
) {
    let n = b.len();
    for i in 0..n {
        let mut value = b[i];
        for k in 0..i {
            value -= factor[(i, k)] * b[k];
        }
        b[i] = value / factor[(i, i)];
    }
    for i in (0..n).rev() {
        let mut value = b[i];
        for k in i + 1..n {
            value -= factor[(k, i)] * b[k];
        }
        b[i] = value / factor[(i, i)];
    }
}

/// Workspace for the matrix exponential of an n x n matrix.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub(crate) struct Exponential {
    term: DMatrix<f64>,
    scratch: DMatrix<f64>,
}

impl Exponential {
    pub(crate) fn new(n: usize) -> Self {
        Exponential {
            term: DMatrix::zeros(n, n),
            scratch: DMatrix::zeros(n, n),
        }
    }

    /// result = exp(m) by scaling and squaring with an 18-term Taylor series (the scaled
    /// norm is below 1/2, so the truncation is below 1e-22 relative); `m` is not changed.
    pub(crate) fn compute(&mut self, m: &DMatrix<f64>, result: &mut DMatrix<f64>) {
        let mut one_norm: f64 = 0.0;
        for j in 0..m.ncols() {
            let mut sum = 0.0;
            for i in 0..m.nrows() {
                sum += m[(i, j)].abs();
            }
            one_norm = one_norm.max(sum);
        }
        let squarings = if one_norm > 0.5 {
            (one_norm / 0.5).log2().ceil() as i32
        } else {
            0
        };
        let scale = 0.5f64.powi(squarings);
        result.fill_with_identity();
        self.term.fill_with_identity();
        for k in 1..=18 {
            // term <- term * m * scale / k
            multiply(&mut self.scratch, scale / k as f64, &self.term, m, 0.0);
            std::mem::swap(&mut self.term, &mut self.scratch);
            *result += &self.term;
        }
        for _ in 0..squarings {
            multiply(&mut self.scratch, 1.0, result, result, 0.0);
            std::mem::swap(result, &mut self.scratch);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_and_exponentiates() {
        let a = DMatrix::from_row_slice(3, 3, &[4.0, 1.0, 0.5, 1.0, 3.0, 0.2, 0.5, 0.2, 2.0]);
        let x = DMatrix::from_row_slice(3, 2, &[1.0, -1.0, 2.0, 0.5, -0.3, 3.0]);
        let mut b = &a * &x;
        let mut lu = a.clone();
        assert!(lu_solve_in_place(&mut lu, &mut b));
        assert!((b - &x).amax() < 1e-14);
        let mut factor = a.clone();
        assert!(cholesky_in_place(&mut factor));
        let mut column = (&a * x.column(0)).iter().copied().collect::<Vec<_>>();
        cholesky_solve(&factor, &mut column);
        assert!((column[1] - 2.0).abs() < 1e-14);
        let m = DMatrix::from_row_slice(2, 2, &[0.0, 3.0, -3.0, 0.0]);
        let mut result = DMatrix::zeros(2, 2);
        Exponential::new(2).compute(&m, &mut result);
        assert!((result[(0, 0)] - 3f64.cos()).abs() < 1e-14);
        assert!((result[(0, 1)] - 3f64.sin()).abs() < 1e-14);
    }
}
