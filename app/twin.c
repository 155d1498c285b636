#include "twin.h"
#include <math.h>
#include <stddef.h>

int ms_twin_of_card(const ms_modelval *card, ms_diag *dg, fea_twin *tw)
{
    fea_model fm;
    fea_card fc = {card->name, card->loc, card->n, card->kv};
    int r = fea_model_configure(&fm, &fc, dg) || fea_model_build(&fm, dg, &card->loc) ? -1 : 0;
    /* the first coil-driven mode is normally among the lowest few; a
     * diaphragm with many rocking or split modes below it needs more */
    for (int n = 20; !r; n *= 4) {
        if (fea_model_modes(&fm, n, 0, dg, &card->loc)) { r = -1; break; }
        r = fea_model_twin(&fm, tw, dg, &card->loc);
        if (r != 1) break;
        if (fm.modes.n < n || n >= 320) {
            ms_error(dg, &card->loc, "model '%s': none of its lowest %d modes moves the drive set", card->name,
                     fm.modes.n);
            r = -1;
            break;
        }
        r = 0;
    }
    fea_model_free(&fm);
    return r;
}

static const struct { const char *name; size_t off; const char *unit; } rows[] = {
#define R(f, u) {#f, offsetof(fea_twin, f), u}
    R(fs, "Hz"),        R(mmd, "kg"),           R(kms, "N/m"),    R(cms, "m/N"),       R(rms, "N s/m"),
    R(sd, "m^2"),       R(participation, ""),   R(mr, "kg"),      R(meff_z, "kg"),     R(kcoil, "N/m"),
    R(kmean, "N/m"),    R(sd_static, "m^2"),    R(mass, "kg"),    R(area, "m^2"),
#undef R
};

void ms_twin_rows(FILE *f, const char *name, const fea_twin *tw, int digits)
{
    fprintf(f, "%s,mode,%d,\n", name, tw->mode);
    for (size_t r = 0; r < sizeof rows / sizeof rows[0]; r++)
        fprintf(f, "%s,%s,%.*e,%s\n", name, rows[r].name, digits - 1,
                *(const double *)((const char *)tw + rows[r].off), rows[r].unit);
}
