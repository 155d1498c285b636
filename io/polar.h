/* Polar sets: the response files of one driver measured at many angles, as
 * the measurement programs name them. A pattern (glob(7): * ? [...], the
 * shell's own rules) finds the files; each file's name gives its plane and
 * its angle:
 *   - the angle is the last number of the part of the name that the
 *     pattern's one '*' matched (the whole name, without its extension, when
 *     the pattern has none or several): an optional sign, digits, a decimal
 *     point or comma, then optionally "deg", "d" or the degree sign, as in
 *     VituixCAD's "woofer hor -30.frd", REW's "woofer_+30deg.txt", ARTA's
 *     "woofer_330.frd" or "woofer_030.frd"; a sign or an "m" (minus: "_m30")
 *     stands right before the digits, after anything but a digit or letter
 *     (the "m" after anything but a letter); angles are taken to -180 .. 180
 *     (330 is -30);
 *   - the plane is a word of letters in the name: hor, horiz, horizontal
 *     (or h right before the angle: "H30", "_h_30") for the horizontal
 *     plane; ver, vert, vertical (or v right before the angle) for the
 *     vertical one; a name without one is in the plane the caller gives.
 * Files found twice for one plane and angle, names without a number and
 * names of both planes are errors naming the file; two files of one
 * direction written apart by a turn (VituixCAD's -180 and 180, ARTA's 0
 * and 360) are one measurement, the first name's (in strcmp order) kept. */
#ifndef MS_POLAR_H
#define MS_POLAR_H
#include "../util/diag.h"

enum { MS_PLANE_H, MS_PLANE_V };

typedef struct ms_polar_file {
    int plane;                   /* MS_PLANE_* */
    double angle;                /* degrees, -180 < angle <= 180 */
    double written;              /* as the name gives it (-180 and 180, 0 and 360 are one direction) */
    char *path;
} ms_polar_file;

typedef struct ms_polar_set {
    int n;
    ms_polar_file *file;         /* by plane, then angle */
} ms_polar_set;

/* The files of pattern into *set (appended: a second pattern adds its
 * files), plane the one of names without a plane word. Errors at `from`
 * (the card naming the pattern), after who ("frd 'w'"). 0, or -1 after
 * reporting. */
int ms_polar_find(ms_polar_set *set, const char *pattern, int plane, const char *who, ms_diag *dg, const ms_loc *from);
void ms_polar_free(ms_polar_set *set);

/* The angle and plane a name gives (the helpers of ms_polar_find, for
 * tests): 0, or -1 with *why set. plane is -1 when the name has no word. */
int ms_polar_name(const char *name, double *angle, int *plane, const char **why);

#endif
