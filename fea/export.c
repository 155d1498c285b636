/* A built model written for other programs: its modes as VTK fields
 * (ParaView) and its mesh and materials as a CalculiX input deck. */
#include "model.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "picture.h"
#include "../util/xalloc.h"

int fea_write_vtu(const fea_model *fm, const char *path)
{
    int nm = fm->modes.n;
    double **u = ms_xmalloc(sizeof *u * (size_t)(nm ? nm : 1));
    char **names = ms_xmalloc(sizeof *names * (size_t)(nm ? nm : 1));
    for (int k = 0; k < nm; k++) {
        u[k] = ms_xmalloc(sizeof(double) * 3 * (size_t)(fm->mesh.nn ? fm->mesh.nn : 1));
        fea_field_of(&fm->sys, fm->modes.phi + (size_t)k * fm->sys.n, u[k]);
        if (asprintf(&names[k], "mode%d_%.6gHz", k + 1, sqrt(fabs(fm->modes.lambda[k])) / (2 * M_PI)) < 0) ms_oom();
    }
    int r = fea_write_vtu_fields(fm, path, nm, (const double *const *)u, (const char *const *)names);
    for (int k = 0; k < nm; k++) { ms_free(u[k]); ms_free(names[k]); }
    ms_free(u);
    ms_free(names);
    return r;
}

int fea_write_inp(const fea_model *fm, const char *path, int nmodes)
{
    for (int r = 0; r < fm->nmat; r++)
        if (fm->mat[r].nlayer || fm->mat[r].ortho || fm->mat[r].visco) return -2;
    FILE *fp = fopen(path, "w");
    if (!fp) return -1;
    const fea_mesh *m = &fm->mesh;
    fprintf(fp, "** msspice shell63 model %s: %d nodes, %d elements\n*NODE, NSET=NALL\n", fm->card.name, m->nn, m->ne);
    for (int i = 0; i < m->nn; i++) fprintf(fp, "%d, %.12e, %.12e, %.12e\n", i + 1, m->xyz[3 * i], m->xyz[3 * i + 1], m->xyz[3 * i + 2]);
    for (int pass = 0; pass < 2; pass++)
        for (int reg = 0; reg < fm->nmat; reg++) {
            int any = 0;
            for (int e = 0; e < m->ne; e++) {
                int tri = m->conn[4 * e + 3] < 0;
                if (m->reg[e] != reg || tri != pass) continue;
                if (!any) fprintf(fp, "*ELEMENT, TYPE=%s, ELSET=R%d%s\n", tri ? "S3" : "S4", reg, tri ? "T" : "Q");
                any = 1;
                if (tri) fprintf(fp, "%d, %d, %d, %d\n", e + 1, m->conn[4 * e] + 1, m->conn[4 * e + 1] + 1, m->conn[4 * e + 2] + 1);
                else fprintf(fp, "%d, %d, %d, %d, %d\n", e + 1, m->conn[4 * e] + 1, m->conn[4 * e + 1] + 1, m->conn[4 * e + 2] + 1, m->conn[4 * e + 3] + 1);
            }
        }
    for (int reg = 0; reg < fm->nmat; reg++) {
        int count = 0;
        for (int e = 0; e < m->ne; e++) count += m->reg[e] == reg;
        if (!count) continue;   /* no empty sets: CalculiX rejects them */
        fprintf(fp, "*ELSET, ELSET=R%d\n", reg);
        int col = 0;
        for (int e = 0; e < m->ne; e++)
            if (m->reg[e] == reg) fprintf(fp, "%d,%s", e + 1, ++col % 12 ? "" : "\n");
        fputs(col % 12 ? "\n" : "", fp);
        const fea_material *mt = &fm->mat[reg];
        fprintf(fp, "*MATERIAL, NAME=M%d\n*ELASTIC\n%.9e, %.6f\n*DENSITY\n%.9e\n*SHELL SECTION, ELSET=R%d, MATERIAL=M%d\n%.9e\n",
                reg, mt->E, mt->nu, mt->rho, reg, reg, mt->t);
    }
    for (int i = 0; i < fm->nfix; i++) {
        const fea_set *s = fea_mesh_find_set(m, fm->fix[i].group);
        if (!s) continue;
        int *nodes, n = fea_set_nodes(m, s, &nodes);
        fprintf(fp, "*BOUNDARY\n");
        for (int k = 0; k < n; k++)
            for (int dof = 0; dof < 6; dof++)
                if (fm->fix[i].dofs & (1u << dof)) fprintf(fp, "%d, %d, %d\n", nodes[k] + 1, dof + 1, dof + 1);
        ms_free(nodes);
    }
    fprintf(fp, "*STEP\n*FREQUENCY\n%d\n*END STEP\n", nmodes);
    return fclose(fp) ? -1 : 0;
}
