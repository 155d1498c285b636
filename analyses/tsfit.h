/* Thiele-Small identification from a measured impedance (thesis 2.2):
 * the curve near the resonance fitted by
 *     Z(f) = Zcoil(f) + Res / (1 + j Qms (f/fs - fs/f)),  Res = Re Qms / Qes,
 * (the motional impedance Bl^2 / (Rms + jw Mms + 1/(jw Cms)) written in the
 * Thiele-Small set), Zcoil one of YDRIVER's coil models (el_coil_z), by
 * GSL's trust-region Levenberg-Marquardt (multifit_nlinear) on the complex
 * residual relative to |Z| (on ln|Z| when the file has no phase), every
 * parameter through its logarithm so that it stays positive; and the
 * classic three-point method (fs at the peak, f1 and f2 where |Z| =
 * sqrt(r0) Re) beside it. A second fit of the same driver with a known
 * added mass or in a known closed box then gives the absolute parameters. */
#ifndef MS_TSFIT_H
#define MS_TSFIT_H
#include <complex.h>
#include "../io/curve.h"

/* What a fit reports: the parameters and their standard errors. */
enum { TS_RE, TS_FS, TS_QMS, TS_QES, TS_LE, TS_RLE, TS_L2, TS_R2, TS_KE, TS_N, TS_NPAR };

typedef struct ms_tsfit {
    /* settings */
    int coil;                    /* EL_COIL_*; with EL_COIL_RLE, lossy fits rle as well */
    int lossy;
    double flo, fhi;             /* the fitting range; 0: around the peak, fs/4 to 40 fs */
    /* results */
    double p[TS_NPAR], se[TS_NPAR];   /* values and standard errors (NaN: not fitted) */
    double qts;
    double cov[TS_NPAR][TS_NPAR];     /* covariance of the logarithms of the fitted ones */
    int used[TS_NPAR];
    int npts;                    /* points in the range */
    double lo, hi;               /* the range used, Hz */
    double resid_rms;            /* RMS of |Z_fit - Z| / |Z| over the range */
    int iter;
    /* the three-point method, with the fit's Re */
    double tp_fs, tp_f1, tp_f2, tp_r0, tp_qms, tp_qes, tp_qts;
} ms_tsfit;

/* The absolute parameters from a second fit of the same driver: with a
 * known mass dm added to the cone (fs' = the loaded fit's fs),
 *     Mms = dm / ((fs/fs')^2 - 1),
 * or in a known closed box of volume vb (fc and Qec the boxed fit's fs and
 * Qes; the delta-compliance method),
 *     Vas = vb (fc Qec / (fs Qes) - 1),  Cms = Vas / (rho c^2 Sd^2);
 * then Cms = 1/(ws^2 Mms) (or Mms from Cms), Rms = ws Mms / Qms,
 * Bl = sqrt(ws Mms Re / Qes), Vas = rho c^2 Sd^2 Cms, each with its standard
 * error propagated from the two fits' covariances. */
enum { TA_MMS, TA_CMS, TA_RMS, TA_BL, TA_VAS, TA_NPAR };
typedef struct ms_tsabs { double p[TA_NPAR], se[TA_NPAR]; } ms_tsabs;
/* boxed: 0 added mass (x = dm, kg), 1 closed box (x = vb, m^3). 0, or -1
 * with the reason in err. */
int ms_tsabs_run(const ms_tsfit *free_air, const ms_tsfit *second, int boxed, double x, double sd, double rho,
                 double c, ms_tsabs *out, char *err, size_t errlen);

/* Fits c; 0, or -1 with the reason in err. */
int ms_tsfit_run(const ms_curve *c, ms_tsfit *r, char *err, size_t errlen);
/* The fitted impedance at frequency f. */
double complex ms_tsfit_z(const ms_tsfit *r, double f);

#endif
