/* One frame's Levenberg-Marquardt for K point dipoles, compiled: the live tracker's kernel.
 *
 * The same algorithm, step for step, as the numpy path of magloc.localize.fit.lm_frame (_lm_frame with
 * _model and _retract) and magloc.localize.fit.lm.iterate_one: the whitening, the dipole field and its
 * Jacobian, the damped step, the stopping tests and the axis retraction. It exists because at S = 20
 * sensors each numpy call costs more than its arithmetic: a frame's fit is ~40 numpy calls a trial.
 * tests/fit/test_framekernel.py checks it against the numpy path. Loaded with ctypes by
 * magloc/localize/fit/lm_frame.py (kernel_fit); built by tools/build_kernel.py (make, and the wheel's build hook).
 * Plain C99, no Python headers, no allocation: the caller passes every buffer. SI units (m, T, A·m²).
 *
 * Must match lm_frame.py: FRAMEFIT_ABI (KERNEL_ABI), the argument list and the order of opts[] and info[].
 */

#include <math.h>
#include <string.h>

#define FRAMEFIT_ABI 2

int magloc_framefit_abi(void) { return FRAMEFIT_ABI; }

/* Columns u, e1, e2 of the axis u's frame (row-major V[c][j]), as lm_frame.axis_frame: e1 = u × e_k
 * normalized, e_k the coordinate axis where |u| is smallest (the first of the smallest), e2 = u × e1. */
static void axis_frame(const double *u, double V[3][3]) {
    double x = u[0], y = u[1], z = u[2];
    double ax = fabs(x), ay = fabs(y), az = fabs(z);
    double a, b, c;
    if (ax <= ay && ax <= az) {
        a = 0.0; b = z; c = -y;
    } else if (ay <= az) {
        a = -z; b = 0.0; c = x;
    } else {
        a = y; b = -x; c = 0.0;
    }
    double n = sqrt(a * a + b * b + c * c);
    a /= n; b /= n; c /= n;
    V[0][0] = x; V[0][1] = a; V[0][2] = y * c - z * b;
    V[1][0] = y; V[1][1] = b; V[1][2] = z * a - x * c;
    V[2][0] = z; V[2][1] = c; V[2][2] = x * b - y * a;
}

/* Residual r = meas_w - pred (3S) and Jacobian J (3S x 5K, row-major) of the prediction at x (p: 3K,
 * then u: 3K), weighted by w (3S); the K tangent bases go to E (K x 6: e1, e2). The cost ½ rᵀr is
 * returned. lm_frame._model, summed over the magnets (columns magnet-major, as _summed). */
static double evaluate(int S, int K, const double *s, const double *rot, const double *w, const double *meas_w,
                       const double *km, const double *x, double *r, double *J, double *E) {
    int n = 5 * K;
    for (int m = 0; m < 3 * S; m++) r[m] = meas_w[m];
    for (int k = 0; k < K; k++) {
        const double *p = x + 3 * k, *u = x + 3 * K + 3 * k;
        double V[3][3];
        axis_frame(u, V);
        for (int c = 0; c < 3; c++) {
            E[6 * k + c] = V[c][1];
            E[6 * k + 3 + c] = V[c][2];
        }
        for (int i = 0; i < S; i++) {
            double rv[3] = {s[3 * i] - p[0], s[3 * i + 1] - p[1], s[3 * i + 2] - p[2]};
            double iR2 = 1.0 / (rv[0] * rv[0] + rv[1] * rv[1] + rv[2] * rv[2]);
            double kiR3 = km[k] * iR2 * sqrt(iR2);
            double q5 = 3.0 * kiR3 * iR2;
            double rV[3];
            for (int j = 0; j < 3; j++) rV[j] = rv[0] * V[0][j] + rv[1] * V[1][j] + rv[2] * V[2][j];
            double a = rV[0];
            double qr[3] = {q5 * rv[0], q5 * rv[1], q5 * rv[2]};
            double X[3];
            for (int j = 0; j < 3; j++) X[j] = 5.0 * a * iR2 * qr[j] - q5 * u[j];
            double B[3], Jl[3][5];
            for (int c = 0; c < 3; c++) {
                B[c] = q5 * rV[0] * rv[c] - kiR3 * V[c][0];
                for (int j = 0; j < 3; j++) Jl[c][j] = rv[c] * X[j] - u[c] * qr[j] - (c == j ? q5 * a : 0.0);
                Jl[c][3] = q5 * rV[1] * rv[c] - kiR3 * V[c][1];
                Jl[c][4] = q5 * rV[2] * rv[c] - kiR3 * V[c][2];
            }
            if (rot != NULL) { /* the sensor's axes: B' = R B, J' = R J */
                const double *R = rot + 9 * i;
                double Bt[3], Jt[3][5];
                for (int c = 0; c < 3; c++) {
                    Bt[c] = R[3 * c] * B[0] + R[3 * c + 1] * B[1] + R[3 * c + 2] * B[2];
                    for (int j = 0; j < 5; j++)
                        Jt[c][j] = R[3 * c] * Jl[0][j] + R[3 * c + 1] * Jl[1][j] + R[3 * c + 2] * Jl[2][j];
                }
                memcpy(B, Bt, sizeof B);
                memcpy(Jl, Jt, sizeof Jl);
            }
            for (int c = 0; c < 3; c++) {
                int m = 3 * i + c;
                double wm = w[m];
                r[m] -= B[c] * wm;
                for (int j = 0; j < 5; j++) J[m * n + 5 * k + j] = Jl[c][j] * wm;
            }
        }
    }
    double cost = 0.0;
    for (int m = 0; m < 3 * S; m++) cost += r[m] * r[m];
    return 0.5 * cost;
}

/* A = JᵀJ (n x n) and g = Jᵀr. */
static void normal(int M, int n, const double *J, const double *r, double *A, double *g) {
    for (int a = 0; a < n; a++) {
        g[a] = 0.0;
        for (int b = 0; b <= a; b++) A[a * n + b] = 0.0;
    }
    for (int m = 0; m < M; m++) {
        const double *row = J + m * n;
        for (int a = 0; a < n; a++) {
            double ja = row[a];
            g[a] += ja * r[m];
            for (int b = 0; b <= a; b++) A[a * n + b] += ja * row[b];
        }
    }
    for (int a = 0; a < n; a++)
        for (int b = 0; b < a; b++) A[b * n + a] = A[a * n + b];
}

/* Cholesky factor L (lower, in place of a copy) of the symmetric n x n matrix M; 0 when M is not
 * positive definite or not finite (LAPACK's dpotrf refuses the same pivots). */
static int cholesky(int n, const double *M, double *L) {
    for (int a = 0; a < n; a++) {
        for (int b = 0; b <= a; b++) {
            double v = M[a * n + b];
            for (int k = 0; k < b; k++) v -= L[a * n + k] * L[b * n + k];
            if (a == b) {
                if (!(v > 0.0) || !isfinite(v)) return 0;
                L[a * n + a] = sqrt(v);
            } else {
                L[a * n + b] = v / L[b * n + b];
            }
        }
    }
    return 1;
}

/* Solve L Lᵀ y = b in place. */
static void chol_solve(int n, const double *L, double *y) {
    for (int a = 0; a < n; a++) {
        double v = y[a];
        for (int k = 0; k < a; k++) v -= L[a * n + k] * y[k];
        y[a] = v / L[a * n + a];
    }
    for (int a = n - 1; a >= 0; a--) {
        double v = y[a];
        for (int k = a + 1; k < n; k++) v -= L[k * n + a] * y[k];
        y[a] = v / L[a * n + a];
    }
}

/* The poses x moved by step (5K): positions, and each axis along its great circle in its tangent
 * basis (lm_frame._retract). */
static void retract(int K, const double *x, const double *E, const double *step, double *out) {
    for (int k = 0; k < K; k++) {
        const double *st = step + 5 * k, *u = x + 3 * K + 3 * k, *e1 = E + 6 * k, *e2 = E + 6 * k + 3;
        for (int c = 0; c < 3; c++) out[3 * k + c] = x[3 * k + c] + st[c];
        double v[3], t[3];
        for (int c = 0; c < 3; c++) v[c] = st[3] * e1[c] + st[4] * e2[c];
        double ang = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        double co = cos(ang), sc = ang > 0 ? sin(ang) / ang : 1.0;
        for (int c = 0; c < 3; c++) t[c] = co * u[c] + sc * v[c];
        double nn = sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
        for (int c = 0; c < 3; c++) out[3 * K + 3 * k + c] = t[c] / nn;
    }
}

/* The whole fit of one frame.
 *
 * In: S sensors at s (S x 3, m), rot (S x 3 x 3, or NULL), field (S x 3, T), valid (S bytes, or NULL),
 * noise (S x 3, T), K magnets of km = μ0 m / 4π (K), opts = {xtol, ftol, max_iter, λ initial, down, up,
 * floor, ceiling}; x (6K) the start: positions (K x 3), then unit axes (K x 3).
 * Out: x the final poses; w, meas_w, r (3S) the weights, whitened measurement and residual; J (3S x 5K);
 * cov (5K x 5K) the inverse of JᵀJ (NaN when the status is negative); info = {cost, trials, status,
 * n_valid, cov_ok (0: JᵀJ not positive definite, the caller inverts it), rms (T), and the acceptance
 * test's sums (acceptance.assess_frame, must match its numpy path): null χ² Σ meas_w², the magnet field's
 * whitened energy Σ b², the misfit slope's numerator and denominator}.
 * work: at least 3S (5K + 1) + 3 (5K)² + 28K doubles (lm_frame.kernel_work_size).
 * Returns 0, or 1 when a damped system was not positive definite: the caller then runs the numpy
 * path, which has a fallback for that case (np.linalg.solve, then the pseudo-inverse). */
int magloc_framefit(int S, int K, const double *s, const double *rot, const double *field, const unsigned char *valid,
                    const double *noise, const double *km, const double *opts, double *x, double *w, double *meas_w,
                    double *r, double *J, double *cov, double *info, double *work) {
    int M = 3 * S, n = 5 * K;
    double xtol = opts[0], ftol = opts[1], lam = opts[3], down = opts[4], up = opts[5], floor_ = opts[6];
    double ceiling = opts[7];
    int max_iter = (int)opts[2];
    double *r_t = work, *J_t = r_t + M, *A = J_t + M * n, *D = A + n * n, *L = D + n * n, *g = L + n * n;
    double *step = g + n, *x_t = step + n, *E = x_t + 6 * K, *E_t = E + 6 * K;

    /* lm_frame._lm_frame's whitening: 1/σ where valid and finite, 0 elsewhere */
    int n_valid = 0;
    for (int i = 0; i < S; i++)
        for (int c = 0; c < 3; c++) {
            int m = 3 * i + c;
            int fin = isfinite(field[m]);
            double wm = fin ? 1.0 / noise[m] : 0.0;
            if (valid != NULL && !valid[i]) wm = 0.0;
            w[m] = wm;
            meas_w[m] = (fin ? field[m] : 0.0) * wm;
            n_valid += wm != 0.0;
        }
    for (int k = 0; k < K; k++) { /* the start's axes, normalized */
        double *u = x + 3 * K + 3 * k;
        double nn = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
        for (int c = 0; c < 3; c++) u[c] /= nn;
    }
    int status = n_valid < n ? -2 : 0, iters = 0, fresh = 1;
    double cost = evaluate(S, K, s, rot, w, meas_w, km, x, r, J, E);
    if (status == 0 && !isfinite(cost)) status = -3;
    while (status == 0 && iters < max_iter) {
        normal(M, n, J, r, A, g);
        double dmax = A[0];
        for (int a = 1; a < n; a++)
            if (A[a * n + a] > dmax) dmax = A[a * n + a];
        double fl = 1e-12 * dmax + 1e-300; /* lm.floored_diagonal */
        memcpy(D, A, sizeof(double) * n * n);
        for (int a = 0; a < n; a++) {
            double d = A[a * n + a];
            D[a * n + a] += lam * (d > fl ? d : fl);
        }
        if (!cholesky(n, D, L)) return 1;
        memcpy(step, g, sizeof(double) * n);
        chol_solve(n, L, step);
        if (fresh) {
            double q = 0.0;
            for (int a = 0; a < n; a++)
                for (int b = 0; b < n; b++) q += step[a] * A[a * n + b] * step[b];
            if (sqrt(fabs(q)) < xtol) {
                status = 2;
                break;
            }
        }
        retract(K, x, E, step, x_t);
        double cost_t = evaluate(S, K, s, rot, w, meas_w, km, x_t, r_t, J_t, E_t);
        iters++;
        double old = cost;
        int ok = isfinite(cost_t) && cost_t <= old;
        if (ok) {
            memcpy(x, x_t, sizeof(double) * 6 * K);
            memcpy(r, r_t, sizeof(double) * M);
            memcpy(J, J_t, sizeof(double) * M * n);
            memcpy(E, E_t, sizeof(double) * 6 * K);
            cost = cost_t;
            lam = lam / down > floor_ ? lam / down : floor_;
        } else {
            lam *= up;
        }
        fresh = ok;
        if (ok && (old - cost_t) <= ftol * old)
            status = 1;
        else if (!ok && lam > ceiling)
            status = 3;
    }
    /* the covariance (JᵀJ)⁻¹ at the final pose, column by column from its Cholesky factor */
    normal(M, n, J, r, A, g);
    int cov_ok = cholesky(n, A, L);
    for (int a = 0; a < n && cov_ok; a++) {
        for (int b = 0; b < n; b++) step[b] = a == b ? 1.0 : 0.0;
        chol_solve(n, L, step);
        for (int b = 0; b < n; b++) {
            cov[b * n + a] = step[b];
            if (!isfinite(step[b])) cov_ok = 0;
        }
    }
    if (status < 0)
        for (int a = 0; a < n * n; a++) cov[a] = NAN;
    double ss = 0.0;
    for (int m = 0; m < M; m++) {
        double e = r[m] / (w[m] > 0 ? w[m] : 1.0);
        ss += e * e;
    }
    /* the acceptance test's sums: b = meas_w - r the whitened model field, 0 where a component sits out */
    double null = 0.0, b2s = 0.0, r2s = 0.0;
    for (int m = 0; m < M; m++) {
        double b = meas_w[m] - r[m];
        null += meas_w[m] * meas_w[m];
        b2s += b * b;
        r2s += r[m] * r[m];
    }
    double nn = n_valid > 1 ? n_valid : 1, num = 0.0, den = 0.0;
    for (int m = 0; m < M; m++) {
        if (!(w[m] > 0)) continue;
        double b = meas_w[m] - r[m];
        double db = b * b - b2s / nn, dr = r[m] * r[m] - r2s / nn;
        num += db * dr;
        den += db * db;
    }
    info[0] = cost;
    info[1] = iters;
    info[2] = status;
    info[3] = n_valid;
    info[4] = cov_ok || status < 0;
    info[5] = n_valid ? sqrt(ss / n_valid) : NAN;
    info[6] = null;
    info[7] = b2s;
    info[8] = num;
    info[9] = den;
    return 0;
}
