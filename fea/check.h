/* Checks of a model's mesh against the model and the sweep, each with a
 * message that says what is wrong and what to write instead. */
#ifndef FEA_CHECK_H
#define FEA_CHECK_H
#include "model.h"

/* The mesh's span against a diaphragm's (0.5 mm to 2 m): a mesh written in
 * millimetres or inches and read as metres is an error that names the
 * scale= that reads it right, unless the card gives scale=. 0 or -1. */
int fea_check_extent(const fea_model *fm, ms_diag *dg, const ms_loc *loc);
/* Two elements on the same nodes (a surface meshed twice, or written once
 * for each of two physical groups): an error naming both. 0 or -1. */
int fea_check_duplicates(const fea_model *fm, ms_diag *dg, const ms_loc *loc);
/* A drive (or a radiating set) on nodes its constraints hold along z: an
 * error naming the groups where none of it can move, a warning for the
 * share lost where some can. 0 or -1. */
int fea_check_drive(const fea_model *fm, const fea_set *drive, const fea_set *rad, ms_diag *dg, const ms_loc *loc);
/* Element size against the bending wavelength at fmax (the sweep's top):
 * a warning below 3 elements a wavelength (a flat plate's modes there
 * about 28 % high: 250/N^2 % at N elements a wavelength). */
void fea_check_resolution(const fea_model *fm, double fmax, ms_diag *dg, const ms_loc *loc);
/* The modal basis's top mode (ftop_modes) against the sweep's top (fmax): a
 * warning below 1.25 fmax. */
void fea_check_basis(const fea_model *fm, double ftop_modes, double fmax, ms_diag *dg, const ms_loc *loc);

#endif
