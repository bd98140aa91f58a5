//! Matrix views: row-major, column-major and strided data, checked before C.

mod common;

use pidail::{KMeans, Matrix, Status};

#[test]
fn layouts_address_the_same_elements() {
    let row_major = [1.0f32, 2.0, 3.0, 4.0, 5.0, 6.0]; // 2 x 3
    let col_major = [1.0f32, 4.0, 2.0, 5.0, 3.0, 6.0];
    let a = Matrix::row_major(&row_major, 2, 3).unwrap();
    let b = Matrix::column_major(&col_major, 2, 3).unwrap();
    assert_eq!((b.row_stride(), b.col_stride()), (1, 2));
    for i in 0..2 {
        for j in 0..3 {
            assert_eq!(a.get(i, j), b.get(i, j));
        }
    }
    assert_eq!(a.get(2, 0), None);
    assert_eq!(b.to_row_major(), row_major.to_vec());
    // Every other row of a 4 x 3 buffer, and one field of an array of (x, y, pad) records.
    let buffer = [1.0f32, 2.0, 3.0, 9.0, 9.0, 9.0, 4.0, 5.0, 6.0];
    assert_eq!(Matrix::strided(&buffer, 2, 3, 6, 1).unwrap().to_row_major(), row_major.to_vec());
    let records = [1.0f32, 10.0, 0.0, 2.0, 20.0, 0.0];
    assert_eq!(Matrix::strided(&records, 2, 2, 3, 1).unwrap().to_row_major(), vec![1.0, 10.0, 2.0, 20.0]);
}

#[test]
fn inconsistent_lengths_and_strides_are_refused() {
    let data = [0.0f32; 6];
    let e = Matrix::row_major(&data, 2, 4).unwrap_err();
    assert_eq!(e.status, Status::Shape);
    assert!(e.message.contains("data has 6 values"), "{}", e.message);
    assert!(Matrix::column_major(&data, 4, 2).is_err());
    assert!(Matrix::row_major(&data, 3, 3).is_err());
    assert_eq!(Matrix::strided(&data, 2, 3, 0, 1).unwrap_err().status, Status::Shape);
    // The last element (1, 2) would be at 1 * 4 + 2 = 6: outside.
    let e = Matrix::strided(&data, 2, 3, 4, 1).unwrap_err();
    assert!(e.message.contains("beyond"), "{}", e.message);
    // Rows sharing elements.
    let e = Matrix::strided(&data, 2, 3, 1, 1).unwrap_err();
    assert!(e.message.contains("overlapping"), "{}", e.message);
    assert!(Matrix::strided(&data, usize::MAX, 2, usize::MAX, 1).is_err());
}

#[test]
fn kmeans_gives_the_same_clusters_in_either_layout() {
    let (points, blob) = common::three_blobs(20);
    let rows = blob.len();
    let mut columns = vec![0.0f32; points.len()];
    for i in 0..rows {
        for j in 0..2 {
            columns[j * rows + i] = points[i * 2 + j];
        }
    }
    let km = KMeans { k: 3, seed: 1, ..Default::default() };
    let a = pidail::kmeans(&Matrix::row_major(&points, rows, 2).unwrap(), &km).unwrap();
    let b = pidail::kmeans(&Matrix::column_major(&columns, rows, 2).unwrap(), &km).unwrap();
    assert_eq!(a.labels(), b.labels());
    assert!(common::same_partition(a.labels(), &blob));
}
