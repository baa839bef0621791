/* test_dense.c: the dense direct solver (src/sim/dense.c) against SUNDIALS'
 * SUNLinSol_Dense, which CVODE used before: on random Newton-like matrices
 * I - gamma J of sizes 1..12, the same pivots, factors and solutions bit for bit
 * (what keeps the regression fixture's runs unchanged), the solution solves the
 * system, a singular matrix is reported at the same column, and the matrix
 * operations CVODE's set-up calls (zero, copy, scale-add-identity, matvec) give
 * SUNDIALS' bits. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "check.h"
#include "sim/dense.h"
#include "sim/nvec.h"

static SUNContext ctx;
static unsigned long long seed = 0x9e3779b97f4a7c15ULL;

static double rnd(void)
{
    seed ^= seed << 13; seed ^= seed >> 7; seed ^= seed << 17;
    return (double)(seed >> 11) / 9007199254740992.0 * 2.0 - 1.0;
}

static int same_data(SUNMatrix A, SUNMatrix B)
{
    return memcmp(SM_DATA_D(A), SM_DATA_D(B), (size_t)SM_LDATA_D(A) * sizeof(double)) == 0;
}

/* A = I - gamma J with J random, entries of very different sizes (as the
 * actuator's pressures and positions), some exactly zero. */
static void fill(SUNMatrix A, sunindextype n)
{
    sunindextype i, j;
    double gamma = 1e-3 * (1.0 + rnd());
    for (j = 0; j < n; j++)
        for (i = 0; i < n; i++) {
            double v = (i + j) % 4 == 3 ? 0.0 : rnd() * pow(10.0, 4.0 * rnd());
            SM_ELEMENT_D(A, i, j) = (i == j ? 1.0 : 0.0) - gamma * v;
        }
}

static void test_against_sundials(void)
{
    sunindextype n;
    int trial, bad_lu = 0, bad_x = 0, bad_res = 0;
    for (n = 1; n <= 12; n++)
        for (trial = 0; trial < 40; trial++) {
            SUNMatrix A = SUNDenseMatrix(n, n, ctx), B = SUNDenseMatrix(n, n, ctx);
            SUNMatrix A0 = SUNDenseMatrix(n, n, ctx);
            N_Vector b = N_VNew_Serial(n, ctx), xs = N_VNew_Serial(n, ctx);
            N_Vector bh = hyd_nvec_new(n, ctx), xh = hyd_nvec_new(n, ctx);
            SUNLinearSolver S = SUNLinSol_Dense(b, A, ctx), H = hyd_dense_solver(n, ctx);
            sunindextype i, j;
            double scale = 0.0, res = 0.0;
            fill(A, n);
            SUNMatCopy(A, B);
            SUNMatCopy(A, A0);
            for (i = 0; i < n; i++) NV_Ith_S(b, i) = HYD_NVEC_DATA(bh)[i] = rnd();
            CHECK(SUNLinSolInitialize(S) == 0 && SUNLinSolInitialize(H) == 0);
            CHECK(SUNLinSolSetup(S, A) == 0);
            CHECK(SUNLinSolSetup(H, B) == 0);
            bad_lu += !same_data(A, B);
            CHECK(SUNLinSolSolve(S, A, xs, b, 0.0) == 0);
            CHECK(SUNLinSolSolve(H, B, xh, bh, 0.0) == 0);
            bad_x += memcmp(N_VGetArrayPointer(xs), HYD_NVEC_DATA(xh), (size_t)n * sizeof(double)) != 0;
            /* A0 x = b, to rounding */
            for (i = 0; i < n; i++) {
                double r = -NV_Ith_S(b, i);
                for (j = 0; j < n; j++) {
                    r += SM_ELEMENT_D(A0, i, j) * HYD_NVEC_DATA(xh)[j];
                    scale += fabs(SM_ELEMENT_D(A0, i, j) * HYD_NVEC_DATA(xh)[j]);
                }
                res = fmax(res, fabs(r));
            }
            bad_res += !(res <= 1e-12 * (scale + 1.0));
            SUNLinSolFree(S); SUNLinSolFree(H);
            N_VDestroy(b); N_VDestroy(xs); N_VDestroy(bh); N_VDestroy(xh);
            SUNMatDestroy(A); SUNMatDestroy(B); SUNMatDestroy(A0);
        }
    CHECK_INT(0, bad_lu);
    CHECK_INT(0, bad_x);
    CHECK_INT(0, bad_res);
}

/* Column 2 a combination of columns 0 and 1 (exactly, in binary): the third
 * pivot is zero, for both. */
static void test_singular(void)
{
    SUNMatrix A = SUNDenseMatrix(4, 4, ctx), B = SUNDenseMatrix(4, 4, ctx);
    N_Vector y = N_VNew_Serial(4, ctx);
    SUNLinearSolver S = SUNLinSol_Dense(y, A, ctx), H = hyd_dense_solver(4, ctx);
    static const double a[4][4] = { { 2, 1, 0, 1 }, { 1, 3, 1, 0 }, { 3, 4, 1, 1 }, { 0, 1, 0, 5 } };
    int i, j;
    for (j = 0; j < 4; j++)
        for (i = 0; i < 4; i++) SM_ELEMENT_D(A, i, j) = SM_ELEMENT_D(B, i, j) = a[j][i];
    CHECK_INT(SUNLS_LUFACT_FAIL, SUNLinSolSetup(S, A));
    CHECK_INT(SUNLS_LUFACT_FAIL, SUNLinSolSetup(H, B));
    CHECK_INT(SUNLinSolLastFlag(S), SUNLinSolLastFlag(H));
    CHECK_INT(3, SUNLinSolLastFlag(H));
    CHECK(SUNLinSolGetType(H) == SUNLINEARSOLVER_DIRECT);
    SUNLinSolFree(S); SUNLinSolFree(H);
    N_VDestroy(y);
    SUNMatDestroy(A); SUNMatDestroy(B);
    CHECK(hyd_dense_solver(0, ctx) == NULL);
}

static void test_matrix_ops(void)
{
    SUNMatrix A = SUNDenseMatrix(5, 5, ctx), B = SUNDenseMatrix(5, 5, ctx);
    SUNMatrix C = SUNDenseMatrix(5, 5, ctx), D = SUNDenseMatrix(5, 5, ctx);
    N_Vector x = N_VNew_Serial(5, ctx), ys = N_VNew_Serial(5, ctx);
    N_Vector xh = hyd_nvec_new(5, ctx), yh = hyd_nvec_new(5, ctx);
    int i;
    hyd_dense_matrix_ops(B);
    hyd_dense_matrix_ops(D);
    fill(A, 5);
    SUNMatCopy_Dense(A, C);   /* SUNDIALS' copy into C */
    SUNMatCopy(A, B);         /* A's ops are SUNDIALS': B = A */
    SUNMatCopy(B, D);         /* ours */
    CHECK(same_data(C, D));
    SUNMatScaleAddI(-0.37, A);
    SUNMatScaleAddI(-0.37, D);
    CHECK(same_data(A, D));
    for (i = 0; i < 5; i++) NV_Ith_S(x, i) = HYD_NVEC_DATA(xh)[i] = rnd();
    CHECK(SUNMatMatvec(A, x, ys) == 0);
    CHECK(SUNMatMatvec(D, xh, yh) == 0);
    CHECK(memcmp(N_VGetArrayPointer(ys), HYD_NVEC_DATA(yh), 5 * sizeof(double)) == 0);
    SUNMatZero(D);
    SUNMatZero(A);
    CHECK(same_data(A, D));
    {   /* shapes must agree */
        SUNMatrix E = SUNDenseMatrix(4, 4, ctx);
        CHECK(SUNMatCopy(D, E) == SUNMAT_ILL_INPUT);
        SUNMatDestroy(E);
    }
    N_VDestroy(x); N_VDestroy(ys); N_VDestroy(xh); N_VDestroy(yh);
    SUNMatDestroy(A); SUNMatDestroy(B); SUNMatDestroy(C); SUNMatDestroy(D);
}

int main(void)
{
    if (SUNContext_Create(NULL, &ctx) != 0) return 1;
    test_against_sundials();
    test_singular();
    test_matrix_ops();
    SUNContext_Free(&ctx);
    return check_summary();
}
