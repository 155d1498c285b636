/* Values of loudspeaker parameters as written: Y-device and .model values
 * are SI numbers with SPICE scale suffixes, so "20L" (20 litres?) reads as
 * 20 m^3 and "15g" (15 grams?) as 1.5e10 kg. These checks make such slips
 * visible: a unit word after a number is an error with the SI spelling, and
 * a value outside its parameter's plausible range is a warning that names
 * the likely intended value. SPICE-letter elements keep SPICE's reading. */
#ifndef MS_SIVALUE_H
#define MS_SIVALUE_H
#include "diag.h"

/* The text of a value of parameter pname whose SI unit is unit ("m^3",
 * "kg", "" if dimensionless). Returns -1 after an error (a unit word that
 * would be misread or ignored, as "20L", "1.2mm/N", "7.5Tm"), 0 otherwise
 * (with a note where a unit word after a suffix reads right, as "35mm" for
 * a length). Texts that are not numbers, or are plain SPICE numbers, pass.
 * unit NULL: no unit to hold it to; only a unit word that makes the text no
 * number at all ("132cm2") is an error, with the SI spelling. */
int ms_si_text(ms_diag *dg, const ms_loc *loc, const char *pname, const char *text, const char *unit);

/* A number with letters after it where no unit holds it (a .param value,
 * read by SPICE's rule: the number, its scale suffix, the rest ignored):
 * a warning "where: '8L' reads as 8 (...), not 8 L: in SI, 8 L is 8m
 * (m^3)" unless the letters are a unit that this reading gets right (1kHz,
 * 8ohm, 35mm). 1 if a warning was given. */
int ms_si_unitless(ms_diag *dg, const ms_loc *loc, const char *where, const char *text);

/* The SI unit that a unit word ("cm", "L", "deg") is a unit of, or NULL. */
const char *ms_si_unit_of(const char *word);

/* "25 mm/N is 25m or 0.025 (m/N)": the SI value of a number followed by a
 * unit word, into buf; 0 if the letters are no unit word. */
int ms_si_spelling(const char *text, char *buf, size_t cap);

/* v lies outside [lo, hi] as ms_si_plausible judges it (a warning is due). */
int ms_si_implausible(double v, double lo, double hi);

/* Parameter pname of owner ("driver 'drv'") has value v, written as text
 * (NULL for an expression): outside [lo, hi] (on |v|; lo and hi both 0:
 * no range; 0 itself is not checked) a warning with the value as read, the
 * meaning of its suffix and the likely intended value. */
void ms_si_plausible(ms_diag *dg, const ms_loc *loc, const char *pname, const char *owner, const char *text, double v,
                     const char *unit, double lo, double hi);

/* The same for a value written {via}, via a parameter whose number is text. */
void ms_si_plausible_via(ms_diag *dg, const ms_loc *loc, const char *pname, const char *owner, const char *text,
                         const char *via, double v, const char *unit, double lo, double hi);

/* The same for an argument pname=text of a quantity or measure (owner, as
 * "spl(front)"), a WHAT ("listening distance"): the hint reads "a
 * listening distance of 2 m is r=2". */
void ms_si_plausible_arg(ms_diag *dg, const ms_loc *loc, const char *pname, const char *owner, const char *what,
                         const char *text, double v, const char *unit, double lo, double hi);

/* ms_si_plausible_via where typ > 0 is a typical value: of the powers of
 * 1000 that would make v plausible, the one nearest typ is suggested. */
void ms_si_plausible_typ(ms_diag *dg, const ms_loc *loc, const char *pname, const char *owner, const char *text,
                         const char *via, double v, const char *unit, double lo, double hi, double typ);

/* v with a SPICE scale suffix ("20m", "2.7k", "1.5meg"), up to 6 digits. */
void ms_fmt_suffix(char *buf, size_t cap, double v);

#endif
