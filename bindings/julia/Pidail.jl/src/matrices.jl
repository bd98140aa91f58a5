# Julia matrices as pidail matrix views: one point per row, features in columns. A view counts
# strides in elements, so Julia's column-major storage passes as it is (row_stride = 1,
# col_stride = rows): no copy for a Matrix{Float32}, a strided view of one, or its transpose or
# adjoint. Anything else (another element type, a non-strided array, negative strides) is
# converted once to a Matrix{Float32}.

"""
    matrix_view(x) -> (view::pidail_matrix_view, root)

The C view of the matrix `x` and the Julia object owning the memory it points into, which the
caller keeps alive with `GC.@preserve root` for as long as C reads the view.
"""
function matrix_view(x::StridedMatrix{Float32})
    s1, s2 = strides(x)
    if s1 < 1 || s2 < 1
        return matrix_view(Matrix{Float32}(x))
    end
    return mirror(pidail_matrix_view; data = pointer(x), rows = size(x, 1), cols = size(x, 2),
                  row_stride = s1, col_stride = s2), x
end

# transpose(a) or a' of a strided Float32 matrix: element (i, j) is parent (j, i), so the parent's
# column stride steps rows and its row stride steps columns.
function matrix_view(x::Union{Transpose{Float32,<:StridedMatrix{Float32}},Adjoint{Float32,<:StridedMatrix{Float32}}})
    p = parent(x)
    s1, s2 = strides(p)
    if s1 < 1 || s2 < 1
        return matrix_view(Matrix{Float32}(x))
    end
    return mirror(pidail_matrix_view; data = pointer(p), rows = size(p, 2), cols = size(p, 1),
                  row_stride = s2, col_stride = s1), p
end

matrix_view(x::AbstractMatrix) = matrix_view(Matrix{Float32}(x))

"""The C layout of a matrix pidail reads as a plain array: row-major, rows one after another."""
row_major(x::AbstractMatrix) = vec(permutedims(Matrix{Float32}(x)))

"""A Julia matrix (`rows` x `cols`) copied from a row-major C array."""
function copy_row_major(p::Ptr{T}, rows::Integer, cols::Integer) where {T}
    if rows == 0 || cols == 0
        return Matrix{T}(undef, Int(rows), Int(cols))
    end
    return permutedims(unsafe_wrap(Array, p, (Int(cols), Int(rows))))
end

"""A Julia matrix (`rows` x `cols`) from a row-major Julia vector."""
from_row_major(v::AbstractVector, rows::Integer, cols::Integer) = permutedims(reshape(v, Int(cols), Int(rows)))
