/* printf's "%.*e" without printf's cost: the output tables hold millions of
 * numbers, and glibc's exact formatting took a third of a large run. The
 * number is scaled by a power of ten in integers (128-bit products, or
 * 64-bit limbs for the smallest numbers), so its rounding is decided
 * exactly; only the largest numbers go to snprintf. The text is byte for
 * byte what snprintf gives (the unit test compares millions of values). */
#ifndef MS_NUMFMT_H
#define MS_NUMFMT_H

#define MS_FMT_MAX 32            /* room for any result, with its NUL */

/* buf receives "%.*e" of v with digits significant digits (1..17); returns
 * the length. NaN and infinities as snprintf spells them. */
int ms_fmt_e(char *buf, double v, int digits);
/* The same text at p without its NUL; returns its end. Bytes past the end
 * may be overwritten, though none past p + MS_FMT_MAX - 1. */
char *ms_fmt_e_to(char *p, double v, int digits);
/* 1 where the environment's MSSPICE_FMT is "printf": every number by
 * snprintf, the tables' rows one number at a time, as before the fast
 * formatter (to compare the two). */
int ms_fmt_printf(void);

#endif
