// Reading Matrix Market (.mtx) files as dense matrices.
#pragma once

#include <filesystem>

#include <Eigen/Dense>

namespace floquet {

// Reads a real or integer Matrix Market file, coordinate (general, symmetric, skew-symmetric,
// pattern entries as 1) or array (general) format, into a dense matrix. Throws InputError naming
// the file, the line and the reason.
Eigen::MatrixXd read_matrix_market(const std::filesystem::path& path);

}  // namespace floquet
