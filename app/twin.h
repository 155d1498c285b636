/* The lumped twin of a deck's shell63 model (fea/twin.h) as the rows of
 * msspice ts and msspice modes --lumped. */
#ifndef MS_APP_TWIN_H
#define MS_APP_TWIN_H
#include <stdio.h>
#include "../core/el.h"
#include "../fea/twin.h"

/* Configures, builds and analyses the card (its lowest modes), then the
 * twin. 0, or -1 after reporting. */
int ms_twin_of_card(const ms_modelval *card, ms_diag *dg, fea_twin *tw);
/* Rows name,parameter,value,unit. */
void ms_twin_rows(FILE *f, const char *name, const fea_twin *tw, int digits);

#endif
