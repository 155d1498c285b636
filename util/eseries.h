/* The preferred-number series of IEC 60063: E6, E12 and E24 (two
 * significant figures, the standard's own table, E6 and E12 every fourth
 * and every second E24 value) and E48 and E96 (three figures, E48 every
 * second E96 value). */
#ifndef MS_ESERIES_H
#define MS_ESERIES_H

/* The series a word names ("E12", any case): 6, 12, 24, 48 or 96; 0 if none. */
int ms_eseries_parse(const char *word);
/* The value of series E<n> nearest to v (> 0) in ratio, in v's decade or
 * the next one's first; v itself if v is not positive or n no series. */
double ms_eseries_nearest(int n, double v);

#endif
