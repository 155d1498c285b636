/* Reading an output quantity from a card's items, shared by .print and
 * .meas. */
#ifndef MS_PRINT_H
#define MS_PRINT_H
#include "../core/quantity.h"
#include "../parser/card.h"

/* The quantity or output expression at item *pi ("vdb(out)", "gd(v(2))",
 * "db(v(a)/v(b))"), bound to the design; *pi moves past it. NULL after
 * reporting: gnucap's probe of an element, left out with a warning (*pi
 * past it), or items that do not read as one (*pi = -1). */
ms_print *ms_read_quantity(ms_design *dsn, const nl_card *c, int *pi, ms_diag *dg);

#endif
