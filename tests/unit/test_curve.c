/* The measured-curve reader (io/curve.c): the text styles of the common
 * measurement programs' exports, msspice's own CSV by column names, and
 * malformed files with their exact messages. */
#include <stdlib.h>
#include <string.h>
#include "../../io/curve.h"
#include "unit.h"

static char dir[] = "/tmp/msspice-curve-XXXXXX";

static const char *put(const char *name, const char *text)
{
    static char path[256];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "w");
    fputs(text, f);
    fclose(f);
    return path;
}

/* Reads text as file `name`; the message (one line, without the path) in msg. */
static int load(const char *name, const char *text, ms_curve *c, const char *magcol, const char *phasecol, char *msg)
{
    ms_diag d;
    ms_diag_init(&d);
    d.out = tmpfile();
    const char *p = put(name, text);
    int rc = ms_curve_read(c, p, magcol, phasecol, &d, NULL);
    rewind(d.out);
    msg[0] = 0;
    char line[512] = "";
    if (fgets(line, sizeof line, d.out)) {
        line[strcspn(line, "\n")] = 0;
        const char *s = strstr(line, name);
        strcpy(msg, s ? s : line);
    }
    fclose(d.out);
    ms_diag_free(&d);
    return rc;
}

static void good(const char *id, const char *name, const char *text, int n, double f1, double m1, double p1,
                 const char *magcol, const char *phasecol)
{
    ms_curve c;
    char msg[512];
    int rc = load(name, text, &c, magcol, phasecol, msg);
    CHECK(id, rc == 0 && c.n == n && c.f[1] == f1 && c.mag[1] == m1 && (p1 != p1 ? !c.phase : c.phase && c.phase[1] == p1),
          "rc %d n %d (%s)", rc, c.n, msg);
    ms_curve_free(&c);
}

static void bad(const char *id, const char *name, const char *text, const char *want)
{
    ms_curve c;
    char msg[512];
    int rc = load(name, text, &c, NULL, NULL, msg);
    CHECK(id, rc == -1 && !strcmp(msg, want), "rc %d: got '%s', want '%s'", rc, msg, want);
}

int main(void)
{
    if (!mkdtemp(dir)) return 1;
    good("curve.rew", "rew.frd",
         "* Measurement data measured by REW V5.20.13\n* Source: Line in\n* Format: 1/48 octave\n"
         "* Freq(Hz) SPL(dB) Phase(degrees)\n20.000 78.125 -45.5\n20.292 78.250 -44.75\n20.588 78.5 -44\n",
         3, 20.292, 78.25, -44.75, NULL, NULL);
    good("curve.arta.semicolon", "arta.txt",
         "Freq (Hz);Mag (dB);Phase (deg)\n20,5;85,25;-12,5\n21,5;85,5;-12,25\n", 2, 21.5, 85.5, -12.25, NULL, NULL);
    good("curve.limp.tabs", "limp.zma", "Freq(Hz)\tImp(ohm)\tPhase(deg)\n10\t6.5\t5.25\n12.5\t7.75\t9.5\n",
         2, 12.5, 7.75, 9.5, NULL, NULL);
    good("curve.dats.quoted", "dats.zma", "\"Freq\",\"Ohms\",\"Phase\"\n10.0,6.25,3.5\n11.0,6.5,4.0\n",
         2, 11, 6.5, 4, NULL, NULL);
    good("curve.vituix.nophase", "vituix.frd", "; VituixCAD export\nfreq SPL\n100 80.5\n200 81.25\n",
         2, 200, 81.25, NAN, NULL, NULL);
    good("curve.klippel.extra", "klippel.txt",
         "Frequency [Hz]  Magnitude [Ohm]  Phase [deg]  Coherence\n\n20 7.5 1.5 0.99\n25 7.75 2.5 0.98\n# end\n",
         2, 25, 7.75, 2.5, NULL, NULL);
    good("curve.csv.named", "sim.csv", "freq,zm(v1),zp(v1),x(d)\n10,6.5,2.5,1e-3\n20,7.5,3.5,2e-3\n",
         2, 20, 7.5, 3.5, NULL, NULL);
    good("curve.csv.columns", "sim2.csv", "freq,zm(v1),zp(v1),spl(f),splp(f)\n10,6.5,2.5,80,10\n20,7.5,3.5,81,12\n",
         2, 20, 81, 12, "spl(f)", "splp(f)");

    bad("curve.bad.text", "t1.zma", "f z p\n10 6 1\n20 x 2\n", "t1.zma:3:4: error: expected numbers (frequency, magnitude[, phase]), found 'x 2'");
    bad("curve.bad.order", "t2.zma", "10 6 1\n20 7 2\n20 8 3\n",
        "t2.zma:3:1: error: frequency 20 Hz does not rise above line 2's 20 Hz: frequencies increase line by line");
    bad("curve.bad.phase", "t3.zma", "10 6 1\n20 7\n",
        "t3.zma:2:1: error: no phase here, unlike line 1: every line has a phase or none does");
    bad("curve.bad.one", "t4.zma", "* header\n10 6 1\n", "t4.zma:2:1: error: one line of numbers: a curve needs at least two lines of numbers");
    bad("curve.bad.empty", "t5.zma", "Freq Imp Phase\n", "t5.zma:1:1: error: no numbers: a curve needs at least two lines of numbers");
    bad("curve.bad.negative", "t6.frd", "0 6 1\n20 7 2\n", "t6.frd:1:1: error: frequency 0 Hz: frequencies are positive");
    bad("curve.bad.single", "t7.frd", "10 6 1\n20\n",
        "t7.frd:2:1: error: one number: a line holds frequency, magnitude and optionally the phase");
    bad("curve.bad.nan", "t8.frd", "10 6 1\n20 nan 1\n", "t8.frd:2:1: error: a value that is not a finite number");
    bad("curve.bad.csvfreq", "t9.csv", "f,a\n1,2\n3,4\n", "t9.csv:1:1: error: no column 'freq'");
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd)) return 1;
    return unit_failures != 0;
}
