#include "core/common/MixedPrecision.h"

namespace mensura {

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define MENSURA_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define MENSURA_VECTOR_CLONES
#endif

MENSURA_VECTOR_CLONES
void multiplyRows(const float* a, std::ptrdiff_t rows, std::ptrdiff_t cols, const double* x,
                  double* y) {
  for (std::ptrdiff_t r = 0; r < rows; ++r) {
    const float* row = a + r * cols;
    // Eight chains, so the sum vectorises without reassociation the compiler may not do.
    double s[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    std::ptrdiff_t j = 0;
    for (; j + 8 <= cols; j += 8)
      for (int c = 0; c < 8; ++c)
        s[c] += double(row[j + c]) * x[j + c];
    for (; j < cols; ++j)
      s[0] += double(row[j]) * x[j];
    y[r] = ((s[0] + s[1]) + (s[2] + s[3])) + ((s[4] + s[5]) + (s[6] + s[7]));
  }
}

MENSURA_VECTOR_CLONES
void multiplyTransposed(const float* a, std::ptrdiff_t rows, std::ptrdiff_t cols,
                        const double* x, double* y) {
  for (std::ptrdiff_t j = 0; j < cols; ++j)
    y[j] = 0.0;
  for (std::ptrdiff_t r = 0; r < rows; ++r) {
    const float* row = a + r * cols;
    const double xr = x[r];
    for (std::ptrdiff_t j = 0; j < cols; ++j)
      y[j] += xr * double(row[j]);
  }
}

} // namespace mensura
