/* nvec.h: hydlua's own serial N_Vector for CVODE (issue 17). Debian's
 * libsundials_nvecserial is built without optimisation; these are the same
 * operations compiled with the project's flags, the fused and vector-array ones
 * enabled. Every operation gives, bit for bit, what SUNDIALS' serial vector with
 * its fused operations disabled gives (the regression fixture's runs): see
 * nvec.c. Plain SUNDIALS 6.4 interface, no Lua. */
#ifndef HYD_NVEC_H
#define HYD_NVEC_H

#include <sundials/sundials_context.h>
#include <sundials/sundials_nvector.h>

/* The content of a vector: its length and data (the data may be borrowed: an
 * empty clone points at a matrix column in CVODE's difference-quotient Jacobian). */
typedef struct hyd_nvec_content {
    sunindextype n;
    realtype *data;
    /* Several axes (axes.h, cvode.c): the WRMS norm is the largest of the axes'
     * own, each over that axis's single-axis view (its entries and the shared
     * ones, in its order, / its length), so every axis is held to the
     * tolerance a one-axis run holds it to; NULL: over the vector. Clones take
     * it from the vector cloned. */
    const struct hyd_axes *axes;
} hyd_nvec_content;

/* A new vector of n entries (uninitialised), NULL when out of memory. The
 * vector, its operations, content and data are one allocation. */
N_Vector hyd_nvec_new(sunindextype n, SUNContext ctx);
/* Its clone (CVODE's N_VClone: same length and operations), its clone without
 * data (N_VCloneEmpty), and destroy (N_VDestroy; NULL is allowed). */
N_Vector hyd_nvec_clone(N_Vector w);
N_Vector hyd_nvec_clone_empty(N_Vector w);
void hyd_nvec_destroy(N_Vector v);

/* The data of a vector made here (N_VGetArrayPointer without the call). */
#define HYD_NVEC_DATA(v) (((hyd_nvec_content *)(v)->content)->data)

#endif
