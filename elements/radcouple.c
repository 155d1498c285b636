/* The mutual radiation terms of the radiators on one enclosure: written by
 * elaboration (elab/elab.c) as "coupling(NAME)" for an enclosure NAME with
 * two radiators or more, never on a card. With U_j the radiators' volume
 * velocities (their branch currents) and Z the body's radiation impedance
 * matrix (elements/body.h), radiator i's branch row reads
 *     v(a+) - v(a-) - sum_j Z_ij U_j = 0:
 * its own element stamps the self term Z_ii, this one every Z_ij, j != i
 * (an n-port of the radiators' branches, as K couples inductors). */
#include "body.h"

#define NR EL_BODY_MAX
#define R(k) {"r" #k, k - 1, MS_P_ELEM, "", "a radiator on the enclosure", -1, 0, 0, &el_radiator, "radiator"}
static const ms_param params[] = {
    R(1), R(2), R(3), R(4), R(5), R(6), R(7), R(8), R(9), R(10), R(11), R(12), R(13), R(14), R(15), R(16), {0},
};

static int count(const ms_elem *e)
{
    int n = 0;
    while (n < NR && e->given[n] && e->ref[n]) n++;
    return n;
}

static int setup(ms_elem *e, ms_stamp *s)
{
    int n = count(e);
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            if (i != j) e->slot[i * NR + j] = ms_stamp_reserve(s, e->ref[i]->br[0], e->ref[j]->br[0]);
    return 0;
}

static void ac_load(const ms_elem *e, ms_stamp *s, double omega, int pt)
{
    int n = count(e);
    for (int i = 0; i < n; i++) {
        const el_body *b;
        int bi = el_radiator_source(e->ref[i], &b);
        if (bi < 0) continue;
        const double complex *z = el_body_z(b, pt);
        int nb = el_body_count(b);
        for (int j = 0; j < n; j++) {
            const el_body *bj;
            int q = el_radiator_source(e->ref[j], &bj);
            if (i != j && q >= 0 && bj == b) ms_stamp_add(s, e->slot[i * NR + j], -z[bi * nb + q]);
        }
    }
}

/* no frequency derivative: the body's table holds the sweep's points only */
static int ac_dload(const ms_elem *e, ms_stamp *s, double omega, int pt) { return -1; }

static int edges(const ms_elem *e, ms_edge *out) { (void)e; (void)out; return 0; }

/* its prefix the radiators' own: it is part of them (no card writes it, and no
 * lookup finds it: it is in no list of types) */
const ms_elem_type el_radcouple = {
    .name = "radiator coupling", .prefix = "YRADIATOR", .nterm = 0, .params = params, .nslot = NR * NR,
    .help = "mutual radiation impedances of the radiators on one enclosure", .setup = setup, .ac_load = ac_load,
    .ac_dload = ac_dload, .edges = edges,
};
