// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Private prototypes of the SLICOT routines (and the LAPACK routines used with them) that the
// analysis and control code call: the one place for them. SLICOT ships no header, so each
// prototype is written from the routine's documentation (/usr/share/doc/libslicot-dev/doc/<NAME>.html), for gfortran on
// LP64 (docs: NUMERICS "Calling SLICOT from C++"):
//  * every argument is a pointer; arrays are column-major (Eigen's default layout);
//  * INTEGER → int, DOUBLE PRECISION → double, LOGICAL → int (4 bytes, not bool);
//  * every CHARACTER argument adds a hidden trailing length (std::size_t), appended after all the
//    regular arguments, in order. Pass 1 for each single-character option.
// Not installed: the library's callers include this from src/ only.
#include <cstddef>

extern "C" {

/// AB01ND: orthogonal staircase (controllable realization) of (A, B): Ac = Zᵀ A Z, Bc = Zᵀ B with
/// Ac = [Acont *; 0 Auncont]. On exit A holds the whole Ac (its trailing N−NCONT block is Auncont).
/// TOL is a lower bound on the reciprocal condition number of each rank decision, relative to
/// ‖[B A]‖_F; TOL ≤ 0 selects N²·ε. LDWORK ≥ max(1, N, 3M). One CHARACTER argument (JOBZ).
void ab01nd_(const char* jobz, const int* n, const int* m, double* a, const int* lda, double* b, const int* ldb,
             int* ncont, int* indcon, int* nblk, double* z, const int* ldz, double* tau, const double* tol, int* iwork,
             double* dwork, const int* ldwork, int* info, std::size_t jobz_len);

/// TB01ID: balance the system matrix [A B; C 0] by a diagonal similarity D (powers of the radix, so
/// exact): A ← D⁻¹ A D, B ← D⁻¹ B, C ← C D; SCALE = diag(D). JOB 'A' all, 'B' (A, B), 'C' (A, C),
/// 'N' A only. MAXRED ≤ 0 selects 10. One CHARACTER argument (JOB).
void tb01id_(const char* job, const int* n, const int* m, const int* p, double* maxred, double* a, const int* lda,
             double* b, const int* ldb, double* c, const int* ldc, double* scale, int* info, std::size_t job_len);

/// MB03RD: block-diagonalize a matrix in real Schur canonical form by well-conditioned non-orthogonal
/// similarities (Bavely–Stewart): every elementary transformation has entries ≤ PMAX. JOBX 'U'
/// post-multiplies X by the transformation; SORT 'S' first groups eigenvalues closer than TOL
/// (TOL = 0: relative ε^{1/4}·max|λ|). DWORK has N entries. Two CHARACTER arguments (JOBX, SORT).
void mb03rd_(const char* jobx, const char* sort, const int* n, const double* pmax, double* a, const int* lda, double* x,
             const int* ldx, int* nblcks, int* blsize, double* wr, double* wi, const double* tol, double* dwork,
             int* info, std::size_t jobx_len, std::size_t sort_len);

/// SB03OD: Cholesky factor U of the solution of the stable Lyapunov equation; with DICO 'C' and
/// TRANS 'T': A X + X Aᵀ = −scale² B Bᵀ, X = U Uᵀ (B is N×M on entry, LDB ≥ N, and has max(M, N)
/// columns; U overwrites its leading N×N part). INFO 2: A is not stable. LDWORK ≥ max(1, 4N + min(M, N)).
/// Three CHARACTER arguments (DICO, FACT, TRANS).
void sb03od_(const char* dico, const char* fact, const char* trans, const int* n, const int* m, double* a,
             const int* lda, double* q, const int* ldq, double* b, const int* ldb, double* scale, double* wr, double* wi,
             double* dwork, const int* ldwork, int* info, std::size_t dico_len, std::size_t fact_len,
             std::size_t trans_len);

/// AB04MD: bilinear transformation of (A, B, C, D). TYPE 'C' continuous → discrete:
/// Ā = α(βI − A)⁻¹(βI + A), B̄ = √(2αβ)(βI − A)⁻¹B, C̄ = √(2αβ)C(βI − A)⁻¹, D̄ = D + C(βI − A)⁻¹B
/// (s → z = α(β + s)/(β − s); Tustin is α = 1, β = 2/T). INFO 1: αI + A singular, 2: βI − A
/// singular. IWORK has N entries, LDWORK ≥ max(1, N). One CHARACTER argument (TYPE).
void ab04md_(const char* type, const int* n, const int* m, const int* p, const double* alpha, const double* beta,
             double* a, const int* lda, double* b, const int* ldb, double* c, const int* ldc, double* d,
             const int* ldd, int* iwork, double* dwork, const int* ldwork, int* info, std::size_t type_len);

/// LAPACK DGEES: real Schur form A = VS T VSᵀ in Schur canonical form (standardized 2×2 blocks), as
/// MB03RD requires. With SORT 'N' the SELECT function and BWORK are not referenced (pass nullptr).
/// LWORK = −1 is a workspace query. Two CHARACTER arguments (JOBVS, SORT).
void dgees_(const char* jobvs, const char* sort, int (*select)(const double*, const double*), const int* n, double* a,
            const int* lda, int* sdim, double* wr, double* wi, double* vs, const int* ldvs, double* work,
            const int* lwork, int* bwork, int* info, std::size_t jobvs_len, std::size_t sort_len);

/// SB02OD: stabilising solution X of the continuous (DICO 'C') or discrete (DICO 'D') algebraic
/// Riccati equation with cross term L (JOBL 'N'; 'Z' for L = 0) by the generalized Schur method on
/// the extended (2N+M) pencil (JOBB 'B': B and R given; FACT 'N': Q and R given; UPLO 'U': their
/// upper triangles are read; SORT 'S': stable eigenvalues first). ALFAR/ALFAI/BETA (2N) hold the
/// closed-loop spectrum in their first N entries. S and T are (2N+M)×(2N+M) (LDS = LDT ≥ 2N+M),
/// U is 2N×2N. No workspace query: LDWORK ≥ max(7(2N+1)+16, 16N, 2N+M, 3M); IWORK ≥ max(1, M, 2N),
/// BWORK (LOGICAL) 2N. Q, R, L are modified internally and restored on exit.
/// Six CHARACTER arguments (DICO, JOBB, FACT, UPLO, JOBL, SORT).
void sb02od_(const char* dico, const char* jobb, const char* fact, const char* uplo, const char* jobl, const char* sort,
             const int* n, const int* m, const int* p, const double* a, const int* lda, const double* b, const int* ldb,
             double* q, const int* ldq, double* r, const int* ldr, double* l, const int* ldl,
             double* rcond, double* x, const int* ldx, double* alfar, double* alfai, double* beta, double* s,
             const int* lds, double* t, const int* ldt, double* u, const int* ldu, const double* tol, int* iwork,
             double* dwork, const int* ldwork, int* bwork, int* info, std::size_t dico_len, std::size_t jobb_len,
             std::size_t fact_len, std::size_t uplo_len, std::size_t jobl_len, std::size_t sort_len);

/// SB02MD: stabilising solution X of the continuous (DICO 'C': Q + AᵀX + XA − XGX = 0) or discrete
/// (DICO 'D': X = AᵀXA − AᵀXB(R + BᵀXB)⁻¹BᵀXA + Q) Riccati equation by Laub's Schur method on the
/// 2N×2N Hamiltonian (symplectic) matrix, given G = B R⁻¹ Bᵀ (N×N, symmetric) instead of B and R; no
/// cross term (remove it first: A − B R⁻¹ Lᵀ, Q − L R⁻¹ Lᵀ). UPLO 'U': the upper triangles of G and Q
/// are read; SCAL 'G': Q and G are balanced by ‖Q‖₁/‖G‖₁. Stabilising: DICO 'C' with SORT 'S', or
/// DICO 'D' with HINV 'D' and SORT 'U' (H is built from A⁻¹: A must be nonsingular, else INFO 1;
/// on exit A holds A⁻¹). Q is overwritten by X (symmetrised). RCOND: reciprocal 1-norm condition
/// estimate of U₁₁ in X = U₂₁U₁₁⁻¹ (INFO 5 when < ε). WR/WI (2N): WR(1:N) + iWI(1:N) is the
/// closed-loop spectrum. S and U are 2N×2N (LDS, LDU ≥ 2N); IWORK 2N; BWORK (LOGICAL) 2N;
/// LDWORK ≥ max(2, 6N) ('C') or max(3, 6N) ('D'), more is faster (DGEES inside: query it); no
/// workspace query of its own. INFO 2: no Schur form, 3: reordering failed, 4: fewer than N stable
/// eigenvalues. Five CHARACTER arguments (DICO, HINV, UPLO, SCAL, SORT).
void sb02md_(const char* dico, const char* hinv, const char* uplo, const char* scal, const char* sort, const int* n,
             double* a, const int* lda, const double* g, const int* ldg, double* q, const int* ldq, double* rcond,
             double* wr, double* wi, double* s, const int* lds, double* u, const int* ldu, int* iwork, double* dwork,
             const int* ldwork, int* bwork, int* info, std::size_t dico_len, std::size_t hinv_len,
             std::size_t uplo_len, std::size_t scal_len, std::size_t sort_len);

}  // extern "C"
