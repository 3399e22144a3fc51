// numpy's matrix products and linear solve as the compiled UR10 systems'
// Python references compute them: numpy's matmul hands 2-d operands to its
// BLAS (cblas_dgemv, cblas_dgemm, cblas_dsyrk for a matrix times its own
// transpose) and numpy.linalg.solve to LAPACK's dgesv, whose kernels are
// chosen for the CPU at run time (fused multiply-adds, their own summation
// order). To give the same bits the compiled systems call the same library,
// numpy's own (scipy-openblas64), loaded by numpy and found by its path,
// with the calls numpy makes (numpy/_core/src/umath/matmul.c.src: the
// layout of each operand decides the order and transposition passed;
// numpy/linalg/umath_linalg.cpp: solve1 copies A in column-major order).
#pragma once

#include <dlfcn.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace impedance {

// A 2-d numpy array's view of doubles: its shape and strides in elements.
struct ArrayView {
  const double* data;
  long rows, cols;
  long row_stride, col_stride;
};

// A column-major (Eigen's, Fortran's) rows x cols array: numpy's view of an
// Eigen matrix returned by pydrake.
inline ArrayView ColumnMajor(const double* data, long rows, long cols) {
  return {data, rows, cols, 1, rows};
}

// A row-major (C-contiguous) rows x cols array.
inline ArrayView RowMajor(const double* data, long rows, long cols) {
  return {data, rows, cols, cols, 1};
}

// a.T
inline ArrayView Transposed(const ArrayView& a) {
  return {a.data, a.cols, a.rows, a.col_stride, a.row_stride};
}

class NumpyLinalg {
 public:
  // `library`: the path of the BLAS numpy has loaded (scipy-openblas64).
  explicit NumpyLinalg(const std::string& library) {
    handle_ = dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NOLOAD);
    if (handle_ == nullptr) {
      throw std::runtime_error("numpy's BLAS " + library + " is not loaded");
    }
    gemv_ = reinterpret_cast<Gemv>(Symbol("scipy_cblas_dgemv64_"));
    gemm_ = reinterpret_cast<Gemm>(Symbol("scipy_cblas_dgemm64_"));
    syrk_ = reinterpret_cast<Syrk>(Symbol("scipy_cblas_dsyrk64_"));
    gesv_ = reinterpret_cast<Gesv>(Symbol("scipy_dgesv_64_"));
  }
  NumpyLinalg(const NumpyLinalg&) = delete;
  NumpyLinalg& operator=(const NumpyLinalg&) = delete;
  ~NumpyLinalg() { dlclose(handle_); }

  // a @ x, x contiguous: numpy's matrix-vector matmul (DOUBLE_gemv).
  void MatVec(const ArrayView& a, const double* x, double* y) const {
    const long m = a.rows, n = a.cols;
    if (Blasable(a.row_stride, a.col_stride, n)) {
      gemv_(kColMajor, kTrans, n, m, 1.0, a.data, a.row_stride, x, 1, 0.0, y, 1);
    } else if (Blasable(a.col_stride, a.row_stride, m)) {
      gemv_(kRowMajor, kTrans, n, m, 1.0, a.data, a.col_stride, x, 1, 0.0, y, 1);
    } else {
      throw std::invalid_argument("MatVec: an operand BLAS cannot take");
    }
  }

  // a @ b into the row-major c (the array numpy allocates): numpy's
  // matrix-matrix matmul (DOUBLE_matmul_matrixmatrix) on BLAS-able operands,
  // with syrk for a matrix times its own transpose and its upper triangle
  // copied to the lower.
  void MatMat(const ArrayView& a, const ArrayView& b, double* c) const {
    const long m = a.rows, n = a.cols, p = b.cols;
    if (b.rows != n) throw std::invalid_argument("MatMat: shapes do not match");
    const bool a_plain = Blasable(a.row_stride, a.col_stride, n);
    const bool b_plain = Blasable(b.row_stride, b.col_stride, p);
    if ((!a_plain && !Blasable(a.col_stride, a.row_stride, m)) ||
        (!b_plain && !Blasable(b.col_stride, b.row_stride, n))) {
      throw std::invalid_argument("MatMat: an operand BLAS cannot take");
    }
    const int trans1 = a_plain ? kNoTrans : kTrans, trans2 = b_plain ? kNoTrans : kTrans;
    const long lda = a_plain ? a.row_stride : a.col_stride;
    const long ldb = b_plain ? b.row_stride : b.col_stride;
    const long ldc = p;
    if (a.data == b.data && m == p && a.row_stride == b.col_stride &&
        a.col_stride == b.row_stride && trans1 != trans2) {
      syrk_(kRowMajor, kUpper, trans1, p, n, 1.0, a.data, trans1 == kNoTrans ? lda : ldb,
            0.0, c, ldc);
      for (long i = 0; i < p; ++i) {
        for (long j = i + 1; j < p; ++j) c[j * ldc + i] = c[i * ldc + j];
      }
    } else {
      gemm_(kRowMajor, trans1, trans2, m, p, n, 1.0, a.data, lda, b.data, ldb, 0.0, c, ldc);
    }
  }

  // numpy.linalg.solve(a, b) for a row-major n x n `a` and a vector `b`
  // (solve1): dgesv on a's column-major copy; the solution into x.
  void Solve(const double* a, const double* b, long n, double* x) const {
    std::vector<double> lu(n * n);
    for (long i = 0; i < n; ++i) {
      for (long j = 0; j < n; ++j) lu[i + n * j] = a[i * n + j];
    }
    std::vector<std::int64_t> pivots(n);
    for (long i = 0; i < n; ++i) x[i] = b[i];
    std::int64_t order = n, one = 1, lda = n, ldb = n, info = 0;
    gesv_(&order, &one, lu.data(), &lda, pivots.data(), x, &ldb, &info);
    if (info != 0) throw std::runtime_error("Singular matrix");
  }

 private:
  enum : int { kRowMajor = 101, kColMajor = 102, kNoTrans = 111, kTrans = 112, kUpper = 121 };
  using Gemv = void (*)(int, int, std::int64_t, std::int64_t, double, const double*,
                        std::int64_t, const double*, std::int64_t, double, double*,
                        std::int64_t);
  using Gemm = void (*)(int, int, int, std::int64_t, std::int64_t, std::int64_t, double,
                        const double*, std::int64_t, const double*, std::int64_t, double,
                        double*, std::int64_t);
  using Syrk = void (*)(int, int, int, std::int64_t, std::int64_t, double, const double*,
                        std::int64_t, double, double*, std::int64_t);
  using Gesv = void (*)(std::int64_t*, std::int64_t*, double*, std::int64_t*, std::int64_t*,
                        double*, std::int64_t*, std::int64_t*);

  // numpy's is_blasable2d in elements: the fast axis contiguous, the slow
  // one's stride at least the fast one's length.
  static bool Blasable(long slow_stride, long fast_stride, long fast_length) {
    return fast_stride == 1 && slow_stride >= fast_length;
  }

  void* Symbol(const char* name) const {
    void* symbol = dlsym(handle_, name);
    if (symbol == nullptr) {
      throw std::runtime_error(std::string("numpy's BLAS has no ") + name);
    }
    return symbol;
  }

  void* handle_{};
  Gemv gemv_{};
  Gemm gemm_{};
  Syrk syrk_{};
  Gesv gesv_{};
};

}  // namespace impedance
