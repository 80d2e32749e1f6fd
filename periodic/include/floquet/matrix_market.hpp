// Reading Matrix Market (.mtx) files as dense or sparse matrices.
#pragma once

#include <filesystem>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

namespace floquet {

// Reads a real or integer Matrix Market file, coordinate (general, symmetric, skew-symmetric,
// pattern entries as 1) or array (general) format, into a dense matrix. Throws InputError naming
// the file, the line and the reason.
Eigen::MatrixXd read_matrix_market(const std::filesystem::path& path);

// The same formats kept sparse (row-major, compressed; repeated entries summed), for the large
// models of the sparse route: the limits are input_limits::sparse_file_bytes and
// sparse_entries instead of the dense matrix_entries, and the numbers are read with
// std::from_chars (about 20 times faster than a stream on a million entries).
Eigen::SparseMatrix<double, Eigen::RowMajor> read_sparse_matrix_market(
    const std::filesystem::path& path);

// The declared rows of a Matrix Market file from its banner and size line alone (comments
// skipped, at most 1000 lines read), for choosing a route before reading the data. Throws
// InputError for anything but a regular file with a valid banner and size line.
long matrix_market_rows(const std::filesystem::path& path);

}  // namespace floquet
