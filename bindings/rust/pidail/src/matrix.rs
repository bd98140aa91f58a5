//! Borrowed float matrices in any memory layout, checked before C sees them.

use crate::error::{invalid, shape, Result};
use pidail_sys as sys;

/// A read-only matrix of `f32` borrowed from a slice: element (i, j) is
/// `data[i * row_stride + j * col_stride]`. Strides count elements, so a
/// row-major array has `row_stride = cols, col_stride = 1` and a column-major
/// one `row_stride = 1, col_stride = rows`.
///
/// The constructors check that every element lies inside the slice and that
/// rows do not overlap (the library's rule) before the view can reach the
/// library, so a `Matrix` never makes C read outside its slice.
#[derive(Debug, Clone, Copy)]
pub struct Matrix<'a> {
    data: &'a [f32],
    rows: usize,
    cols: usize,
    row_stride: usize,
    col_stride: usize,
}

impl<'a> Matrix<'a> {
    /// A row-major (C, Rust `Vec` of rows, numpy default) `rows x cols`
    /// matrix; `data` must hold exactly `rows * cols` values.
    pub fn row_major(data: &'a [f32], rows: usize, cols: usize) -> Result<Matrix<'a>> {
        check_dense(data, rows, cols, "row-major")?;
        Matrix::strided(data, rows, cols, cols.max(1), 1)
    }

    /// A column-major (Fortran, Julia, nalgebra) `rows x cols` matrix; `data`
    /// must hold exactly `rows * cols` values.
    pub fn column_major(data: &'a [f32], rows: usize, cols: usize) -> Result<Matrix<'a>> {
        check_dense(data, rows, cols, "column-major")?;
        Matrix::strided(data, rows, cols, 1, rows.max(1))
    }

    /// A matrix with any strides of at least 1: a sub-matrix, every other
    /// row, one field of an array of structs. Element (rows - 1, cols - 1)
    /// must lie inside `data`, and rows must not share elements: either each
    /// row fits within one `row_stride` or each column within one `col_stride`.
    pub fn strided(
        data: &'a [f32],
        rows: usize,
        cols: usize,
        row_stride: usize,
        col_stride: usize,
    ) -> Result<Matrix<'a>> {
        if row_stride < 1 || col_stride < 1 {
            return Err(shape(format!(
                "row_stride is {} and col_stride {}; both must be at least 1",
                row_stride, col_stride
            )));
        }
        let fits = |count: usize, stride: usize, limit: usize| {
            (count - 1).checked_mul(stride).map_or(false, |span| span < limit)
        };
        if rows > 0 && cols > 0 {
            let row_major_like = rows == 1 || fits(cols, col_stride, row_stride);
            let col_major_like = cols == 1 || fits(rows, row_stride, col_stride);
            if !row_major_like && !col_major_like {
                return Err(shape(format!(
                    "a {} x {} matrix with row_stride {} and col_stride {} has overlapping rows",
                    rows, cols, row_stride, col_stride
                )));
            }
            let last = (rows - 1)
                .checked_mul(row_stride)
                .and_then(|r| (cols - 1).checked_mul(col_stride).and_then(|c| r.checked_add(c)));
            match last {
                Some(last) if last < data.len() => {}
                _ => {
                    return Err(shape(format!(
                        "a {} x {} matrix with row_stride {} and col_stride {} reaches beyond data's {} values",
                        rows,
                        cols,
                        row_stride,
                        col_stride,
                        data.len()
                    )))
                }
            }
        }
        let max = i64::MAX as usize;
        if rows > max || cols > max || row_stride > max || col_stride > max {
            return Err(invalid("matrix dimensions and strides must fit in an i64"));
        }
        Ok(Matrix { data, rows, cols, row_stride, col_stride })
    }

    /// A view the library handed out (e.g. a dataset's observations).
    ///
    /// # Safety
    /// `raw` must describe valid, unchanging memory for `'a`.
    pub(crate) unsafe fn from_raw(raw: &sys::pidail_matrix_view) -> Matrix<'a> {
        let rows = crate::handle::to_usize(raw.rows);
        let cols = crate::handle::to_usize(raw.cols);
        let row_stride = crate::handle::to_usize(raw.row_stride).max(1);
        let col_stride = crate::handle::to_usize(raw.col_stride).max(1);
        let len = if rows == 0 || cols == 0 { 0 } else { (rows - 1) * row_stride + (cols - 1) * col_stride + 1 };
        Matrix { data: crate::handle::borrowed_slice(raw.data, len), rows, cols, row_stride, col_stride }
    }

    /// Number of rows (points).
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Number of columns (features per point).
    pub fn cols(&self) -> usize {
        self.cols
    }

    /// Elements from (i, j) to (i + 1, j).
    pub fn row_stride(&self) -> usize {
        self.row_stride
    }

    /// Elements from (i, j) to (i, j + 1).
    pub fn col_stride(&self) -> usize {
        self.col_stride
    }

    /// The borrowed values, starting at element (0, 0).
    pub fn data(&self) -> &'a [f32] {
        self.data
    }

    /// Element (i, j), or `None` outside the matrix.
    pub fn get(&self, i: usize, j: usize) -> Option<f32> {
        if i < self.rows && j < self.cols {
            Some(self.data[i * self.row_stride + j * self.col_stride])
        } else {
            None
        }
    }

    /// Row `i` as an iterator over its values.
    pub fn row(&self, i: usize) -> impl Iterator<Item = f32> + 'a {
        let data = self.data;
        let (start, step) = (i * self.row_stride, self.col_stride);
        let cols = if i < self.rows { self.cols } else { 0 };
        (0..cols).map(move |j| data[start + j * step])
    }

    /// A row-major copy of the values.
    pub fn to_row_major(&self) -> Vec<f32> {
        (0..self.rows).flat_map(|i| self.row(i)).collect()
    }

    pub(crate) fn raw(&self) -> sys::pidail_matrix_view {
        sys::pidail_matrix_view {
            data: self.data.as_ptr(),
            rows: self.rows as i64,
            cols: self.cols as i64,
            row_stride: self.row_stride as i64,
            col_stride: self.col_stride as i64,
        }
    }
}

fn check_dense(data: &[f32], rows: usize, cols: usize, layout: &str) -> Result<()> {
    match rows.checked_mul(cols) {
        Some(n) if n == data.len() => Ok(()),
        _ => Err(shape(format!(
            "data has {} values but a {} x {} {} matrix has {}",
            data.len(),
            rows,
            cols,
            layout,
            rows.saturating_mul(cols)
        ))),
    }
}
