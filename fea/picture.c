/* The data of a picture of a displacement field on the mesh, for gnuplot
 * (fea/picture.h). */
#include "picture.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "../util/xalloc.h"

void fea_field_of(const fea_system *s, const double *x, double *u)
{
    for (int i = 0; i < s->nn; i++)
        for (int c = 0; c < 3; c++) {
            int q = s->map[6 * i + c];
            u[3 * i + c] = q >= 0 ? x[q] : 0;
        }
}

void fea_field_of_complex(const fea_system *s, const double complex *x, double *u)
{
    /* the phase of the largest displacement: the shape at its peak */
    int im = 0;
    for (int q = 1; q < s->n; q++) if (cabs(x[q]) > cabs(x[im])) im = q;
    double complex rot = s->n && cabs(x[im]) > 0 ? conj(x[im]) / cabs(x[im]) : 1;
    for (int i = 0; i < s->nn; i++)
        for (int c = 0; c < 3; c++) {
            int q = s->map[6 * i + c];
            u[3 * i + c] = q >= 0 ? creal(x[q] * rot) : 0;
        }
}


double fea_picture_data(const fea_mesh *m, const double *u, FILE *top, FILE *sec)
{
    double umax = 0;
    for (int i = 0; i < 3 * m->nn; i++) if (fabs(u[i]) > umax) umax = fabs(u[i]);
    double lo[3], hi[3];
    fea_mesh_bbox(m, lo, hi);
    double span = fmax(hi[0] - lo[0], hi[1] - lo[1]), yc = 0.5 * (lo[1] + hi[1]);
    double sc = umax > 0 ? 0.1 * span / umax : 0;   /* the deformation drawn at a tenth of the span */
    /* top: each element a pm3d patch of two scans (a triangle's second
     * scan repeats its last corner), coloured by u_z / umax, in mm */
    for (int e = 0; e < m->ne; e++) {
        const int *c = m->conn + 4 * e;
        int v[4] = {c[0], c[1], c[3] >= 0 ? c[3] : c[2], c[2]};
        for (int k = 0; k < 4; k++) {
            const double *p = m->xyz + 3 * v[k];
            fprintf(top, "%.6g %.6g %.6g %.5f\n%s", 1e3 * p[0], 1e3 * p[1], 1e3 * p[2],
                    umax > 0 ? u[3 * v[k] + 2] / umax : 0, k == 1 ? "\n" : "");
        }
        fputs("\n\n", top);
    }
    /* section: where each element meets the plane y = yc, undeformed (index
     * 0) and deformed (index 1), segments in mm */
    for (int pass = 0; pass < 2; pass++) {
        for (int e = 0; e < m->ne; e++) {
            const int *c = m->conn + 4 * e;
            int nn = c[3] < 0 ? 3 : 4, got = 0;
            double pt[4][2];
            for (int k = 0; k < nn && got < 4; k++) {
                int a = c[k], b = c[(k + 1) % nn];
                double ya = m->xyz[3 * a + 1] - yc, yb = m->xyz[3 * b + 1] - yc;
                if ((ya < 0) == (yb < 0) || ya == yb) continue;
                double t = ya / (ya - yb);
                double x = m->xyz[3 * a] + t * (m->xyz[3 * b] - m->xyz[3 * a]);
                double z = m->xyz[3 * a + 2] + t * (m->xyz[3 * b + 2] - m->xyz[3 * a + 2]);
                if (pass) {
                    x += sc * (u[3 * a] + t * (u[3 * b] - u[3 * a]));
                    z += sc * (u[3 * a + 2] + t * (u[3 * b + 2] - u[3 * a + 2]));
                }
                pt[got][0] = x, pt[got][1] = z;
                got++;
            }
            if (got >= 2) fprintf(sec, "%.6g %.6g\n%.6g %.6g\n\n", 1e3 * pt[0][0], 1e3 * pt[0][1], 1e3 * pt[1][0], 1e3 * pt[1][1]);
        }
        fputs("\n", sec);
    }
    return sc;
}

int fea_write_vtu_fields(const fea_model *fm, const char *path, int nfield, const double *const *u,
                         const char *const *names)
{
    FILE *fp = fopen(path, "w");
    if (!fp) return -1;
    const fea_mesh *m = &fm->mesh;
    fprintf(fp, "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                "<UnstructuredGrid>\n<Piece NumberOfPoints=\"%d\" NumberOfCells=\"%d\">\n<PointData>\n", m->nn, m->ne);
    for (int k = 0; k < nfield; k++) {
        fprintf(fp, "<DataArray type=\"Float64\" Name=\"%s\" NumberOfComponents=\"3\" format=\"ascii\">\n", names[k]);
        for (int i = 0; i < m->nn; i++) fprintf(fp, "%.9e %.9e %.9e\n", u[k][3 * i], u[k][3 * i + 1], u[k][3 * i + 2]);
        fputs("</DataArray>\n", fp);
    }
    fputs("</PointData>\n<CellData>\n<DataArray type=\"Int32\" Name=\"region\" format=\"ascii\">\n", fp);
    for (int e = 0; e < m->ne; e++) fprintf(fp, "%d\n", m->reg[e]);
    fputs("</DataArray>\n</CellData>\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n", fp);
    for (int i = 0; i < m->nn; i++) fprintf(fp, "%.9e %.9e %.9e\n", m->xyz[3 * i], m->xyz[3 * i + 1], m->xyz[3 * i + 2]);
    fputs("</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n", fp);
    for (int e = 0; e < m->ne; e++) {
        int nn = m->conn[4 * e + 3] < 0 ? 3 : 4;
        for (int k = 0; k < nn; k++) fprintf(fp, "%d ", m->conn[4 * e + k]);
        fputc('\n', fp);
    }
    fputs("</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n", fp);
    for (int e = 0, o = 0; e < m->ne; e++) { o += m->conn[4 * e + 3] < 0 ? 3 : 4; fprintf(fp, "%d\n", o); }
    fputs("</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n", fp);
    for (int e = 0; e < m->ne; e++) fprintf(fp, "%d\n", m->conn[4 * e + 3] < 0 ? 5 : 9);
    fputs("</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n", fp);
    return fclose(fp) ? -1 : 0;
}
