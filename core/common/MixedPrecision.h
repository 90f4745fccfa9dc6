#pragma once
// Products of a row-major float matrix with double vectors, accumulated in double: how the
// predictions read the PCA basis (half the bytes of double, the memory traffic being what
// costs) without float's rounding in the sums. Compiled for AVX-512, AVX2 and the x86-64
// baseline, chosen when the program loads (GCC's target_clones), so the Debian build, made for
// the baseline, still uses the vector units of the machine it runs on.

#include <cstddef>

namespace mensura {

// y = A x. a: in, rows x cols, row-major; x: in, cols; y: out, rows.
void multiplyRows(const float* a, std::ptrdiff_t rows, std::ptrdiff_t cols, const double* x,
                  double* y);

// y = A^T x. a: in, rows x cols, row-major; x: in, rows; y: out, cols.
void multiplyTransposed(const float* a, std::ptrdiff_t rows, std::ptrdiff_t cols,
                        const double* x, double* y);

} // namespace mensura
