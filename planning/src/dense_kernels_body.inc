// The kernels of dense_kernels.h, compiled once per instruction set. The including file includes
// only dense_kernels.h (see there why), then defines OASIS_KERNEL_NAMESPACE, OASIS_KERNEL_NAME,
// OASIS_FUSED_MULTIPLY_ADD(a, b, c) (a·b + c on doubles) and OASIS_FUSED_MULTIPLY_ADD4 (the same
// on Vector4). Everything but the table kKernels has internal linkage.

namespace oasis::planning_internal::OASIS_KERNEL_NAMESPACE {
namespace {

// Four doubles, as the compiler's generic vectors (one AVX2 register, two SSE2 ones).
typedef double Vector4 __attribute__((vector_size(32)));

inline __attribute__((always_inline)) Vector4 Load(const double* p) {
  Vector4 v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}

inline __attribute__((always_inline)) void Store(double* p, Vector4 v) {
  __builtin_memcpy(p, &v, sizeof v);
}

// C_ij += Σ_l A_il · s B(l, j), B(l, j) = B[l·b_row + j·b_column], for one entry: the order and
// the operations of a tile's entry below.
inline void MultiplyAddEntry(long i, long j, long k, const double* A, long lda, const double* B,
                             long b_row, long b_column, double sign, double* C, long ldc) {
  double entry = C[i + j * ldc];
  for (long l = 0; l < k; ++l) {
    entry = OASIS_FUSED_MULTIPLY_ADD(A[i + l * lda], sign * B[l * b_row + j * b_column], entry);
  }
  C[i + j * ldc] = entry;
}

// The same for rows i … i + 4V − 1 and columns j … j + W − 1: 4V × W accumulators in registers.
template <int V, int W>
inline __attribute__((always_inline)) void MultiplyAddTile(long i, long j, long k, const double* A,
                                                           long lda, const double* B, long b_row,
                                                           long b_column, double sign, double* C,
                                                           long ldc) {
  Vector4 tile[W][V];
  for (int c = 0; c < W; ++c) {
    for (int v = 0; v < V; ++v) tile[c][v] = Load(C + i + 4 * v + (j + c) * ldc);
  }
  for (long l = 0; l < k; ++l) {
    Vector4 rows[V];
    for (int v = 0; v < V; ++v) rows[v] = Load(A + i + 4 * v + l * lda);
    for (int c = 0; c < W; ++c) {
      const Vector4 b = Vector4{} + sign * B[l * b_row + (j + c) * b_column];
      for (int v = 0; v < V; ++v) tile[c][v] = OASIS_FUSED_MULTIPLY_ADD4(rows[v], b, tile[c][v]);
    }
  }
  for (int c = 0; c < W; ++c) {
    for (int v = 0; v < V; ++v) Store(C + i + 4 * v + (j + c) * ldc, tile[c][v]);
  }
}

// Rows first … m − 1 of columns j … j + W − 1 of C: tiles of 8 and 4 rows, then the last rows
// one by one.
template <int W>
void MultiplyAddColumns(long first, long m, long j, long k, const double* A, long lda,
                        const double* B, long b_row, long b_column, double sign, double* C,
                        long ldc) {
  long i = first;
  for (; i + 8 <= m; i += 8) MultiplyAddTile<2, W>(i, j, k, A, lda, B, b_row, b_column, sign, C, ldc);
  for (; i + 4 <= m; i += 4) MultiplyAddTile<1, W>(i, j, k, A, lda, B, b_row, b_column, sign, C, ldc);
  for (; i < m; ++i) {
    for (long c = 0; c < W; ++c) MultiplyAddEntry(i, j + c, k, A, lda, B, b_row, b_column, sign, C, ldc);
  }
}

// C (m × q) += s A B over every entry, four columns at a time.
void MultiplyAddStrided(long m, long k, long q, const double* A, long lda, const double* B,
                        long b_row, long b_column, double sign, double* C, long ldc) {
  long j = 0;
  for (; j + 4 <= q; j += 4) MultiplyAddColumns<4>(0, m, j, k, A, lda, B, b_row, b_column, sign, C, ldc);
  switch (q - j) {
    case 3: MultiplyAddColumns<3>(0, m, j, k, A, lda, B, b_row, b_column, sign, C, ldc); break;
    case 2: MultiplyAddColumns<2>(0, m, j, k, A, lda, B, b_row, b_column, sign, C, ldc); break;
    case 1: MultiplyAddColumns<1>(0, m, j, k, A, lda, B, b_row, b_column, sign, C, ldc); break;
    default: break;
  }
}

void MultiplyAdd(long m, long k, long q, const double* A, long lda, const double* B, long ldb,
                 double* C, long ldc) {
  MultiplyAddStrided(m, k, q, A, lda, B, 1, ldb, 1.0, C, ldc);
}

// X (s × r) ← L⁻¹ X: row l is divided by L_ll, then the rows below lose L_il times it.
void SolveLower(long s, long r, const double* L, long ldl, double* X, long ldx) {
  for (long l = 0; l < s; ++l) {
    const double inverse = 1.0 / L[l + l * ldl];
    for (long c = 0; c < r; ++c) X[l + c * ldx] *= inverse;
    MultiplyAddStrided(s - l - 1, 1, r, L + l + 1 + l * ldl, ldl, X + l, 0, ldx, -1.0, X + l + 1,
                       ldx);
  }
}

// X (s × r) ← L⁻ᵀ X, from the last row up: x_l = (x_l − Σ_{i>l} L_il x_i) / L_ll, each sum a
// dot product down L's column l, four terms at a time.
void SolveLowerTransposed(long s, long r, const double* L, long ldl, double* X, long ldx) {
  for (long l = s; l-- > 0;) {
    const double* column = L + l * ldl;
    for (long c = 0; c < r; ++c) {
      double* x = X + c * ldx;
      Vector4 partial = Vector4{};
      long i = l + 1;
      for (; i + 4 <= s; i += 4) {
        partial = OASIS_FUSED_MULTIPLY_ADD4(Load(column + i), Load(x + i), partial);
      }
      double sum = (partial[0] + partial[1]) + (partial[2] + partial[3]);
      for (; i < s; ++i) sum = OASIS_FUSED_MULTIPLY_ADD(column[i], x[i], sum);
      x[l] = (x[l] - sum) / column[l];
    }
  }
}

// Rows i … i + 4V − 1 of X L⁻ᵀ, column by column: (X_c − Σ_{l<c} (XL⁻ᵀ)_l L_cl) / L_cc, each
// column accumulated in registers.
template <int V>
inline __attribute__((always_inline)) void SolveLowerTransposedRightTile(long i, long q,
                                                                         const double* L, long ldl,
                                                                         double* X, long ldx) {
  for (long c = 0; c < q; ++c) {
    Vector4 sum[V];
    for (int v = 0; v < V; ++v) sum[v] = Load(X + i + 4 * v + c * ldx);
    for (long l = 0; l < c; ++l) {
      const Vector4 factor = Vector4{} - L[c + l * ldl];
      for (int v = 0; v < V; ++v) {
        sum[v] = OASIS_FUSED_MULTIPLY_ADD4(Load(X + i + 4 * v + l * ldx), factor, sum[v]);
      }
    }
    const Vector4 inverse = Vector4{} + 1.0 / L[c + c * ldl];
    for (int v = 0; v < V; ++v) Store(X + i + 4 * v + c * ldx, sum[v] * inverse);
  }
}

void SolveLowerTransposedRight(long m, long q, const double* L, long ldl, double* X, long ldx) {
  long i = 0;
  for (; i + 8 <= m; i += 8) SolveLowerTransposedRightTile<2>(i, q, L, ldl, X, ldx);
  for (; i + 4 <= m; i += 4) SolveLowerTransposedRightTile<1>(i, q, L, ldl, X, ldx);
  for (; i < m; ++i) {
    for (long c = 0; c < q; ++c) {
      double sum = X[i + c * ldx];
      for (long l = 0; l < c; ++l) sum = OASIS_FUSED_MULTIPLY_ADD(X[i + l * ldx], -L[c + l * ldl], sum);
      X[i + c * ldx] = sum * (1.0 / L[c + c * ldl]);
    }
  }
}

// P_ij ← P_ji above the diagonal (the blocks also computed the few entries above it inside their
// 4 columns): 4 × 4 blocks transposed in registers, the ragged edge one by one.
void MirrorLowerTriangle(long m, double* P, long ldp) {
  const long blocks = m / 4;
  for (long bj = 0; bj < blocks; ++bj) {
    for (long bi = bj + 1; bi < blocks; ++bi) {
      // Lower block rows 4bi…, columns 4bj… into upper block rows 4bj…, columns 4bi…
      const double* from = P + 4 * bi + 4 * bj * ldp;
      double* to = P + 4 * bj + 4 * bi * ldp;
#if defined(__clang__) || (defined(__GNUC__) && __GNUC__ >= 12)  // __builtin_shufflevector
      const Vector4 a0 = Load(from), a1 = Load(from + ldp), a2 = Load(from + 2 * ldp),
                    a3 = Load(from + 3 * ldp);
      const Vector4 t0 = __builtin_shufflevector(a0, a1, 0, 4, 2, 6);
      const Vector4 t1 = __builtin_shufflevector(a0, a1, 1, 5, 3, 7);
      const Vector4 t2 = __builtin_shufflevector(a2, a3, 0, 4, 2, 6);
      const Vector4 t3 = __builtin_shufflevector(a2, a3, 1, 5, 3, 7);
      Store(to, __builtin_shufflevector(t0, t2, 0, 1, 4, 5));
      Store(to + ldp, __builtin_shufflevector(t1, t3, 0, 1, 4, 5));
      Store(to + 2 * ldp, __builtin_shufflevector(t0, t2, 2, 3, 6, 7));
      Store(to + 3 * ldp, __builtin_shufflevector(t1, t3, 2, 3, 6, 7));
#else
      for (long c = 0; c < 4; ++c) {
        for (long r = 0; r < 4; ++r) to[r + c * ldp] = from[c + r * ldp];
      }
#endif
    }
    for (long column = 4 * bj + 1; column < 4 * bj + 4; ++column) {  // inside the diagonal block
      for (long row = 4 * bj; row < column; ++row) P[row + column * ldp] = P[column + row * ldp];
    }
  }
  for (long column = 4 * blocks; column < m; ++column) {  // the last columns, whole
    for (long row = 0; row < column; ++row) P[row + column * ldp] = P[column + row * ldp];
  }
}

// P −= K Kᵀ: B(l, j) = K_jl with s = −1, on the lower triangle by blocks of 4 columns (from the
// diagonal down), then mirrored, so P stays exactly symmetric.
void SubtractGram(long m, long q, const double* K, long ldk, double* P, long ldp) {
  long j = 0;
  for (; j + 4 <= m; j += 4) MultiplyAddColumns<4>(j, m, j, q, K, ldk, K, ldk, 1, -1.0, P, ldp);
  switch (m - j) {
    case 3: MultiplyAddColumns<3>(j, m, j, q, K, ldk, K, ldk, 1, -1.0, P, ldp); break;
    case 2: MultiplyAddColumns<2>(j, m, j, q, K, ldk, K, ldk, 1, -1.0, P, ldp); break;
    case 1: MultiplyAddColumns<1>(j, m, j, q, K, ldk, K, ldk, 1, -1.0, P, ldp); break;
    default: break;
  }
  MirrorLowerTriangle(m, P, ldp);
}

}  // namespace

extern const DenseKernels kKernels;
const DenseKernels kKernels = {OASIS_KERNEL_NAME, &MultiplyAdd,        &SolveLower,
                               &SolveLowerTransposed, &SolveLowerTransposedRight, &SubtractGram};

}  // namespace oasis::planning_internal::OASIS_KERNEL_NAMESPACE
